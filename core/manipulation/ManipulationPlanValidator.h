#pragma once

#include "manipulation/ManipulationWorld.h"
#include "planner/model/Action.h"
#include "planner/model/PlanValidator.h"

#include <vector>

namespace hbf::manipulation {

// Re-simulates a tabletop plan from the scene's initial state using only the actions' payloads
// (trajectories, grasps, object poses), independently of the planner's model: every trajectory
// must start where the robot is, is re-checked at kDensity = 4x the planner's finest collision
// resolution (the motion planner's certified resolution, itself 4x its search resolution:
// 0.02 / 4 / 4 = 0.00125 rad or m by default) against the fixtures, the robot
// itself AND every movable object at its current pose (the search saw those only through swept
// volumes); grasps must match the object's pose, placements must rest on a support without
// interpenetration, pushed objects must follow the pusher rigidly, Clean / Cook must happen in a
// sink / stove region; finally the scene's goal is checked.
class ManipulationPlanValidator {
  public:
    // How many times denser than the planner's finest check (certifiedResolution) the validator
    // samples every trajectory: a path that grazes an obstacle between the planner's samples fails.
    static constexpr int kDensity = 4;

    explicit ManipulationPlanValidator(const ManipulationWorld& world) : world_(world) {}
    planner::ValidationReport validate(const std::vector<planner::Action>& plan) const;
    double resolution() const { return world_.motionPlanner().certifiedResolution() / kDensity; }

  private:
    const ManipulationWorld& world_;
};

}  // namespace hbf::manipulation
