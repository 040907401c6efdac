#pragma once

#include "planner/model/Sampler.h"

#include <memory>
#include <vector>

namespace hbf::manipulation {

class ManipulationDomain;

// The sampler of SweepClear(τ): moves the covered objects that stand in τ's sweep in the state out
// of it (each as CollisionFree(o, τ)'s sampler would). In the relaxation one such relocation
// achieves the condition (the samplers' achievers are linked to what they serve), like the
// per-object conditions of the others.
std::unique_ptr<planner::Sampler> makeSweepClearSampler(std::shared_ptr<ManipulationDomain> domain,
                                                        int motion, std::vector<int> objects);

}  // namespace hbf::manipulation
