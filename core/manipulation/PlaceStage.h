#pragma once

#include "geometry/Pose.h"
#include "manipulation/RelocationTarget.h"
#include "planner/model/Ids.h"

namespace hbf::planner {
struct SampleBatch;
struct SamplerContext;
}  // namespace hbf::planner

namespace hbf::manipulation {

class ManipulationDomain;

// The place stage: Place(q, o, g) (or Stack(q, o, g, base) for an OnObject target) that releases
// the held object at pose p (value v) with grasp g: an IK solution of the grasp at p, clear of the
// fixtures with the object in the hand, from which the hand can leave (handCanLeave). Adds the
// action to the batch and returns true, or records why not in the batch's statistics.
// `baseValue` is the pose value of the object below (Stack only).
bool placeAt(ManipulationDomain& d, planner::SamplerContext& ctx, int object,
             const RelocationTarget& target, const geometry::Pose& p, planner::ValueId v,
             planner::ValueId g, planner::ValueId baseValue, planner::SampleBatch& batch);

}  // namespace hbf::manipulation
