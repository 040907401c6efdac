#pragma once

#include "planner/model/Sampler.h"

#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;

// The sampler of cleaned(o) = yes (cook false) or cooked(o) = yes (cook true): Clean(o) in a sink
// region, Cook(o) in a stove region (of a clean object). Discrete: one batch with every such
// action, then exhausted.
std::unique_ptr<planner::Sampler> makeAttributeSampler(std::shared_ptr<ManipulationDomain> domain,
                                                       int object, bool cook);

}  // namespace hbf::manipulation
