#pragma once

#include "planner/model/TestConstraint.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace hbf::manipulation {

class ManipulationDomain;

// p_o ∈ CollisionFreePoses(τ) (the seed slides' MoveHolding): object o at its pose does not touch
// the volume motion τ sweeps. Motions are planned against the fixtures only; this precondition is
// how the backward search learns that o is in the way and must be moved first.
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
};

// SweepClear(τ): every object that is neither moved by motion τ nor one of its blockers
// (MotionRecord::blockers: those it sweeps through where they stood when it was sampled) is clear
// of τ's sweep. One condition per motion instead of one per object: with 28 cylinders (the paper's
// P5) a motion had 27 CollisionFree conditions, nearly all of them about objects far away, and the
// graph grew to 17 000 constraints in three expansions. The test still reads every covered
// object's pose, so an action is applicable only where its motion is really collision-free
// (docs/manipulation.md, "Collision conditions").
class SweepClearConstraint final : public planner::TestConstraint {
  public:
    SweepClearConstraint(std::shared_ptr<const ManipulationDomain> domain, int motion);

    int motion() const { return motion_; }
    // The objects the test covers (ascending).
    const std::vector<int>& objects() const { return objects_; }
    bool holds(const planner::State& state) const override;
    // The covered objects that touch the sweep where they stand in a state.
    std::vector<int> blockersIn(const planner::State& state) const;
    const std::vector<planner::VarId>& variables() const override { return vars_; }
    std::string type() const override { return "SweepClear"; }
    std::string key() const override { return std::to_string(motion_); }
    std::string describe(const planner::Problem& problem) const override;

  private:
    std::shared_ptr<const ManipulationDomain> domain_;
    int motion_;
    std::vector<int> objects_;
    std::vector<planner::VarId> vars_;
};

}  // namespace hbf::manipulation
