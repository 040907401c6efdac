#include "robot/UrdfReader.h"

#include "geometry/ConvexHull.h"
#include "geometry/MeshLoader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <tuple>

namespace hbf::robot {

namespace {

constexpr double kPi = std::numbers::pi;

std::runtime_error loadError(const std::string& source, const std::string& what) {
    return UrdfReader::error(source, what);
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

struct MeshCacheKey {
    std::string path;
    double sx, sy, sz;
    bool operator<(const MeshCacheKey& o) const {
        return std::tie(path, sx, sy, sz) < std::tie(o.path, o.sx, o.sy, o.sz);
    }
};

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml, const std::string& sourceName) {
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
    return urdfModel;
}

JointType jointType(const urdf::Joint& uj, const std::string& sourceName) {
    switch (uj.type) {
        case urdf::Joint::REVOLUTE:
            return JointType::Revolute;
        case urdf::Joint::CONTINUOUS:
            return JointType::Continuous;
        case urdf::Joint::PRISMATIC:
            return JointType::Prismatic;
        case urdf::Joint::FIXED:
            return JointType::Fixed;
        case urdf::Joint::FLOATING:
        case urdf::Joint::PLANAR:
            throw loadError(sourceName,
                            "joint '" + uj.name +
                                "': floating and planar joints are not "
                                "supported (model them as prismatic + revolute joints)");
        default:
            throw loadError(sourceName, "joint '" + uj.name + "': unknown joint type");
    }
}

// A joint's type, origin, axis and limits, checked (its links are set by the caller).
Joint convertJoint(const urdf::Joint& uj, const std::string& sourceName) {
    const std::string& jn = uj.name;
    Joint joint;
    joint.name = jn;
    joint.type = jointType(uj, sourceName);
    if (uj.mimic && joint.type != JointType::Fixed) {
        throw loadError(sourceName, "joint '" + jn + "': mimic joints are not supported");
    }
    joint.origin = toPose(uj.parent_to_joint_origin_transform);
    if (!finite(joint.origin)) throw loadError(sourceName, "joint '" + jn + "': non-finite origin");
    if (joint.type != JointType::Fixed) {
        Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
        if (!axis.allFinite() || axis.norm() < 1e-9) {
            throw loadError(sourceName, "joint '" + jn + "': axis is zero or non-finite");
        }
        joint.axis = axis.normalized();
    }
    if (joint.type == JointType::Revolute || joint.type == JointType::Prismatic) {
        if (!uj.limits) throw loadError(sourceName, "joint '" + jn + "': missing <limit>");
        joint.lower = uj.limits->lower;
        joint.upper = uj.limits->upper;
        if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) ||
            joint.lower > joint.upper) {
            throw loadError(sourceName,
                            "joint '" + jn + "': limits must be finite with lower <= upper");
        }
    } else if (joint.type == JointType::Continuous) {
        joint.lower = -kPi;
        joint.upper = kPi;
    }
    if (uj.limits) {
        joint.maxVelocity = uj.limits->velocity;
        joint.maxEffort = uj.limits->effort;
    }
    return joint;
}

// The links and joints of a parsed URDF in the order RobotModel keeps them, with their collision
// geometry (meshes loaded once per file and scale).
class UrdfTree {
  public:
    UrdfTree(const urdf::ModelInterface& model, const std::filesystem::path& baseDirectory,
             const std::string& sourceName)
        : model_(model), baseDirectory_(baseDirectory), source_(sourceName) {}

    void addLink(const urdf::Link& ul, int parent, int parentJoint) {
        Link link;
        link.name = ul.name;
        link.parent = parent;
        link.parentJoint = parentJoint;
        for (const auto& col : ul.collision_array) {
            if (!col || !col->geometry) continue;
            CollisionShape cs;
            cs.origin = toPose(col->origin);
            if (!finite(cs.origin))
                throw loadError(source_, "link '" + ul.name + "': non-finite collision origin");
            cs.shape = shape(*col->geometry, ul.name);
            const auto& s = cs.shape;
            const bool bad = !s.size.allFinite() || !std::isfinite(s.radius) ||
                             !std::isfinite(s.length) || s.size.minCoeff() < 0 || s.radius < 0 ||
                             s.length < 0;
            if (bad)
                throw loadError(source_,
                                "link '" + ul.name + "': negative or non-finite collision size");
            link.collision.push_back(std::move(cs));
        }
        mergeCapsules(link.collision);
        links.push_back(std::move(link));
    }

    // Depth-first from `ul`, children in the parser's (name-sorted) order: deterministic, and
    // parents precede children as the forward kinematics requires.
    void addChildren(const urdf::Link& ul, int selfIndex) {
        for (const auto& uj : ul.child_joints) {
            if (!uj) continue;
            urdf::LinkConstSharedPtr child = model_.getLink(uj->child_link_name);
            if (!child)
                throw loadError(source_, "joint '" + uj->name + "' names a missing child link");
            Joint joint = convertJoint(*uj, source_);
            joint.parentLink = selfIndex;
            const int jointIndex = static_cast<int>(joints.size());
            joint.childLink = static_cast<int>(links.size());
            joints.push_back(joint);
            addLink(*child, selfIndex, jointIndex);
            addChildren(*child, joint.childLink);
        }
    }

    std::vector<Link> links;
    std::vector<Joint> joints;

  private:
    geometry::Shape shape(const urdf::Geometry& g, const std::string& linkName) {
        switch (g.type) {
            case urdf::Geometry::SPHERE:
                return geometry::Shape::sphere(static_cast<const urdf::Sphere&>(g).radius);
            case urdf::Geometry::BOX: {
                const auto& b = static_cast<const urdf::Box&>(g);
                return geometry::Shape::box(b.dim.x, b.dim.y, b.dim.z);
            }
            case urdf::Geometry::CYLINDER: {
                const auto& c = static_cast<const urdf::Cylinder&>(g);
                return geometry::Shape::cylinder(c.radius, c.length);
            }
            case urdf::Geometry::MESH: {
                const auto& m = static_cast<const urdf::Mesh&>(g);
                return geometry::Shape::fromMesh(mesh(m, linkName), m.filename);
            }
            default:
                throw loadError(source_,
                                "link '" + linkName + "': unknown collision geometry type");
        }
    }

    // Robot links move, so a link mesh collides as its convex hull (docs/robots.md).
    std::shared_ptr<const geometry::TriangleMesh> mesh(const urdf::Mesh& m,
                                                       const std::string& linkName) {
        const auto file = resolveMeshPath(m.filename, baseDirectory_, source_);
        const MeshCacheKey key{file.string(), m.scale.x, m.scale.y, m.scale.z};
        if (const auto it = meshCache_.find(key); it != meshCache_.end()) return it->second;
        geometry::MeshLoadOptions mo;
        mo.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
        geometry::TriangleMesh raw;
        try {
            raw = geometry::MeshLoader::load(file, mo);
        } catch (const geometry::MeshError& e) {
            throw loadError(source_, "link '" + linkName + "': " + e.what());
        }
        geometry::ConvexHull hull = geometry::computeConvexHull(raw);
        if (hull.dimension < 3) {
            throw loadError(source_, "link '" + linkName + "': mesh '" + m.filename +
                                         "' is flat or degenerate");
        }
        auto shared = std::make_shared<const geometry::TriangleMesh>(std::move(hull.mesh));
        meshCache_.emplace(key, shared);
        return shared;
    }

    const urdf::ModelInterface& model_;
    const std::filesystem::path& baseDirectory_;
    const std::string& source_;
    std::map<MeshCacheKey, std::shared_ptr<const geometry::TriangleMesh>> meshCache_;
};

}  // namespace

std::runtime_error UrdfReader::error(const std::string& source, const std::string& what) {
    return std::runtime_error("URDF " + source + ": " + what);
}

UrdfReader::Contents UrdfReader::read(const std::string& xml,
                                      const std::filesystem::path& baseDirectory,
                                      const std::string& sourceName) {
    const urdf::ModelInterfaceSharedPtr urdfModel = parseUrdf(xml, sourceName);
    urdf::LinkConstSharedPtr root = urdfModel->getRoot();
    if (!root) throw loadError(sourceName, "no root link");
    UrdfTree tree(*urdfModel, baseDirectory, sourceName);
    tree.addLink(*root, -1, -1);
    tree.addChildren(*root, 0);
    return {urdfModel->getName(), std::move(tree.links), std::move(tree.joints)};
}

// urdfdom has already accepted the same text as XML.
std::vector<UrdfReader::DisabledPair> UrdfReader::disabledCollisionPairs(
    const std::string& xml, const std::string& source) {
    std::vector<DisabledPair> out;
    if (xml.find("disable_collisions") == std::string::npos) return out;
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
        throw loadError(source + ":" + std::to_string(doc.ErrorLineNum()),
                        std::string("not well-formed XML: ") + doc.ErrorStr());
    }
    const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
    if (robot == nullptr) return out;
    for (const tinyxml2::XMLElement* e = robot->FirstChildElement("disable_collisions");
         e != nullptr; e = e->NextSiblingElement("disable_collisions")) {
        const char* link1 = e->Attribute("link1");
        const char* link2 = e->Attribute("link2");
        if (link1 == nullptr || link2 == nullptr) {
            throw loadError(source + ":" + std::to_string(e->GetLineNum()),
                            std::string("<disable_collisions>: missing attribute '") +
                                (link1 == nullptr ? "link1" : "link2") + "'");
        }
        out.push_back({link1, link2, e->GetLineNum()});
    }
    return out;
}

}  // namespace hbf::robot
