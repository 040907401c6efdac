#include "planner/model/PlanValidator.h"

namespace hbf::planner {

ValidationReport PlanValidator::validate(const std::vector<Action>& plan) const {
    ValidationReport r;
    State s = problem_.initialState();
    if (s.size() != problem_.numVariables()) {
        r.message = "the initial state does not assign every variable";
        return r;
    }
    const ConstraintRegistry& reg = problem_.constraints();
    for (size_t i = 0; i < plan.size(); ++i) {
        const Action& a = plan[i];
        const std::string where = "step " + std::to_string(i + 1) + " (" + a.name + ")";
        if (a.estimate) {
            r.failedStep = static_cast<int>(i);
            r.message = where + ": an estimate of the relaxed graph, not an executable action";
            return r;
        }
        for (ConstraintId c : a.preconditions) {
            if (!reg.contains(c)) {
                r.failedStep = static_cast<int>(i);
                r.message = where + ": unknown constraint id " + std::to_string(c);
                return r;
            }
            if (!reg.get(c).holds(s)) {
                r.failedStep = static_cast<int>(i);
                r.message = where + ": precondition '" + problem_.describe(c) + "' does not hold";
                return r;
            }
        }
        for (const Effect& e : a.effects) {
            if (e.var < 0 || e.var >= problem_.numVariables() ||
                !problem_.variable(e.var).values.contains(e.value)) {
                r.failedStep = static_cast<int>(i);
                r.message = where + ": effect on an unknown variable or value";
                return r;
            }
        }
        s = s.apply(a.effects);
    }
    for (ConstraintId g : problem_.goal()) {
        if (!reg.get(g).holds(s)) {
            r.message = "goal '" + problem_.describe(g) + "' does not hold at the end of the plan";
            return r;
        }
    }
    r.valid = true;
    r.message = "plan valid: " + std::to_string(plan.size()) + " actions";
    return r;
}

}  // namespace hbf::planner
