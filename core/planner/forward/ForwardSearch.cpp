#include "planner/forward/ForwardSearch.h"

#include "planner/forward/GreedyBestFirstSearch.h"
#include "planner/forward/HillClimbingSearch.h"

#include <deque>
#include <queue>
#include <tuple>

namespace hbf::planner {

std::unique_ptr<ForwardSearch> ForwardSearch::create(SearchKind kind) {
    switch (kind) {
        case SearchKind::HillClimbing:
            return std::make_unique<HillClimbingSearch>();
        case SearchKind::GreedyBestFirst:
            return std::make_unique<GreedyBestFirstSearch>();
    }
    return std::make_unique<GreedyBestFirstSearch>();
}

std::optional<SearchOutcome> ForwardSearch::beforeExpansion(SearchCore& core) {
    Control& control = core.control();
    if (control.isCancelled()) return SearchOutcome::Cancelled;
    if (control.timeExpired()) return SearchOutcome::TimeLimit;
    if (control.iterationLimitReached(core.statistics().expansions))
        return SearchOutcome::IterationLimit;
    if (!control.awaitExpansion()) return SearchOutcome::Cancelled;
    if (control.timeExpired()) return SearchOutcome::TimeLimit;
    return std::nullopt;
}

namespace {

std::optional<SearchOutcome> stoppedOutcome(SearchCore& core) {
    return core.control().isCancelled() ? SearchOutcome::Cancelled : SearchOutcome::TimeLimit;
}

}  // namespace

SearchRun GreedyBestFirstSearch::run(SearchCore& core) {
    // (priority, insertion order, state): min-heap, FIFO among equal priorities.
    using Entry = std::tuple<double, std::int64_t, StateId>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    std::int64_t order = 0;
    open.emplace(0.0, order++, core.root());
    while (!open.empty()) {
        const StateId id = std::get<2>(open.top());
        if (core.isGoal(id)) {
            core.visit(id);
            return {SearchOutcome::Solved, id};
        }
        if (!core.worthRegenerating(id)) {
            open.pop();
            continue;
        }
        if (auto stop = beforeExpansion(core)) return {*stop, kNoId};
        open.pop();
        core.visit(id);
        const ExpansionResult r = core.expand(id);
        if (r.stopped) return {*stoppedOutcome(core), kNoId};
        if (r.deadEnd) continue;
        // Regeneration is exploration, not progress: the k-th expansion re-queues the state with
        // h + k, and the non-helpful successors a regeneration proposes (choice 4) with it, ahead
        // of it (docs/algorithm.md, choice 15 as amended 2026-12-16). Helpful successors get
        // the parent's h (deferred evaluation).
        const double h = r.goalReachable ? r.h : kInfinity;
        const double penalty = core.params().regenerationPenalty;
        for (size_t i = 0; i < r.newSuccessors.size(); ++i) {
            const double p = i < r.helpfulSuccessors ? h : h + penalty * r.generation;
            open.emplace(p, order++, r.newSuccessors[i]);
        }
        if (core.worthRegenerating(id)) open.emplace(h + penalty * r.generation, order++, id);
    }
    return {SearchOutcome::Exhausted, kNoId};
}

SearchRun HillClimbingSearch::run(SearchCore& core) {
    std::deque<StateId> queue{core.root()};
    std::deque<StateId> reserve;
    double hMin = kInfinity;
    while (true) {
        if (queue.empty()) {
            // Requeue what improvements dropped, keeping only states that can still change.
            for (StateId s : reserve) {
                if (core.worthRegenerating(s)) queue.push_back(s);
            }
            reserve.clear();
            if (queue.empty()) return {SearchOutcome::Exhausted, kNoId};
        }
        const StateId id = queue.front();
        if (core.isGoal(id)) {
            core.visit(id);
            return {SearchOutcome::Solved, id};
        }
        if (!core.worthRegenerating(id)) {
            queue.pop_front();
            continue;
        }
        if (auto stop = beforeExpansion(core)) return {*stop, kNoId};
        queue.pop_front();
        core.visit(id);
        const ExpansionResult r = core.expand(id);
        if (r.stopped) return {*stoppedOutcome(core), kNoId};
        if (r.deadEnd) continue;
        if (r.goalReachable && r.h < hMin) {
            hMin = r.h;
            for (StateId s : queue) {
                if (s != core.root()) reserve.push_back(s);
            }
            queue.assign(r.newSuccessors.begin(), r.newSuccessors.end());
            queue.push_back(id);
            if (id != core.root()) queue.push_back(core.root());
        } else {
            for (StateId next : r.newSuccessors) queue.push_back(next);
            if (core.worthRegenerating(id)) queue.push_back(id);
        }
    }
}

}  // namespace hbf::planner
