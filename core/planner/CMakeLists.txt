# The HBF planner core (docs/algorithm.md), in layers that follow the search's structure, as Fast
# Downward keeps search, evaluators and open lists apart:
#   model/       the hybrid model: variables, value tables, states, constraints, actions, templates,
#                samplers, the problem, control and options, the independent plan validator
#   events/      what a search reports: events, the observer interface, statistics
#   backward/    the backward search over the relaxed connectivity graph (samplers are called here)
#   heuristics/  relaxed plans, h_FF / h_add / h_max, helpful actions
#   forward/     the forward searches (hill climbing, greedy best-first) over the model's states
#   Planner.*    one planning run: the forward search driving the backward search, and its Result
hbf_core_library(planner SOURCES
  model/ActionTable.cpp
  model/ConstraintRegistry.cpp
  model/Control.cpp
  model/PlannerOptions.cpp
  model/PlanValidator.cpp
  model/Problem.cpp
  model/Sampler.cpp
  model/SamplerRegistry.cpp
  model/SearchParams.cpp
  model/StateRegistry.cpp
  model/ValueTable.cpp
  events/SearchEvent.cpp
  backward/BackwardSearch.cpp
  backward/RelaxedConnectivityGraph.cpp
  heuristics/HelpfulActions.cpp
  heuristics/RelaxedPlanHeuristic.cpp
  forward/ForwardSearch.cpp
  forward/SearchCore.cpp
  Planner.cpp
  PUBLIC hbf_util Threads::Threads
)
