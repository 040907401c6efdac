#pragma once

#include "collision/CollisionWorld.h"
#include "geometry/Pose.h"
#include "manipulation/RelocationTarget.h"
#include "planner/model/Ids.h"
#include "planner/model/State.h"

#include <Eigen/Core>

#include <vector>

namespace hbf::planner {
struct SampleBatch;
struct SamplerContext;
}  // namespace hbf::planner

namespace hbf::manipulation {

class ManipulationDomain;

// The push stage of one relocation: Push(q1, q2, o, p1, p2), o moved on a straight line from p1
// towards p2, keeping its orientation. A robot that cannot grasp pushes with its tool (the disk);
// a robot that grasps pushes, with its hand, the objects no grasp fits. Each adds the action to
// the batch and returns true, or records why not in the batch's statistics.
class PushStage {
  public:
    PushStage(ManipulationDomain& domain, int object, const RelocationTarget& target)
        : d_(domain), object_(object), target_(target) {}

    // The disk approaches from behind o, closes the gap, and pushes o in a straight line. The path
    // is checked against the fixtures with o carried rigidly (the contact offset is constant along
    // a straight push).
    bool push(planner::SamplerContext& ctx, const geometry::Pose& p1, planner::ValueId p1v,
              const geometry::Pose& p2, planner::SampleBatch& batch);

    // The hand of a prehensile robot: the tool points down with its x axis along the push, the
    // lowest point of the hand a clearance above the object's bottom; the hand shapes at the
    // object's height lead by their extent along x. The hand comes down at a standoff behind the
    // object (the Move to q1), closes the gap, then pushes along a straight line in the workspace:
    // a chain of IK solutions a step apart, each seeded from the one before (an arm's joint-space
    // interpolation between far-apart solutions is no straight line), the object carried rigidly.
    // Every segment is collision-checked against the fixtures (the object included), and the
    // other objects enter as CollisionFree on the approach's and the push's sweeps.
    bool handPush(planner::SamplerContext& ctx, const geometry::Pose& p1, planner::ValueId p1v,
                  const geometry::Pose& p2, planner::SampleBatch& batch);

  private:
    bool pushAction(const planner::State& s, planner::SampleBatch& batch,
                    const std::vector<Eigen::VectorXd>& path, const collision::Attachment& att,
                    planner::ValueId p1v, const geometry::Pose& p2,
                    std::vector<geometry::Pose> objectPath);
    double objectReach(const geometry::Pose& p1, const Eigen::Vector3d& dir) const;
    double pusherRadius() const;

    ManipulationDomain& d_;
    int object_;
    RelocationTarget target_;
};

}  // namespace hbf::manipulation
