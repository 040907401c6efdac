#pragma once

#include "planner/backward/BackwardSearch.h"
#include "planner/events/SearchObserver.h"
#include "planner/events/SearchStatistics.h"
#include "planner/forward/SearchSpace.h"
#include "planner/heuristics/HelpfulActions.h"
#include "planner/heuristics/RelaxedPlanHeuristic.h"
#include "planner/model/Control.h"
#include "planner/model/PlannerOptions.h"
#include "planner/model/Problem.h"
#include "planner/model/SearchParams.h"

#include <vector>

namespace hbf::planner {

struct ExpansionResult {
    bool stopped = false;  // cancelled or out of time during the backward search
    bool goalReachable = false;
    bool exhausted = false;
    bool deadEnd =
        false;  // goal unreachable and every relevant sampler exhausted: never regenerate
    double h = kInfinity;
    std::vector<StateId> newSuccessors;  // states generated for the first time, in proposal order
    // The first `helpfulSuccessors` of newSuccessors come from helpful actions (the relaxed plan);
    // the rest from the other applicable actions a regeneration also proposes (choice 4).
    size_t helpfulSuccessors = 0;
    int generation = 0;  // this was the state's generation-th expansion
};

// What both forward searches share: the state space, the backward search with its graph, the
// heuristic, the helpful actions and the counters. One forward expansion of state s = one backward
// search from s (growing the shared graph) + heuristic + successors.
class SearchCore {
  public:
    SearchCore(Problem& problem, const PlannerOptions& options, Control& control,
               SearchObserver* observer);

    StateId root() const { return root_; }
    SearchSpace& space() { return space_; }
    BackwardSearch& backward() { return backward_; }
    Control& control() { return control_; }
    const PlannerOptions& options() const { return options_; }
    // The run's search.* parameters (the options resolved over the problem's preset).
    const SearchParams& params() const { return params_; }
    Problem& problem() { return problem_; }
    SearchObserver* observer() const { return observer_; }

    bool isGoal(StateId id) const { return problem_.isGoal(space_.state(id)); }
    // Marks the state visited (taken from the open list).
    void visit(StateId id);
    ExpansionResult expand(StateId id);
    // False when a re-expansion cannot give anything new: the last one saw every relevant sampler
    // exhausted, already enumerated all applicable actions, and the graph has not grown since.
    bool worthRegenerating(StateId id) const;

    SearchStatistics statistics() const;
    // Goal constraints that were reachable in the relaxation from at least one expanded state.
    const std::vector<bool>& goalEverReached() const { return goalEverReached_; }

  private:
    Problem& problem_;
    const PlannerOptions& options_;
    SearchParams params_;  // before backward_, which keeps a reference to it
    Control& control_;
    SearchObserver* observer_;
    SearchSpace space_;
    BackwardSearch backward_;
    RelaxedPlanHeuristic heuristic_;
    HelpfulActions helpful_;
    StateId root_ = kNoId;
    SearchStatistics stats_;
    std::vector<bool> goalEverReached_;
};

}  // namespace hbf::planner
