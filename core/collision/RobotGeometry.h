#pragma once

#include "geometry/Pose.h"
#include "geometry/Shape.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hbf::robot {
class RobotModel;
}

namespace hbf::collision {

// What collision checking and motion planning need to know about a robot: rigid links carrying
// shapes, the kinematics that place them, the joint limits, which link pairs never self-collide,
// and where a held object is attached. Built from a robot::RobotModel (fromModel) or, for tests
// and simple robots, directly.
struct RobotGeometry {
    struct LinkShape {
        int link = 0;
        geometry::Shape shape;
        geometry::Pose origin = geometry::Pose::Identity();  // link frame -> shape frame
    };
    // World pose of every link for configuration q; `out` has linkCount() entries on return.
    using LinkPosesFunction = std::function<void(const Eigen::VectorXd& q, std::vector<geometry::Pose>& out)>;

    std::string name;
    std::vector<std::string> linkNames;
    std::vector<LinkShape> shapes;
    LinkPosesFunction linkPoses;
    Eigen::VectorXd lower, upper;
    // Link pairs (i < j) excluded from self-collision: adjacent links and rigidly joined links.
    std::vector<std::pair<int, int>> filteredPairs;
    // The held object's pose is linkPose[toolLink] * grasp.
    int toolLink = -1;
    // Links the held object may touch without it counting as a collision (the hand and fingers).
    std::vector<int> handLinks;
    // Links that no joint moves (the mounted base): never tested against fixtures, since a base
    // bolted to the table touches it at every configuration. Still tested against movable objects
    // and part of swept volumes.
    std::vector<int> staticLinks;

    // Kinematic bounds for conservative checks of straight joint-space segments
    // (CollisionWorld::checkSegment), filled by fromModel; left empty, every sample is tested.
    // movedBy[l]: bit j set when joint j (configuration index) moves link l.
    // axisReach[l][j]: for a revolute joint j that moves link l, a bound on the distance from j's
    //   axis to l's origin over all configurations (the lengths of the joint offsets between them,
    //   plus the full travel of the prismatic joints between them).
    // prismatic[j]: joint j slides; every point it moves moves |dq_j|.
    std::vector<std::uint64_t> movedBy;
    std::vector<std::vector<double>> axisReach;
    std::vector<char> prismatic;
    bool hasMotionBounds() const { return !movedBy.empty(); }
    // How far a point at most `extent` from link's origin moves per unit of joint j: 0 when j does
    // not move the link, 1 for a prismatic j, axisReach[link][j] + extent for a revolute one.
    double pointRate(int link, int j, double extent) const {
        if (!((movedBy[std::size_t(link)] >> j) & 1)) return 0.0;
        return prismatic[std::size_t(j)] ? 1.0 : axisReach[std::size_t(link)][std::size_t(j)] + extent;
    }

    int linkCount() const { return static_cast<int>(linkNames.size()); }
    int dof() const { return static_cast<int>(lower.size()); }
    bool isFiltered(int a, int b) const;

    // Throws std::invalid_argument naming the first inconsistency (bad link index, limits of
    // different sizes or inverted, missing kinematics).
    void validate() const;

    // The robot fixed at `base`. Filtered pairs are the model's adjacentLinkPairs(); the hand is the
    // tool link's parent and every link below it (palm and fingers); static links are the root and
    // the links welded to it by fixed joints.
    static RobotGeometry fromModel(std::shared_ptr<const robot::RobotModel> model,
                                   const geometry::Pose& base = geometry::Pose::Identity());
};

}  // namespace hbf::collision
