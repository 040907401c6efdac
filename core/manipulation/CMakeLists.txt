# The tabletop manipulation domain (docs/manipulation.md): world, constraints,
# action templates, samplers and the independent plan validator.
target_sources(hbf_core PRIVATE
  LazySweep.cpp
  ManipulationConstraints.cpp
  ManipulationDomain.cpp
  ManipulationPayload.cpp
  ManipulationPlanValidator.cpp
  ManipulationSamplers.cpp
  ManipulationWorld.cpp
  TabletopPlanningProblem.cpp
  TabletopProblem.cpp
)
