#include "planner/heuristics/RelaxedPlanHeuristic.h"

#include <algorithm>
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

bool RelaxedPlanHeuristic::inPlan(ActionId a) const {
    const auto i = static_cast<size_t>(a);
    return i < markA_.size() && markA_[i] == stamp_ && indexA_[i] >= 0;
}

bool RelaxedPlanHeuristic::onStack(ActionId a) const {
    const auto i = static_cast<size_t>(a);
    return i < markA_.size() && markA_[i] == stamp_ && indexA_[i] < 0;
}

ActionId RelaxedPlanHeuristic::chooseSupporter(const RelaxedConnectivityGraph& graph,
                                               ConstraintId c) const {
    // Hoffmann's FF marks the add effects of every selected action as achieved: an action already
    // in the plan that achieves c supports it at no extra cost (docs/algorithm.md, choice 16).
    for (ActionId a : graph.achievers(c)) {
        if (inPlan(a)) return a;
    }
    const auto i = static_cast<size_t>(c);
    if (i < hintStamp_.size() && hintStamp_[i] == stamp_) return hint_[i];
    return graph.supporter(c);
}

void RelaxedPlanHeuristic::hintSupporters(const RelaxedConnectivityGraph& graph,
                                          ActionId consumer) {
    // The consumer's open preconditions are supported together (FF's "marked true" within a
    // layer): when the best supporter of one precondition also achieves another, that one action
    // supports both instead of two. Without this, Place(q, o, g) after a Pick counted two picks
    // (the best supporter of `holding = o` was a pick with another grasp than the one `grasp = g`
    // needs), and every state with o displaced paid for the second one.
    open_.clear();
    for (ConstraintId p : graph.preconditions(consumer)) {
        const auto i = static_cast<size_t>(p);
        if (i < markC_.size() && markC_[i] == stamp_) continue;
        if (graph.satisfied(p)) continue;
        open_.push_back(p);
    }
    if (open_.size() < 2) return;
    candidates_.clear();
    for (ConstraintId p : open_) {
        const ActionId a = graph.supporter(p);
        if (a == kNoId || onStack(a)) continue;
        if (std::find(candidates_.begin(), candidates_.end(), a) == candidates_.end())
            candidates_.push_back(a);
    }
    auto achieves = [&](ActionId a, ConstraintId p) {
        const auto& ach = graph.achieved(a);
        return std::find(ach.begin(), ach.end(), p) != ach.end();
    };
    auto coverage = [&](ActionId a) {
        int n = 0;
        for (ConstraintId p : open_) n += achieves(a, p) ? 1 : 0;
        return n;
    };
    for (ConstraintId p : open_) {
        ActionId best = graph.supporter(p);
        int bestCover = best == kNoId ? -1 : coverage(best);
        for (ActionId a : candidates_) {
            if (a == best || !achieves(a, p)) continue;
            const int n = coverage(a);
            if (n > bestCover) {
                best = a;
                bestCover = n;
            }
        }
        const auto i = static_cast<size_t>(p);
        if (hintStamp_.size() <= i) {
            hintStamp_.resize(i * 2 + 16, -1);
            hint_.resize(hintStamp_.size(), kNoId);
        }
        hintStamp_[i] = stamp_;
        hint_[i] = best;
    }
}

void RelaxedPlanHeuristic::extract(const RelaxedConnectivityGraph& graph, ConstraintId root,
                                   RelaxedPlan& plan) {
    // Iterative post-order walk (relaxed plans can be long): a constraint is visited once; its
    // supporter's preconditions are extracted before the supporter is appended. The supporter is
    // an action already in the plan that achieves the constraint if there is one, else the one
    // its consumer chose for several of its preconditions together, else the h_add best supporter
    // (chooseSupporter, hintSupporters). Every candidate is the best supporter of some constraint
    // (or already finished), and best supporters form an acyclic graph (a supporter's cost was
    // final before it lowered the constraint's cost), so an action met again is finished already.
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
        const ActionId a = chooseSupporter(graph, c);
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
        hintSupporters(graph, a);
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
