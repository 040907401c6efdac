#pragma once

#include "planner/model/TestConstraint.h"

#include <memory>
#include <vector>

namespace hbf::manipulation {

class ManipulationDomain;

// On(o, base): o rests on a fixture's top face (reads p_o) or on top of another movable object
// (reads p_o and p_base; achieved by Stack on the base's current pose).
class OnConstraint final : public planner::TestConstraint {
  public:
    // Exactly one of fixture / baseObject is >= 0.
    OnConstraint(std::shared_ptr<const ManipulationDomain> domain, int object, int fixture,
                 int baseObject);

    int object() const { return object_; }
    int fixture() const { return fixture_; }
    int baseObject() const { return base_; }
    bool holds(const planner::State& state) const override;
    const std::vector<planner::VarId>& variables() const override { return vars_; }
    std::string type() const override { return "On"; }
    std::string key() const override;
    std::string describe(const planner::Problem& problem) const override;

  private:
    std::shared_ptr<const ManipulationDomain> domain_;
    int object_, fixture_, base_;
    std::vector<planner::VarId> vars_;
};

}  // namespace hbf::manipulation
