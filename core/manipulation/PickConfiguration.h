#pragma once

#include "collision/CollisionWorld.h"
#include "geometry/Pose.h"
#include "planner/model/Ids.h"

#include <Eigen/Core>

#include <string>

namespace hbf::planner {
class Control;
struct SamplerContext;
}  // namespace hbf::planner

namespace hbf::manipulation {

class ManipulationDomain;

// Whether the hand can back out of (or come into) a grasp at q with the object at p: q's retreat
// exists (ApproachRetreat); where the hand has backed out and where it has risen, the empty hand is
// clear of the fixtures and of the object, and the hand carrying the object with the grasp is
// clear of the fixtures (a Pick leaves that way, a Place arrives that way). The motions through the
// retreat are checked at the certified resolution when they are planned; this is the cheap filter.
// A Pick or Place configuration without one is a trap: every motion out of it would sweep through
// the object just released. Always true for a robot whose hand lifts straight out of its grasps.
bool handCanLeave(ManipulationDomain& d, const Eigen::VectorXd& q, int object,
                  const geometry::Pose& p, const collision::Attachment& grasp,
                  const planner::Control& control);

// The IK stage of a Pick: the configuration that picks `object` at pose p (its value pv) with grasp
// g, an IK solution clear of the fixtures and of the object, from which the hand can leave
// (handCanLeave). Found once per (object, pose value, grasp) and shared by the pick sampler (the
// Pick's configuration) and the motion sampler (where an estimate of a motion carrying the object
// starts). kNoId when there is none; `why` then says why.
planner::ValueId pickConfiguration(ManipulationDomain& d, planner::SamplerContext& ctx, int object,
                                   const geometry::Pose& p, planner::ValueId pv, planner::ValueId g,
                                   std::string* why);

}  // namespace hbf::manipulation
