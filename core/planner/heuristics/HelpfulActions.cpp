#include "planner/heuristics/HelpfulActions.h"

#include <algorithm>
#include <functional>
#include <unordered_map>
#include <unordered_set>

namespace hbf::planner {

bool HelpfulActions::applicable(ActionId a, const State& t) const {
    const ConstraintRegistry& reg = problem_.constraints();
    const Action& action = problem_.actions().get(a);
    if (action.estimate) return false;  // relaxed graph only (Action::estimate)
    for (ConstraintId c : action.preconditions) {
        if (!reg.holds(c, t)) return false;
    }
    return true;
}

std::vector<MacroAction> HelpfulActions::compute(const RelaxedPlan& plan, const State& s,
                                                 bool macros) {
    std::vector<MacroAction> out;
    std::vector<State> seen{s};
    auto record = [&](const std::vector<ActionId>& seq, const State& t) {
        if (seq.empty()) return;
        for (const State& u : seen) {
            if (u == t) return;
        }
        seen.push_back(t);
        out.push_back({seq, t});
    };
    const ActionTable& actions = problem_.actions();
    if (!macros) {
        for (ActionId a : plan.actions) {
            if (applicable(a, s)) record({a}, s.apply(actions.get(a).effects));
        }
        return out;
    }
    // Relaxed-plan consumers of each constraint, in plan order.
    std::unordered_map<ConstraintId, std::vector<size_t>> consumers;
    for (size_t j = 0; j < plan.actions.size(); ++j) {
        for (ConstraintId p : actions.get(plan.actions[j]).preconditions) consumers[p].push_back(j);
    }
    std::unordered_set<ConstraintId> expanded;
    std::vector<ActionId> seq;
    auto supportedNext = [&](size_t j) {
        std::vector<ConstraintId> next;
        for (ConstraintId c : plan.supported[j]) {
            if (expanded.insert(c).second) next.push_back(c);
        }
        return next;
    };
    std::function<void(const State&, const std::vector<ConstraintId>&)> dfs =
        [&](const State& t, const std::vector<ConstraintId>& frontier) {
            bool extended = false;
            std::vector<size_t> tried;
            for (ConstraintId c : frontier) {
                auto it = consumers.find(c);
                if (it == consumers.end()) continue;
                for (size_t j : it->second) {
                    const ActionId a = plan.actions[j];
                    if (std::find(tried.begin(), tried.end(), j) != tried.end()) continue;
                    tried.push_back(j);
                    if (std::find(seq.begin(), seq.end(), a) != seq.end() || !applicable(a, t))
                        continue;
                    extended = true;
                    const auto next = supportedNext(j);
                    seq.push_back(a);
                    dfs(t.apply(actions.get(a).effects), next);
                    seq.pop_back();
                }
            }
            if (!extended) record(seq, t);
        };
    for (size_t j = 0; j < plan.actions.size(); ++j) {
        const ActionId a = plan.actions[j];
        if (!applicable(a, s)) continue;
        const auto next = supportedNext(j);
        seq.assign(1, a);
        dfs(s.apply(actions.get(a).effects), next);
    }
    std::stable_sort(out.begin(), out.end(), [](const MacroAction& x, const MacroAction& y) {
        return x.actions.size() > y.actions.size();
    });
    if (!out.empty() && out.front().actions.size() >= 2) {
        out.erase(std::remove_if(out.begin(), out.end(),
                                 [](const MacroAction& m) { return m.actions.size() < 2; }),
                  out.end());
    }
    return out;
}

std::vector<MacroAction> HelpfulActions::allApplicable(const RelaxedConnectivityGraph& graph,
                                                       const State& s) {
    std::vector<MacroAction> out;
    for (ActionId a : graph.actionNodes()) {
        if (!graph.actionReached(a) || !applicable(a, s)) continue;
        State t = s.apply(problem_.actions().get(a).effects);
        if (t == s) continue;
        out.push_back({{a}, std::move(t)});
    }
    return out;
}

}  // namespace hbf::planner
