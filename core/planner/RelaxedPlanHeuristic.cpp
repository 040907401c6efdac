#include "planner/RelaxedPlanHeuristic.h"

#include <stdexcept>

namespace hbf::planner {

double RelaxedPlanHeuristic::evaluate(RelaxedConnectivityGraph& graph, RelaxedPlan& plan) {
    if (!graph.goalReached())
        throw std::logic_error("RelaxedPlanHeuristic::evaluate: goal not reachable");
    graph.computeCosts(kind_ == HeuristicKind::Max);
    plan = RelaxedPlan{};
    ++stamp_;
    for (ConstraintId g : graph.goal()) extract(graph, g, plan);
    switch (kind_) {
        case HeuristicKind::Zero:
            return 0.0;
        case HeuristicKind::Add:
        case HeuristicKind::Max:
            return graph.goalCost();
        case HeuristicKind::Ff:
            return plan.cost;
    }
    return plan.cost;
}

void RelaxedPlanHeuristic::extract(const RelaxedConnectivityGraph& graph, ConstraintId root,
                                   RelaxedPlan& plan) {
    // Iterative post-order walk (relaxed plans can be long): a constraint is visited once; its best
    // supporter's preconditions are extracted before the supporter is appended. Best supporters
    // form an acyclic graph (a supporter's cost was final before it lowered the constraint's cost),
    // so an action met again is always finished already.
    struct Frame {
        ConstraintId c;
        ActionId a;
        size_t next;
    };
    std::vector<Frame> stack;
    auto enter = [&](ConstraintId c) {
        if (markC_.size() <= static_cast<size_t>(c))
            markC_.resize(static_cast<size_t>(c) * 2 + 16, -1);
        if (markC_[static_cast<size_t>(c)] == stamp_) return;
        markC_[static_cast<size_t>(c)] = stamp_;
        if (graph.satisfied(c)) return;
        const ActionId a = graph.supporter(c);
        if (a == kNoId)
            throw std::logic_error("relaxed plan: reachable constraint without a supporter");
        if (markA_.size() <= static_cast<size_t>(a)) {
            markA_.resize(static_cast<size_t>(a) * 2 + 16, -1);
            indexA_.resize(markA_.size(), -1);
        }
        if (markA_[static_cast<size_t>(a)] == stamp_) {
            const std::int32_t i = indexA_[static_cast<size_t>(a)];
            if (i < 0) throw std::logic_error("relaxed plan: cyclic best supporters");
            plan.supported[static_cast<size_t>(i)].push_back(c);
            return;
        }
        markA_[static_cast<size_t>(a)] = stamp_;
        indexA_[static_cast<size_t>(a)] = -1;
        stack.push_back({c, a, 0});
    };
    enter(root);
    while (!stack.empty()) {
        Frame& f = stack.back();
        const auto& pre = graph.preconditions(f.a);
        if (f.next < pre.size()) {
            const ConstraintId p = pre[f.next++];
            enter(p);  // may reallocate `stack`: `f` is not used after this
            continue;
        }
        const Frame done = f;
        stack.pop_back();
        indexA_[static_cast<size_t>(done.a)] = static_cast<std::int32_t>(plan.actions.size());
        plan.actions.push_back(done.a);
        plan.supported.push_back({done.c});
        plan.cost += problem_.actions().get(done.a).cost;
    }
}

}  // namespace hbf::planner
