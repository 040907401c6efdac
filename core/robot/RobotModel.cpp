#include "robot/RobotModel.h"

#include "robot/UrdfReader.h"
#include "util/Random.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#ifndef HBF_RESOURCES_DIR
#define HBF_RESOURCES_DIR ""
#endif

namespace hbf::robot {

namespace {

constexpr double kPi = std::numbers::pi;

std::runtime_error loadError(const std::string& source, const std::string& what) {
    return UrdfReader::error(source, what);
}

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
    UrdfReader::Contents contents = UrdfReader::read(xml, baseDirectory, sourceName);
    RobotModel model;
    model.name_ = std::move(contents.name);
    model.links_ = std::move(contents.links);
    model.joints_ = std::move(contents.joints);
    model.finalise(options, sourceName);
    model.addDisabledCollisions(xml, sourceName);
    return model;
}

void RobotModel::addDisabledCollisions(const std::string& xml, const std::string& sourceName) {
    for (const UrdfReader::DisabledPair& pair :
         UrdfReader::disabledCollisionPairs(xml, sourceName)) {
        const int ia = linkIndex(pair.link1), ib = linkIndex(pair.link2);
        if (ia < 0 || ib < 0 || ia == ib) {
            throw loadError(sourceName + ":" + std::to_string(pair.line),
                            "<disable_collisions link1=\"" + pair.link1 + "\" link2=\"" +
                                pair.link2 + "\">: needs two different existing links");
        }
        adjacent_.emplace_back(std::min(ia, ib), std::max(ia, ib));
    }
    std::sort(adjacent_.begin(), adjacent_.end());
    adjacent_.erase(std::unique(adjacent_.begin(), adjacent_.end()), adjacent_.end());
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
