#pragma once

#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;

// Registers the tabletop samplers with the domain's problem, per constraint type:
// "equality" (q = v: Move / MoveHolding; holding = o, grasp = g, p_o = held: Pick; p_o = v: Place
// or Push to v; holding = none: put the held object down; cleaned / cooked = yes: Clean / Cook),
// "InRegion" and "On" (Place, Push, Stack) and "CollisionFree" (move the object out of the way).
void registerSamplers(const std::shared_ptr<ManipulationDomain>& domain);

}  // namespace hbf::manipulation
