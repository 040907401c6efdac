#pragma once

#include "planner/model/Sampler.h"

#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;

// The sampler of holding = none: puts down whatever the state holds, near the hand.
std::unique_ptr<planner::Sampler> makePutDownSampler(std::shared_ptr<ManipulationDomain> domain);

}  // namespace hbf::manipulation
