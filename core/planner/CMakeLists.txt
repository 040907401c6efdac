# The HBF planner core (docs/algorithm.md): hybrid model, backward search over the
# relaxed connectivity graph, heuristics, forward searches, control, observer, result, validator.
target_sources(hbf_core PRIVATE
  ActionTable.cpp
  BackwardSearch.cpp
  ConstraintRegistry.cpp
  Control.cpp
  ForwardSearch.cpp
  HelpfulActions.cpp
  PlanValidator.cpp
  Planner.cpp
  Problem.cpp
  RelaxedConnectivityGraph.cpp
  RelaxedPlanHeuristic.cpp
  SamplerRegistry.cpp
  SearchCore.cpp
  SearchEvent.cpp
  StateRegistry.cpp
  ValueTable.cpp
)
