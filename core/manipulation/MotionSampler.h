#pragma once

#include "planner/model/Ids.h"
#include "planner/model/Sampler.h"

#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;

// The sampler of q = v: Move (hand empty) or MoveHolding from the state's configuration to v, in
// every hand context v was sampled for (the home and initial configurations: the state's own
// context). In a context the state is not in, an estimate stands for the motion
// (docs/algorithm.md, choice 17).
std::unique_ptr<planner::Sampler> makeMotionSampler(std::shared_ptr<ManipulationDomain> domain,
                                                    planner::ValueId target);

}  // namespace hbf::manipulation
