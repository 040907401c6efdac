#include "planner/forward/SearchCore.h"

#include <algorithm>

namespace hbf::planner {

std::vector<ActionId> SearchSpace::path(StateId id) const {
    std::vector<std::vector<ActionId>> pieces;
    for (StateId s = id; s != kNoId && info(s).parent != kNoId; s = info(s).parent)
        pieces.push_back(info(s).creatingActions);
    std::vector<ActionId> out;
    for (auto it = pieces.rbegin(); it != pieces.rend(); ++it)
        out.insert(out.end(), it->begin(), it->end());
    return out;
}

SearchCore::SearchCore(Problem& problem, const PlannerOptions& options, Control& control,
                       SearchObserver* observer)
    : problem_(problem),
      options_(options),
      params_(SearchParams::read(options.resolve(problem.preset()))),
      control_(control),
      observer_(observer),
      backward_(problem, params_, options.seed, control, observer),
      heuristic_(problem, options.heuristic),
      helpful_(problem),
      goalEverReached_(problem.goal().size(), false) {
    root_ = space_.insert(problem.initialState()).first;
    stats_.statesGenerated = 1;
    if (observer_) observer_->onEvent(StateGenerated{root_, kNoId, {}, 0.0});
}

void SearchCore::visit(StateId id) {
    StateInfo& info = space_.info(id);
    if (!info.visited) {
        info.visited = true;
        ++stats_.statesVisited;
    }
}

ExpansionResult SearchCore::expand(StateId id) {
    ExpansionResult r;
    const State s = space_.state(id);  // copy: the registry may grow below
    int generation = 0;
    {
        StateInfo& info = space_.info(id);
        generation = ++info.generations;
        if (generation == 1) ++stats_.statesExpanded;
    }
    ++stats_.expansions;
    const GrowthResult growth = backward_.grow(s, id, generation);
    if (growth.stopped) {
        r.stopped = true;
        return r;
    }
    RelaxedConnectivityGraph& graph = backward_.graph();
    for (size_t i = 0; i < problem_.goal().size(); ++i) {
        if (graph.reached(problem_.goal()[i])) goalEverReached_[i] = true;
    }
    if (observer_) {
        GraphReachability reach{id, {}, {}, {}};
        for (ConstraintId c : graph.constraintNodes()) {
            if (graph.satisfied(c)) reach.satisfied.push_back(c);
            if (graph.reached(c)) reach.reached.push_back(c);
        }
        for (ActionId a : graph.actionNodes()) {
            if (graph.actionReached(a)) reach.reachedActions.push_back(a);
        }
        observer_->onEvent(std::move(reach));
    }
    r.goalReachable = growth.goalReachable;
    r.exhausted = growth.exhausted;
    std::vector<MacroAction> successors;
    size_t helpfulCount = 0;
    if (growth.goalReachable) {
        RelaxedPlan plan;
        r.h = heuristic_.evaluate(graph, plan);
        if (observer_) observer_->onEvent(ApproximatePlan{id, plan.actions, r.h});
        successors = helpful_.compute(plan, s, params_.macroActions);
        helpfulCount = successors.size();
        if (generation >= 2) {
            // Regeneration also proposes every applicable action of the (grown) graph: the helpful
            // actions prune, and a search that is asked again must be able to reach what they cut.
            for (MacroAction& m : helpful_.allApplicable(graph, s)) {
                const bool dup =
                    std::any_of(successors.begin(), successors.end(),
                                [&](const MacroAction& x) { return x.result == m.result; });
                if (!dup) successors.push_back(std::move(m));
            }
        }
    } else if (growth.exhausted) {
        r.deadEnd = true;
        ++stats_.deadEnds;
    }
    const double g = space_.info(id).g;
    r.generation = generation;
    for (size_t i = 0; i < successors.size(); ++i) {
        const MacroAction& m = successors[i];
        ++stats_.successors;
        const auto [sid, isNew] = space_.insert(m.result);
        if (!isNew) continue;
        double cost = 0.0;
        for (ActionId a : m.actions) cost += problem_.actions().get(a).cost;
        StateInfo& si = space_.info(sid);
        si.parent = id;
        si.creatingActions = m.actions;
        si.g = g + cost;
        ++stats_.statesGenerated;
        if (observer_) observer_->onEvent(StateGenerated{sid, id, m.actions, si.g});
        r.newSuccessors.push_back(sid);
        if (i < helpfulCount) ++r.helpfulSuccessors;
    }
    StateInfo& info = space_.info(id);
    info.h = r.h;
    info.goalReachable = r.goalReachable;
    info.exhausted = r.exhausted;
    info.graphVersion = graph.version();
    if (observer_) {
        observer_->onEvent(StateExpanded{id, info.parent, info.creatingActions, info.g, r.h,
                                         generation, r.goalReachable, r.exhausted,
                                         static_cast<int>(r.newSuccessors.size())});
        observer_->onEvent(StatisticsUpdate{statistics()});
    }
    return r;
}

bool SearchCore::worthRegenerating(StateId id) const {
    const StateInfo& info = space_.info(id);
    if (info.generations == 0) return true;
    if (!info.exhausted) return true;
    if (!info.goalReachable) return false;  // a dead end
    if (info.generations < 2) return true;  // the full expansion has not run yet
    return info.graphVersion != backward_.graph().version();
}

SearchStatistics SearchCore::statistics() const {
    SearchStatistics s = stats_;
    s.timeSeconds = control_.elapsedSeconds();
    s.samplerCalls = backward_.samplerCalls();
    s.backwardIterations = backward_.queuePops();
    s.samplesTried = backward_.samplesTried();
    s.samplesAccepted = backward_.samplesAccepted();
    s.graphConstraints = static_cast<std::int64_t>(backward_.graph().constraintNodes().size());
    s.graphActions = static_cast<std::int64_t>(backward_.graph().actionNodes().size());
    s.graphEdges = backward_.graph().numEdges();
    s.samplers = static_cast<std::int64_t>(backward_.samplers().size());
    return s;
}

}  // namespace hbf::planner
