#pragma once

#include "planner/model/Ids.h"
#include "planner/model/Sampler.h"

#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;

// The sampler of holding = o, grasp = g and p_o = held: Pick(q, o, g) at the object's pose in the
// state, for every grasp of o (or just g, kNoId: every grasp) that has a pick configuration
// (pickConfiguration). A grasp that does not work where the object stands may work elsewhere:
// then picks from other poses are offered too, whose p_o = p' precondition asks for a Place with
// another grasp first (the regrasp, the paper's P3).
std::unique_ptr<planner::Sampler> makePickSampler(std::shared_ptr<ManipulationDomain> domain,
                                                  int object, planner::ValueId grasp);

}  // namespace hbf::manipulation
