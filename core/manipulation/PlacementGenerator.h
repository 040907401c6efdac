#pragma once

#include "geometry/Pose.h"
#include "manipulation/RelocationTarget.h"
#include "planner/model/Ids.h"
#include "planner/model/State.h"

#include <optional>
#include <vector>

namespace hbf::planner {
struct SamplerContext;
class SamplerStats;
}  // namespace hbf::planner

namespace hbf::manipulation {

class ManipulationDomain;
class ManipulationWorld;

// Whether a free placement (out of a sweep, put down, regrasp) is too close to the robot's base:
// an arm reaches such poses only folded up, and motions to and from them mostly need RRT-Connect.
// Goal regions are taken as given.
bool tooCloseToTheBase(const ManipulationWorld& w, const geometry::Pose& p);

// The placement generator of one relocation: stable poses of one object that satisfy a target,
// drawn uniformly from the target's area, and the tests a drawn or known pose must pass.
class PlacementGenerator {
  public:
    PlacementGenerator(ManipulationDomain& domain, int object, const RelocationTarget& target)
        : d_(domain), object_(object), target_(target) {}

    // Whether a known pose value of the object satisfies the target (a Place's, not a Stack's).
    bool satisfies(planner::ValueId v) const;
    // A stable pose drawn from the target's area, upright, at a random yaw (pushes keep the
    // object's yaw); nullopt when the area is empty or there is no support surface near.
    std::optional<geometry::Pose> propose(planner::SamplerContext& ctx,
                                          const std::optional<geometry::Pose>& current,
                                          const std::optional<geometry::Pose>& basePose) const;
    // Whether a drawn pose is free of the fixtures (and of the object below for a Stack), inside
    // the target region, out of the target sweep, and not too close to the base.
    bool check(const geometry::Pose& p, const std::optional<geometry::Pose>& basePose,
               planner::SamplerStats& stats) const;
    // How good a checked pose is in `state` (lower is better): the number of `otherSweeps` it lies
    // in, plus manip.placement.reach_weight times its horizontal distance from an arm's base, minus
    // manip.placement.clearance_weight times its horizontal clearance from the other objects
    // standing in the state (capped at manip.placement.clearance_cap). A pose in one sweep fewer
    // always wins while the two weighted terms stay under one together.
    double score(const geometry::Pose& p, const planner::State& state,
                 const std::vector<int>& otherSweeps) const;

  private:
    bool pushes() const;

    ManipulationDomain& d_;
    int object_;
    RelocationTarget target_;
};

}  // namespace hbf::manipulation
