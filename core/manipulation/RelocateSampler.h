#pragma once

#include "manipulation/RelocationTarget.h"
#include "planner/model/Sampler.h"

#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;

// The sampler of a relocation of one object to poses that satisfy a target: InRegion / On a
// fixture (uniform in the area), p_o = v (exactly v), CollisionFree (near the object, outside the
// sweep), hand empty (near the hand), On another object (Stack on its current pose). Composed of
// the placement generator (the poses), the place stage (prehensile robots) and the push stage.
// Existing pose values that satisfy the target are offered before new ones are drawn.
std::unique_ptr<planner::Sampler> makeRelocateSampler(std::shared_ptr<ManipulationDomain> domain,
                                                      int object, const RelocationTarget& target);

}  // namespace hbf::manipulation
