#include "robot/RobotModel.h"

#include "geometry/ConvexHull.h"
#include "geometry/MeshLoader.h"
#include "util/Random.h"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <numbers>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>

#ifndef HBF_RESOURCES_DIR
#define HBF_RESOURCES_DIR ""
#endif

namespace hbf::robot {

namespace {

constexpr double kPi = std::numbers::pi;

std::runtime_error loadError(const std::string& source, const std::string& what) {
    return std::runtime_error("URDF " + source + ": " + what);
}

geometry::Pose toPose(const urdf::Pose& p) {
    double x = 0, y = 0, z = 0, w = 1;
    p.rotation.getQuaternion(x, y, z, w);
    return geometry::makePose(Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
                              Eigen::Quaterniond(w, x, y, z));
}

// urdfdom reports why a parse failed through console_bridge, a process-wide logger: capture its
// messages for the exception instead of letting them reach stderr. The handler is global, hence the
// mutex (robots may be loaded from several threads).
class CapturingHandler : public console_bridge::OutputHandler {
  public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
        if (!messages.empty()) messages += "; ";
        messages += text;
    }
    std::string messages;
};

urdf::ModelInterfaceSharedPtr parseCapturing(const std::string& xml, std::string& messages) {
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    struct Restore {
        ~Restore() { console_bridge::restorePreviousOutputHandler(); }
    } restore;
    urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    messages = handler.messages;
    while (!messages.empty() && (messages.back() == '\n' || messages.back() == ' '))
        messages.pop_back();
    return model;
}

bool finite(const geometry::Pose& p) {
    return p.matrix().allFinite();
}

// package://<package>/<rest>: URDFs here are not installed in a ROS workspace, so the package is
// looked up next to the URDF (its folder, its parent) and then in the resources folder.
std::filesystem::path resolveMeshPath(const std::string& uri, const std::filesystem::path& baseDir,
                                      const std::string& source) {
    namespace fs = std::filesystem;
    const std::string packagePrefix = "package://";
    const std::string filePrefix = "file://";
    if (uri.rfind(packagePrefix, 0) == 0) {
        const std::string rest = uri.substr(packagePrefix.size());
        const auto slash = rest.find('/');
        if (slash == std::string::npos || slash + 1 >= rest.size()) {
            throw loadError(source, "mesh path '" + uri + "' has no file after the package name");
        }
        const std::string package = rest.substr(0, slash);
        const fs::path relative = rest.substr(slash + 1);
        std::vector<fs::path> candidates{
            baseDir / relative, baseDir / package / relative, baseDir.parent_path() / relative,
            baseDir.parent_path() / package / relative, resourcesDirectory() / relative};
        for (const auto& c : candidates) {
            std::error_code ec;
            if (fs::is_regular_file(c, ec)) return c;
        }
        throw loadError(source, "mesh '" + uri + "' not found (looked in " +
                                    candidates.front().string() + ", " + candidates[1].string() +
                                    ", " + candidates[2].string() + ", " + candidates[4].string() +
                                    ")");
    }
    fs::path p =
        uri.rfind(filePrefix, 0) == 0 ? fs::path(uri.substr(filePrefix.size())) : fs::path(uri);
    if (p.is_relative()) p = baseDir / p;
    return p;
}

// URDF has no capsule: a cylinder plus a sphere of the same radius on each end of its axis is read
// as one capsule (docs/robots.md). The spheres are consumed, anything else is left as it is.
void mergeCapsules(std::vector<CollisionShape>& shapes) {
    constexpr double tol = 1e-6;
    std::vector<bool> used(shapes.size(), false);
    std::vector<CollisionShape> merged;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        if (used[i] || shapes[i].shape.kind != geometry::ShapeKind::Cylinder) continue;
        const CollisionShape& cyl = shapes[i];
        const double r = cyl.shape.radius;
        const double half = cyl.shape.length / 2;
        const Eigen::Vector3d ends[2] = {cyl.origin * Eigen::Vector3d(0, 0, half),
                                         cyl.origin * Eigen::Vector3d(0, 0, -half)};
        int found[2] = {-1, -1};
        for (int e = 0; e < 2; ++e) {
            for (std::size_t k = 0; k < shapes.size(); ++k) {
                if (k == i || used[k] || shapes[k].shape.kind != geometry::ShapeKind::Sphere)
                    continue;
                if (static_cast<int>(k) == found[0]) continue;
                if (std::abs(shapes[k].shape.radius - r) > tol) continue;
                if ((shapes[k].origin.translation() - ends[e]).norm() > tol) continue;
                found[e] = static_cast<int>(k);
                break;
            }
        }
        if (found[0] < 0 || found[1] < 0) continue;
        used[i] = used[static_cast<std::size_t>(found[0])] =
            used[static_cast<std::size_t>(found[1])] = true;
        CollisionShape capsule;
        capsule.shape = geometry::Shape::capsule(r, cyl.shape.length);
        capsule.origin = cyl.origin;
        merged.push_back(capsule);
    }
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        if (!used[i]) merged.push_back(shapes[i]);
    }
    shapes = std::move(merged);
}

// SRDF-style <disable_collisions link1=".." link2=".."/> elements inside the URDF (urdfdom ignores
// them). A light scan rather than a second XML parser: comments are stripped first.
std::vector<std::pair<std::string, std::string>> disabledCollisionPairs(const std::string& xml) {
    std::vector<std::pair<std::string, std::string>> out;
    if (xml.find("disable_collisions") == std::string::npos) return out;
    std::string text;
    text.reserve(xml.size());
    for (std::size_t pos = 0; pos < xml.size();) {
        const std::size_t open = xml.find("<!--", pos);
        text.append(xml, pos, open == std::string::npos ? std::string::npos : open - pos);
        if (open == std::string::npos) break;
        const std::size_t close = xml.find("-->", open + 4);
        pos = close == std::string::npos ? xml.size() : close + 3;
    }
    // Attribute values only (short strings): libstdc++'s regex recurses per character.
    auto attribute = [](const std::string& attrs, const std::string& key) -> std::string {
        const std::regex re("\\b" + key + "\\s*=\\s*[\"']([^\"']*)[\"']");
        std::smatch m;
        return std::regex_search(attrs, m, re) ? m[1].str() : std::string();
    };
    const std::string tag = "<disable_collisions";
    for (std::size_t pos = text.find(tag); pos != std::string::npos;
         pos = text.find(tag, pos + 1)) {
        const std::size_t close = text.find('>', pos);
        const std::string attrs = text.substr(
            pos + tag.size(), close == std::string::npos ? 0 : close - pos - tag.size());
        out.emplace_back(attribute(attrs, "link1"), attribute(attrs, "link2"));
    }
    return out;
}

struct MeshCacheKey {
    std::string path;
    double sx, sy, sz;
    bool operator<(const MeshCacheKey& o) const {
        return std::tie(path, sx, sy, sz) < std::tie(o.path, o.sx, o.sy, o.sz);
    }
};

// Moves frame t (the joint frame) by the joint value. Axis-aligned revolute axes (all of the
// Panda's are z) take a fast path: two columns mixed by cos/sin instead of a rotation matrix
// product.
inline void applyJoint(geometry::Pose& t, const Joint& j, double value) {
    switch (j.type) {
        case JointType::Fixed:
            return;
        case JointType::Prismatic:
            t.translation() += t.linear() * (j.axis * value);
            return;
        case JointType::Revolute:
        case JointType::Continuous: {
            const double c = std::cos(value), s = std::sin(value);
            auto r = t.linear();
            if (j.axis.z() == 1.0) {
                const Eigen::Vector3d x = r.col(0), y = r.col(1);
                r.col(0) = c * x + s * y;
                r.col(1) = c * y - s * x;
            } else if (j.axis.x() == 1.0) {
                const Eigen::Vector3d y = r.col(1), z = r.col(2);
                r.col(1) = c * y + s * z;
                r.col(2) = c * z - s * y;
            } else if (j.axis.y() == 1.0) {
                const Eigen::Vector3d z = r.col(2), x = r.col(0);
                r.col(2) = c * z + s * x;
                r.col(0) = c * x - s * z;
            } else {
                t.linear() = t.linear() * Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
            }
            return;
        }
    }
}

}  // namespace

const char* toString(JointType type) {
    switch (type) {
        case JointType::Revolute:
            return "revolute";
        case JointType::Continuous:
            return "continuous";
        case JointType::Prismatic:
            return "prismatic";
        case JointType::Fixed:
            return "fixed";
    }
    return "?";
}

std::filesystem::path resourcesDirectory() {
    if (const char* env = std::getenv("HBF_RESOURCES_DIR"); env != nullptr && *env != '\0') {
        return std::filesystem::path(env);
    }
    return std::filesystem::path(HBF_RESOURCES_DIR);
}

RobotModel RobotModel::fromUrdfFile(const std::filesystem::path& path,
                                    const RobotLoadOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw loadError(path.string(), "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    RobotModel model = fromUrdfString(text.str(), path.parent_path(), options, path.string());
    model.sourcePath_ = path;
    return model;
}

RobotModel RobotModel::builtin(const std::string& name) {
    const auto names = builtinNames();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw std::runtime_error("unknown built-in robot '" + name +
                                 "' (known: pusher, gripper, panda)");
    }
    return fromUrdfFile(resourcesDirectory() / "robots" / (name + ".urdf"));
}

std::vector<std::string> RobotModel::builtinNames() {
    return {"pusher", "gripper", "panda"};
}

RobotModel RobotModel::fromUrdfString(const std::string& xml,
                                      const std::filesystem::path& baseDirectory,
                                      const RobotLoadOptions& options,
                                      const std::string& sourceName) {
    if (xml.empty()) throw loadError(sourceName, "the description is empty");
    urdf::ModelInterfaceSharedPtr urdfModel;
    std::string parserMessages;
    try {
        urdfModel = parseCapturing(xml, parserMessages);
    } catch (const std::exception& e) {
        throw loadError(sourceName, std::string("parse failed: ") + e.what());
    }
    if (!urdfModel) {
        throw loadError(sourceName, "not a valid URDF: " + (parserMessages.empty()
                                                                ? std::string("urdfdom rejected it")
                                                                : parserMessages));
    }
    urdf::LinkConstSharedPtr root = urdfModel->getRoot();
    if (!root) throw loadError(sourceName, "no root link");

    RobotModel model;
    model.name_ = urdfModel->getName();
    std::map<MeshCacheKey, std::shared_ptr<const geometry::TriangleMesh>> meshCache;

    auto convertLink = [&](const urdf::Link& ul, int parent, int parentJoint) {
        Link link;
        link.name = ul.name;
        link.parent = parent;
        link.parentJoint = parentJoint;
        for (const auto& col : ul.collision_array) {
            if (!col || !col->geometry) continue;
            CollisionShape cs;
            cs.origin = toPose(col->origin);
            if (!finite(cs.origin))
                throw loadError(sourceName, "link '" + ul.name + "': non-finite collision origin");
            const urdf::Geometry& g = *col->geometry;
            switch (g.type) {
                case urdf::Geometry::SPHERE: {
                    const auto& s = static_cast<const urdf::Sphere&>(g);
                    cs.shape = geometry::Shape::sphere(s.radius);
                    break;
                }
                case urdf::Geometry::BOX: {
                    const auto& b = static_cast<const urdf::Box&>(g);
                    cs.shape = geometry::Shape::box(b.dim.x, b.dim.y, b.dim.z);
                    break;
                }
                case urdf::Geometry::CYLINDER: {
                    const auto& c = static_cast<const urdf::Cylinder&>(g);
                    cs.shape = geometry::Shape::cylinder(c.radius, c.length);
                    break;
                }
                case urdf::Geometry::MESH: {
                    const auto& m = static_cast<const urdf::Mesh&>(g);
                    const auto file = resolveMeshPath(m.filename, baseDirectory, sourceName);
                    const MeshCacheKey key{file.string(), m.scale.x, m.scale.y, m.scale.z};
                    auto it = meshCache.find(key);
                    if (it == meshCache.end()) {
                        geometry::MeshLoadOptions mo;
                        mo.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
                        geometry::TriangleMesh raw;
                        try {
                            raw = geometry::MeshLoader::load(file, mo);
                        } catch (const geometry::MeshError& e) {
                            throw loadError(sourceName, "link '" + ul.name + "': " + e.what());
                        }
                        // Robot links move, so they collide as their convex hull (docs/robots.md).
                        geometry::ConvexHull hull = geometry::computeConvexHull(raw);
                        if (hull.dimension < 3) {
                            throw loadError(sourceName, "link '" + ul.name + "': mesh '" +
                                                            m.filename + "' is flat or degenerate");
                        }
                        it = meshCache
                                 .emplace(key, std::make_shared<const geometry::TriangleMesh>(
                                                   std::move(hull.mesh)))
                                 .first;
                    }
                    cs.shape = geometry::Shape::fromMesh(it->second, m.filename);
                    break;
                }
                default:
                    throw loadError(sourceName,
                                    "link '" + ul.name + "': unknown collision geometry type");
            }
            const auto& s = cs.shape;
            const bool bad = !s.size.allFinite() || !std::isfinite(s.radius) ||
                             !std::isfinite(s.length) || s.size.minCoeff() < 0 || s.radius < 0 ||
                             s.length < 0;
            if (bad)
                throw loadError(sourceName,
                                "link '" + ul.name + "': negative or non-finite collision size");
            link.collision.push_back(std::move(cs));
        }
        mergeCapsules(link.collision);
        model.links_.push_back(std::move(link));
    };

    // Depth-first from the root, children in the parser's (name-sorted) order: deterministic, and
    // parents precede children as the forward kinematics requires.
    std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& ul, int selfIndex) {
        for (const auto& uj : ul.child_joints) {
            if (!uj) continue;
            const std::string& jn = uj->name;
            urdf::LinkConstSharedPtr child = urdfModel->getLink(uj->child_link_name);
            if (!child)
                throw loadError(sourceName, "joint '" + jn + "' names a missing child link");
            Joint joint;
            joint.name = jn;
            switch (uj->type) {
                case urdf::Joint::REVOLUTE:
                    joint.type = JointType::Revolute;
                    break;
                case urdf::Joint::CONTINUOUS:
                    joint.type = JointType::Continuous;
                    break;
                case urdf::Joint::PRISMATIC:
                    joint.type = JointType::Prismatic;
                    break;
                case urdf::Joint::FIXED:
                    joint.type = JointType::Fixed;
                    break;
                case urdf::Joint::FLOATING:
                case urdf::Joint::PLANAR:
                    throw loadError(sourceName,
                                    "joint '" + jn +
                                        "': floating and planar joints are not "
                                        "supported (model them as prismatic + revolute joints)");
                default:
                    throw loadError(sourceName, "joint '" + jn + "': unknown joint type");
            }
            if (uj->mimic && joint.type != JointType::Fixed) {
                throw loadError(sourceName, "joint '" + jn + "': mimic joints are not supported");
            }
            joint.origin = toPose(uj->parent_to_joint_origin_transform);
            if (!finite(joint.origin))
                throw loadError(sourceName, "joint '" + jn + "': non-finite origin");
            if (joint.type != JointType::Fixed) {
                Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
                if (!axis.allFinite() || axis.norm() < 1e-9) {
                    throw loadError(sourceName, "joint '" + jn + "': axis is zero or non-finite");
                }
                joint.axis = axis.normalized();
            }
            if (joint.type == JointType::Revolute || joint.type == JointType::Prismatic) {
                if (!uj->limits) throw loadError(sourceName, "joint '" + jn + "': missing <limit>");
                joint.lower = uj->limits->lower;
                joint.upper = uj->limits->upper;
                if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) ||
                    joint.lower > joint.upper) {
                    throw loadError(sourceName, "joint '" + jn +
                                                    "': limits must be finite with lower <= upper");
                }
            } else if (joint.type == JointType::Continuous) {
                joint.lower = -kPi;
                joint.upper = kPi;
            }
            if (uj->limits) {
                joint.maxVelocity = uj->limits->velocity;
                joint.maxEffort = uj->limits->effort;
            }
            joint.parentLink = selfIndex;
            const int jointIndex = static_cast<int>(model.joints_.size());
            joint.childLink = static_cast<int>(model.links_.size());
            model.joints_.push_back(joint);
            convertLink(*child, selfIndex, jointIndex);
            visit(*child, joint.childLink);
        }
    };
    convertLink(*root, -1, -1);
    visit(*root, 0);

    model.finalise(options, sourceName);
    for (const auto& [a, b] : disabledCollisionPairs(xml)) {
        const int ia = model.linkIndex(a), ib = model.linkIndex(b);
        if (ia < 0 || ib < 0 || ia == ib) {
            throw loadError(sourceName, "<disable_collisions link1=\"" + a + "\" link2=\"" + b +
                                            "\">: needs two different existing links");
        }
        model.adjacent_.emplace_back(std::min(ia, ib), std::max(ia, ib));
    }
    std::sort(model.adjacent_.begin(), model.adjacent_.end());
    model.adjacent_.erase(std::unique(model.adjacent_.begin(), model.adjacent_.end()),
                          model.adjacent_.end());
    return model;
}

void RobotModel::finalise(const RobotLoadOptions& options, const std::string& sourceName) {
    // Configuration order: movable joints in link (depth-first) order, i.e. root to tip on a chain.
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        Joint& joint = joints_[j];
        if (joint.type == JointType::Fixed) continue;
        joint.qIndex = static_cast<int>(jointNames_.size());
        jointNames_.push_back(joint.name);
        movableJoints_.push_back(static_cast<int>(j));
        continuous_.push_back(joint.type == JointType::Continuous);
    }
    const int n = dof();
    lower_.resize(n);
    upper_.resize(n);
    for (int i = 0; i < n; ++i) {
        lower_[i] =
            joints_[static_cast<std::size_t>(movableJoints_[static_cast<std::size_t>(i)])].lower;
        upper_[i] =
            joints_[static_cast<std::size_t>(movableJoints_[static_cast<std::size_t>(i)])].upper;
    }

    toolLink_ = -1;
    for (const auto& candidate : options.toolLinkNames) {
        toolLink_ = linkIndex(candidate);
        if (toolLink_ >= 0) break;
    }
    if (toolLink_ < 0) {
        std::string tried;
        for (const auto& c : options.toolLinkNames) tried += (tried.empty() ? "" : ", ") + c;
        throw loadError(sourceName, "no tool frame: none of the links [" + tried + "] exists");
    }
    for (int l = toolLink_; l > 0; l = links_[static_cast<std::size_t>(l)].parent) {
        const Joint& j =
            joints_[static_cast<std::size_t>(links_[static_cast<std::size_t>(l)].parentJoint)];
        if (j.type != JointType::Fixed)
            toolChainJoints_.push_back(links_[static_cast<std::size_t>(l)].parentJoint);
    }
    std::reverse(toolChainJoints_.begin(), toolChainJoints_.end());

    // Rigid groups: links welded by fixed joints move as one body and never self-collide.
    const std::size_t nl = links_.size();
    rigidGroup_.assign(nl, 0);
    for (std::size_t l = 0; l < nl; ++l) {
        const int p = links_[l].parent;
        const bool welded =
            p >= 0 &&
            joints_[static_cast<std::size_t>(links_[l].parentJoint)].type == JointType::Fixed;
        rigidGroup_[l] = welded ? rigidGroup_[static_cast<std::size_t>(p)] : static_cast<int>(l);
    }
    for (std::size_t a = 0; a < nl; ++a) {
        for (std::size_t b = a + 1; b < nl; ++b) {
            const int ga = rigidGroup_[a], gb = rigidGroup_[b];
            bool filtered = ga == gb;
            // Bodies joined directly by one movable joint touch at that joint by construction.
            if (!filtered) {
                for (const Joint& j : joints_) {
                    if (j.type == JointType::Fixed) continue;
                    const int gp = rigidGroup_[static_cast<std::size_t>(j.parentLink)];
                    const int gc = rigidGroup_[static_cast<std::size_t>(j.childLink)];
                    if ((gp == ga && gc == gb) || (gp == gb && gc == ga)) {
                        filtered = true;
                        break;
                    }
                }
            }
            if (filtered) adjacent_.emplace_back(static_cast<int>(a), static_cast<int>(b));
        }
    }
}

int RobotModel::linkIndex(const std::string& linkName) const {
    for (std::size_t i = 0; i < links_.size(); ++i) {
        if (links_[i].name == linkName) return static_cast<int>(i);
    }
    return -1;
}

int RobotModel::jointIndex(const std::string& jointName) const {
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        if (joints_[i].name == jointName) return static_cast<int>(i);
    }
    return -1;
}

void RobotModel::linkPoses(const Eigen::VectorXd& q, const geometry::Pose& base,
                           std::vector<geometry::Pose>& out) const {
    if (q.size() != dof()) {
        throw std::invalid_argument("RobotModel '" + name_ + "': configuration has " +
                                    std::to_string(q.size()) + " entries, the robot has " +
                                    std::to_string(dof()) + " joints");
    }
    out.resize(links_.size());
    out[0] = base;
    for (std::size_t l = 1; l < links_.size(); ++l) {
        const Link& link = links_[l];
        const Joint& j = joints_[static_cast<std::size_t>(link.parentJoint)];
        geometry::Pose& t = out[l];
        geometry::compose(out[static_cast<std::size_t>(link.parent)], j.origin, t);
        applyJoint(t, j, j.qIndex >= 0 ? q[j.qIndex] : 0.0);
    }
}

std::vector<geometry::Pose> RobotModel::linkPoses(const Eigen::VectorXd& q,
                                                  const geometry::Pose& base) const {
    std::vector<geometry::Pose> out;
    linkPoses(q, base, out);
    return out;
}

geometry::Pose RobotModel::toolPose(const Eigen::VectorXd& q, const geometry::Pose& base) const {
    // Only the chain to the tool is walked, so this is cheaper than linkPoses() on a tree.
    if (q.size() != dof()) {
        throw std::invalid_argument("RobotModel '" + name_ + "': configuration has " +
                                    std::to_string(q.size()) + " entries, the robot has " +
                                    std::to_string(dof()) + " joints");
    }
    std::array<int, 64> chain{};
    int len = 0;
    for (int l = toolLink_; l > 0 && len < 64; l = links_[static_cast<std::size_t>(l)].parent)
        chain[static_cast<std::size_t>(len++)] = l;
    if (len == 64) return linkPoses(q, base)[static_cast<std::size_t>(toolLink_)];
    geometry::Pose t = base;
    for (int k = len - 1; k >= 0; --k) {
        const Link& link = links_[static_cast<std::size_t>(chain[static_cast<std::size_t>(k)])];
        const Joint& j = joints_[static_cast<std::size_t>(link.parentJoint)];
        t = t * j.origin;
        applyJoint(t, j, j.qIndex >= 0 ? q[j.qIndex] : 0.0);
    }
    return t;
}

void RobotModel::toolJacobian(const Eigen::VectorXd& q, const geometry::Pose& base, Jacobian& J,
                              std::vector<geometry::Pose>& poses) const {
    linkPoses(q, base, poses);
    J.setZero(6, dof());
    const Eigen::Vector3d tip = poses[static_cast<std::size_t>(toolLink_)].translation();
    for (int ji : toolChainJoints_) {
        const Joint& j = joints_[static_cast<std::size_t>(ji)];
        // The child frame's axis equals the joint frame's (motion along / about the axis keeps it).
        const geometry::Pose& child = poses[static_cast<std::size_t>(j.childLink)];
        const Eigen::Vector3d axis = child.linear() * j.axis;
        if (j.type == JointType::Prismatic) {
            J.col(j.qIndex).head<3>() = axis;
        } else {
            J.col(j.qIndex).head<3>() = axis.cross(tip - child.translation());
            J.col(j.qIndex).tail<3>() = axis;
        }
    }
}

RobotModel::Jacobian RobotModel::toolJacobian(const Eigen::VectorXd& q,
                                              const geometry::Pose& base) const {
    Jacobian J;
    std::vector<geometry::Pose> poses;
    toolJacobian(q, base, J, poses);
    return J;
}

bool RobotModel::isSelfCollisionFiltered(int linkA, int linkB) const {
    if (linkA == linkB) return true;
    const std::pair<int, int> key =
        linkA < linkB ? std::make_pair(linkA, linkB) : std::make_pair(linkB, linkA);
    return std::binary_search(adjacent_.begin(), adjacent_.end(), key);
}

Eigen::VectorXd RobotModel::randomConfiguration(Rng& rng) const {
    Eigen::VectorXd q(dof());
    for (int i = 0; i < dof(); ++i) {
        q[i] = continuous_[static_cast<std::size_t>(i)] ? rng.uniform(-kPi, kPi)
                                                        : rng.uniform(lower_[i], upper_[i]);
    }
    return q;
}

void RobotModel::clampToLimitsInPlace(Eigen::VectorXd& q) const {
    for (int i = 0; i < dof(); ++i) {
        if (continuous_[static_cast<std::size_t>(i)]) {
            q[i] = std::remainder(q[i], 2 * kPi);
            if (q[i] >= kPi) q[i] -= 2 * kPi;
        } else {
            q[i] = std::clamp(q[i], lower_[i], upper_[i]);
        }
    }
}

Eigen::VectorXd RobotModel::clampToLimits(const Eigen::VectorXd& q) const {
    if (q.size() != dof())
        throw std::invalid_argument("RobotModel '" + name_ + "': configuration size mismatch");
    Eigen::VectorXd out = q;
    clampToLimitsInPlace(out);
    return out;
}

bool RobotModel::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
    if (q.size() != dof()) return false;
    for (int i = 0; i < dof(); ++i) {
        if (!std::isfinite(q[i])) return false;
        if (continuous_[static_cast<std::size_t>(i)]) continue;
        if (q[i] < lower_[i] - tolerance || q[i] > upper_[i] + tolerance) return false;
    }
    return true;
}

Eigen::VectorXd RobotModel::middleConfiguration() const {
    Eigen::VectorXd q(dof());
    for (int i = 0; i < dof(); ++i)
        q[i] = continuous_[static_cast<std::size_t>(i)] ? 0.0 : 0.5 * (lower_[i] + upper_[i]);
    return q;
}

}  // namespace hbf::robot
