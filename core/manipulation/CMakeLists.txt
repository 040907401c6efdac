# The tabletop manipulation domain (docs/manipulation.md): world, constraints,
# action templates, samplers and the independent plan validator.
hbf_core_library(manipulation SOURCES
  LazySweep.cpp
  ManipulationConstraints.cpp
  ManipulationDomain.cpp
  ManipulationPayload.cpp
  ManipulationPlanValidator.cpp
  ManipulationSamplers.cpp
  ManipulationWorld.cpp
  TabletopPlanningProblem.cpp
  TabletopProblem.cpp
  PUBLIC hbf_collision hbf_geometry hbf_motion hbf_planner hbf_robot hbf_scene
  PRIVATE hbf_util
)
