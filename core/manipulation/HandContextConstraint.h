#pragma once

#include "planner/model/TestConstraint.h"

#include <memory>
#include <vector>

namespace hbf::manipulation {

class ManipulationDomain;

// HandNotIn(o, g): the hand does not hold o with grasp g (for o = -1: the hand is not empty). The
// precondition of a motion estimate (docs/algorithm.md, choice 17): an estimate stands for a
// motion in a hand context the state the graph grows from is not in. Where the state is in that
// context, the real motion from its configuration is planned and the estimate must not stand in
// for it. So the test is a filter on that state alone: it declares no variables, so no action
// achieves it in the relaxation (a Pick writing the held object would, and the never-deleted
// "hand empty" would then let any Pick switch the empty hand's estimates back on).
class HandNotInConstraint final : public planner::TestConstraint {
  public:
    HandNotInConstraint(std::shared_ptr<const ManipulationDomain> domain, int object,
                        planner::ValueId grasp);

    bool holds(const planner::State& state) const override;
    const std::vector<planner::VarId>& variables() const override { return vars_; }
    std::string type() const override { return "HandNotIn"; }
    std::string key() const override;
    std::string describe(const planner::Problem& problem) const override;

  private:
    std::shared_ptr<const ManipulationDomain> domain_;
    int object_;
    planner::ValueId grasp_;
    std::vector<planner::VarId> vars_;  // none (see above)
};

}  // namespace hbf::manipulation
