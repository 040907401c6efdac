#pragma once

#include "planner/model/Action.h"
#include "planner/model/Problem.h"

#include <string>
#include <vector>

namespace hbf::planner {

struct ValidationReport {
    bool valid = false;
    int failedStep = -1;  // index of the first action whose precondition fails; -1 otherwise
    std::string message;  // what failed, in words; "plan valid: N actions" when valid
};

// Re-simulates a plan from the problem's initial state, independently of the search: every
// precondition of every action is checked through the constraint's own holds() (not the search's
// fast path), every effect must name a known variable and value, and the final state must satisfy
// every goal constraint.
class PlanValidator {
  public:
    explicit PlanValidator(const Problem& problem) : problem_(problem) {}
    ValidationReport validate(const std::vector<Action>& plan) const;

  private:
    const Problem& problem_;
};

}  // namespace hbf::planner
