#pragma once

#include "planner/TestConstraint.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace hbf::manipulation {

class ManipulationDomain;

// p_o ∈ CollisionFreePoses(τ) (the seed slides' MoveHolding): object o at its pose does not touch
// the volume motion τ sweeps. Motions are planned against the fixtures only; this precondition is
// how the backward search learns that o is in the way and must be moved first (DESIGN.md §3).
class CollisionFreeConstraint final : public planner::TestConstraint {
  public:
    CollisionFreeConstraint(std::shared_ptr<const ManipulationDomain> domain, int object,
                            int motion);

    int object() const { return object_; }
    int motion() const { return motion_; }
    bool holds(const planner::State& state) const override;
    // The test itself, for samplers proposing poses.
    bool poseIsFree(planner::ValueId pose) const;
    const std::vector<planner::VarId>& variables() const override { return vars_; }
    std::string type() const override { return "CollisionFree"; }
    std::string key() const override;
    std::string describe(const planner::Problem& problem) const override;

  private:
    std::shared_ptr<const ManipulationDomain> domain_;
    int object_, motion_;
    std::vector<planner::VarId> vars_;
    mutable std::vector<std::int8_t> memo_;  // per pose value id: -1 unknown, 0 / 1
};

}  // namespace hbf::manipulation
