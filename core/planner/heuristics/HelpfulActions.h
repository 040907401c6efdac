#pragma once

#include "planner/model/MacroAction.h"
#include "planner/model/Problem.h"
#include "planner/backward/RelaxedConnectivityGraph.h"
#include "planner/heuristics/RelaxedPlan.h"

#include <vector>

namespace hbf::planner {

// Successors of a state from its relaxed plan (§3): the relaxed plan's actions applicable in s,
// chained into macro-actions along the plan's causal links — an action a2 follows a1 when a1 is the
// chosen supporter of one of a2's preconditions and a2 applies in the state after a1 — as in the
// author's ha_achieving_macro_sorted. Chains are enumerated depth-first, each relaxed-plan
// constraint being expanded once; longer chains come first, and single actions are dropped when a
// longer chain exists (the author's filter_short). Chains ending in s itself or in the same state
// as an earlier chain are dropped.
class HelpfulActions {
  public:
    explicit HelpfulActions(const Problem& problem) : problem_(problem) {}

    std::vector<MacroAction> compute(const RelaxedPlan& plan, const State& s, bool macros);
    // Every action of the graph applicable in s, one per successor (used when a state is
    // regenerated, so that re-expansion can reach states the helpful actions prune).
    std::vector<MacroAction> allApplicable(const RelaxedConnectivityGraph& graph, const State& s);

    bool applicable(ActionId a, const State& t) const;

  private:
    const Problem& problem_;
};

}  // namespace hbf::planner
