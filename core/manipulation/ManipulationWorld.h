#pragma once

#include "collision/CollisionWorld.h"
#include "geometry/Pose.h"
#include "manipulation/ManipulationParams.h"
#include "motion/MotionPlanner.h"
#include "robot/InverseKinematics.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace hbf::manipulation {

// Everything the manipulation samplers, constraints and the plan validator share about one scene,
// built once and never changed afterwards (the planner gets an immutable snapshot):
// the robot, a collision world over the fixtures and movable objects, the motion planner and the
// inverse kinematics. Object indices are the scene's object order; fixture indices its fixture
// order.
class ManipulationWorld {
  public:
    // Throws std::invalid_argument naming what cannot be modelled (an unknown robot, a movable
    // mesh without triangles, an initial configuration of the wrong size).
    static std::shared_ptr<const ManipulationWorld> create(const scene::Scene& scene,
                                                           ManipulationParams params = {});

    ManipulationWorld(const ManipulationWorld&) = delete;
    ManipulationWorld& operator=(const ManipulationWorld&) = delete;

    const scene::Scene& scene() const { return scene_; }
    // The domain's tuning numbers, as the caller resolved them (planio::runParams: defaults,
    // preset, the scene's planner.params, the caller's settings).
    const ManipulationParams& params() const { return params_; }
    const robot::RobotModel& robot() const { return *robot_; }
    const collision::CollisionWorld& collision() const { return collision_; }
    const motion::MotionPlanner& motionPlanner() const { return *motion_; }
    const robot::InverseKinematics& ik() const { return *ik_; }
    const geometry::Pose& base() const { return base_; }
    const Eigen::VectorXd& initialConfiguration() const { return initial_; }
    const Eigen::VectorXd& homeConfiguration() const { return home_; }

    // What the robot can do, as declared (scene::RobotSpec::effectiveCapabilities): whether it
    // grasps (a robot that cannot pushes with its tool, whose orientation does not matter:
    // position-only IK), pushes, from which directions, and whether it is an articulated arm.
    const scene::RobotCapabilities& capabilities() const { return capabilities_; }
    bool canGrasp() const { return capabilities_.grasp; }
    bool articulated() const { return capabilities_.articulated; }

    int objectCount() const { return static_cast<int>(scene_.objects.size()); }
    const scene::MovableObject& object(int i) const {
        return scene_.objects.at(static_cast<size_t>(i));
    }
    int objectIndex(const std::string& id) const;  // -1 when absent
    const geometry::Shape& objectShape(int i) const { return shapes_.at(static_cast<size_t>(i)); }
    geometry::Pose initialPose(int i) const { return object(i).pose.isometry(); }
    // Height of the shape's frame above its lowest point when standing upright.
    double restingOffset(int i) const { return -objectShape(i).localBounds().min().z(); }
    // Half the diagonal of the footprint: how far the object reaches from its centre in x-y.
    double footprintRadius(int i) const;
    // World z of the object's top face at a pose (upright).
    double topOf(int i, const geometry::Pose& pose) const;

    int regionIndex(const std::string& id) const;  // -1 when absent
    const scene::Region& region(int r) const { return scene_.regions.at(static_cast<size_t>(r)); }
    // The region test of docs/scene-format.md: the object's world bounds inside the region's box.
    bool inRegion(int object, const geometry::Pose& pose, int region) const;
    int fixtureIndex(const std::string& id) const;  // -1 when absent
    // Fixtures whose top faces objects may be put on (role table or shelf), as world boxes of the
    // top face (z = the top).
    const std::vector<int>& supportFixtures() const { return supports_; }
    Eigen::AlignedBox3d fixtureTopBox(int fixture) const;
    // The support fixture under an object resting at `pose` (its bottom on the top face, centre
    // above it), or -1.
    int supportUnder(int object, const geometry::Pose& pose) const;
    // Whether `a` at `pa` rests on `b` at `pb` (its bottom on b's top, its centre over b's top).
    bool restsOnObject(int a, const geometry::Pose& pa, int b, const geometry::Pose& pb) const;

    geometry::Pose toolPose(const Eigen::VectorXd& q) const { return robot_->toolPose(q, base_); }

    // The hand (the tool link's parent and the links below it) in the tool frame: one box per
    // collision shape (z along the approach axis, y the fingers' closing axis). Empty for robots
    // without a hand link (the pusher).
    const std::vector<Eigen::AlignedBox3d>& handBoxes() const { return handBoxes_; }
    // The free gap between the fingers along the tool's y axis, m (0 without fingers): declared,
    // or measured from the hand's geometry. An object wider than this across a grasp's closing
    // axis cannot be grasped that way.
    double handOpening() const { return handOpening_; }
    // Whether the object is relocated by pushing: by a robot that pushes and cannot grasp (with
    // its tool), or that grasps, but no grasp fits the object (with its hand).
    bool pushesObject(int i) const {
        return capabilities_.push && (!capabilities_.grasp || pushOnly_.at(static_cast<size_t>(i)));
    }
    // Whether the fingers close around the object along `axis` (a unit vector in the object's
    // frame): its extent along the axis plus 2 mm of clearance fits the opening.
    bool fingersFit(int i, const Eigen::Vector3d& axis) const;

  private:
    ManipulationWorld() = default;

    scene::Scene scene_;
    ManipulationParams params_;
    std::shared_ptr<const robot::RobotModel> robot_;
    collision::CollisionWorld collision_;
    std::unique_ptr<motion::MotionPlanner> motion_;
    std::unique_ptr<robot::InverseKinematics> ik_;
    geometry::Pose base_ = geometry::Pose::Identity();
    Eigen::VectorXd initial_, home_;
    scene::RobotCapabilities capabilities_;
    std::vector<geometry::Shape> shapes_;
    std::vector<int> supports_;
    std::vector<Eigen::AlignedBox3d> handBoxes_;
    double handOpening_ = 0.0;
    std::vector<bool> pushOnly_;
};

}  // namespace hbf::manipulation
