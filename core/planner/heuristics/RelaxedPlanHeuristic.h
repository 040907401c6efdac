#pragma once

#include "planner/model/PlannerOptions.h"
#include "planner/backward/RelaxedConnectivityGraph.h"
#include "planner/heuristics/RelaxedPlan.h"

#include <cstdint>
#include <vector>

namespace hbf::planner {

// The heuristics of HBF over the relaxed connectivity graph, for the graph's current state:
//  zero: H_0 = 0 (the backward search only proposes successors);
//  add / max: h_add / h_max of the goal (generalised Dijkstra, §3);
//  ff: H_FF, the cost (= length for unit costs) of the FF relaxed plan extracted backwards from the
//      goal through h_add best supporters.
// The relaxed plan is always extracted (with h_max supporters for `max`, h_add otherwise): it is
// the approximate plan and the source of the helpful actions whatever heuristic orders the search.
class RelaxedPlanHeuristic {
  public:
    RelaxedPlanHeuristic(const Problem& problem, HeuristicKind kind)
        : problem_(problem), kind_(kind) {}

    // Requires graph.goalReached(). Returns h and fills `plan`.
    double evaluate(RelaxedConnectivityGraph& graph, RelaxedPlan& plan);

  private:
    void extract(const RelaxedConnectivityGraph& graph, ConstraintId c, RelaxedPlan& plan);
    bool inPlan(ActionId a) const;   // finished in the plan being extracted
    bool onStack(ActionId a) const;  // selected, its preconditions being extracted
    ActionId chooseSupporter(const RelaxedConnectivityGraph& graph, ConstraintId c) const;
    void hintSupporters(const RelaxedConnectivityGraph& graph, ActionId consumer);

    const Problem& problem_;
    HeuristicKind kind_;
    std::vector<std::int64_t> markC_, markA_;
    std::vector<std::int32_t> indexA_;
    std::vector<std::int64_t> hintStamp_;
    std::vector<ActionId> hint_;
    std::vector<ConstraintId> open_;
    std::vector<ActionId> candidates_;
    std::int64_t stamp_ = 0;
};

}  // namespace hbf::planner
