#pragma once

#include "geometry/Pose.h"
#include "geometry/Shape.h"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace hbf {
class Rng;
}

namespace hbf::robot {

enum class JointType { Revolute, Continuous, Prismatic, Fixed };

const char* toString(JointType type);

// One collision primitive of a link, placed in the link frame.
struct CollisionShape {
    geometry::Shape shape;
    geometry::Pose origin = geometry::Pose::Identity();
};

// Links are stored in topological order: a link's parent always comes before it, link 0 is the
// root (the robot base, fixed to the `base` pose passed to the kinematics calls).
struct Link {
    std::string name;
    int parent = -1;       // parent link index, -1 for the root
    int parentJoint = -1;  // index into RobotModel::joints() of the joint that moves this link
    std::vector<CollisionShape> collision;
};

struct Joint {
    std::string name;
    JointType type = JointType::Fixed;
    int parentLink = -1;
    int childLink = -1;
    // Parent link frame -> joint frame at q = 0 (URDF <origin>); the child link frame is the joint
    // frame moved by the joint value along / about `axis` (unit, joint frame).
    geometry::Pose origin = geometry::Pose::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    int qIndex = -1;  // index into the configuration vector, -1 for fixed joints
    double lower = 0.0, upper = 0.0;
    double maxVelocity = 0.0, maxEffort = 0.0;
};

struct RobotLoadOptions {
    // Names tried in order for the tool (TCP) frame; the first link that exists wins.
    std::vector<std::string> toolLinkNames{"tcp", "hand_tcp", "tool", "tool0"};
};

// A kinematic tree loaded from URDF: revolute, continuous, prismatic and fixed joints, with joint
// limits and collision geometry. Immutable after loading, so it is shared freely between threads;
// every query is const and allocation-free when the caller's buffers are sized.
class RobotModel {
  public:
    using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

    // Throws std::runtime_error (naming the file and the problem) on a missing file, malformed
    // XML, an unsupported joint type, a loop-free-tree violation or a mesh that fails to load.
    static RobotModel fromUrdfFile(const std::filesystem::path& path,
                                   const RobotLoadOptions& options = {});
    // `baseDirectory` resolves relative and package:// mesh paths; `sourceName` names the text in
    // errors.
    static RobotModel fromUrdfString(const std::string& xml,
                                     const std::filesystem::path& baseDirectory,
                                     const RobotLoadOptions& options = {},
                                     const std::string& sourceName = "<string>");
    // A shipped robot by name ("pusher", "gripper", "panda"): resources/robots/<name>.urdf.
    static RobotModel builtin(const std::string& name);
    static std::vector<std::string> builtinNames();

    const std::string& name() const { return name_; }
    int dof() const { return static_cast<int>(jointNames_.size()); }
    // Names of the movable joints, in configuration-vector order.
    const std::vector<std::string>& jointNames() const { return jointNames_; }
    // Continuous joints report [-pi, pi].
    const Eigen::VectorXd& lowerLimits() const { return lower_; }
    const Eigen::VectorXd& upperLimits() const { return upper_; }
    bool isContinuous(int qIndex) const { return continuous_[static_cast<std::size_t>(qIndex)]; }

    const std::vector<Link>& links() const { return links_; }
    const std::vector<Joint>& joints() const { return joints_; }
    int linkIndex(const std::string& linkName) const;    // -1 when absent
    int jointIndex(const std::string& jointName) const;  // -1 when absent
    // Joint index (into joints()) of configuration entry i.
    int movableJoint(int qIndex) const { return movableJoints_[static_cast<std::size_t>(qIndex)]; }

    int toolLink() const { return toolLink_; }
    const std::string& toolLinkName() const {
        return links_[static_cast<std::size_t>(toolLink_)].name;
    }

    // World pose of every link (indexed like links()). No allocation when out.size() ==
    // links().size().
    void linkPoses(const Eigen::VectorXd& q, const geometry::Pose& base,
                   std::vector<geometry::Pose>& out) const;
    std::vector<geometry::Pose> linkPoses(
        const Eigen::VectorXd& q, const geometry::Pose& base = geometry::Pose::Identity()) const;
    geometry::Pose toolPose(const Eigen::VectorXd& q,
                            const geometry::Pose& base = geometry::Pose::Identity()) const;

    // Geometric Jacobian of the tool frame origin in world coordinates: rows 0-2 linear velocity,
    // rows 3-5 angular velocity, one column per configuration entry. `poses` is scratch space (and
    // holds the link poses afterwards); nothing is allocated when J and poses are sized.
    void toolJacobian(const Eigen::VectorXd& q, const geometry::Pose& base, Jacobian& J,
                      std::vector<geometry::Pose>& poses) const;
    Jacobian toolJacobian(const Eigen::VectorXd& q,
                          const geometry::Pose& base = geometry::Pose::Identity()) const;

    // Link pairs (i < j, sorted) never checked for self-collision: links joined directly by a joint
    // and links connected through fixed joints only (they are one rigid body), plus the pairs the
    // URDF lists as SRDF-style <disable_collisions link1=".." link2=".."/>. Sorted, unique.
    const std::vector<std::pair<int, int>>& adjacentLinkPairs() const { return adjacent_; }
    bool isSelfCollisionFiltered(int linkA, int linkB) const;

    // Uniform in the joint limits (continuous joints: [-pi, pi)).
    Eigen::VectorXd randomConfiguration(Rng& rng) const;
    // Limits clamped; continuous joints wrapped into [-pi, pi).
    Eigen::VectorXd clampToLimits(const Eigen::VectorXd& q) const;
    void clampToLimitsInPlace(Eigen::VectorXd& q) const;
    bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;
    // Configuration whose entries are the middle of each range (0 for continuous joints).
    Eigen::VectorXd middleConfiguration() const;

    // Where the URDF came from ("" for strings).
    const std::filesystem::path& sourcePath() const { return sourcePath_; }

  private:
    void finalise(const RobotLoadOptions& options, const std::string& sourceName);
    // The pairs the URDF's SRDF-style <disable_collisions> elements list, into adjacent_.
    void addDisabledCollisions(const std::string& xml, const std::string& sourceName);

    std::string name_;
    std::filesystem::path sourcePath_;
    std::vector<Link> links_;
    std::vector<Joint> joints_;
    std::vector<std::string> jointNames_;
    std::vector<int> movableJoints_;
    std::vector<bool> continuous_;
    Eigen::VectorXd lower_, upper_;
    int toolLink_ = 0;
    std::vector<int> toolChainJoints_;  // movable joints between root and tool, root first
    std::vector<std::pair<int, int>> adjacent_;
    std::vector<int> rigidGroup_;  // links joined by fixed joints share a group id
};

// The folder holding robots/, meshes etc.: $HBF_RESOURCES_DIR when set, else the compiled-in
// HBF_RESOURCES_DIR (the source tree's resources/).
std::filesystem::path resourcesDirectory();

}  // namespace hbf::robot
