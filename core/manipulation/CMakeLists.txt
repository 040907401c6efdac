# The tabletop manipulation domain (docs/manipulation.md): world, constraints, action templates,
# the samplers and the stages they are composed of, and the independent plan validator.
hbf_core_library(manipulation SOURCES
  ApproachRetreat.cpp
  InitialStateCheck.cpp
  AttributeSampler.cpp
  DomainSampler.cpp
  GraspGenerator.cpp
  LazySweep.cpp
  ManipulationConstraints.cpp
  ManipulationDomain.cpp
  ManipulationParams.cpp
  ManipulationPayload.cpp
  ManipulationPlanValidator.cpp
  ManipulationSamplers.cpp
  ManipulationWorld.cpp
  MotionSampler.cpp
  MotionStrategies.cpp
  PathChecks.cpp
  PickConfiguration.cpp
  PickSampler.cpp
  PlaceStage.cpp
  PlacementGenerator.cpp
  PushStage.cpp
  PutDownSampler.cpp
  RelocateSampler.cpp
  SweepClearSampler.cpp
  TabletopPlanningProblem.cpp
  TabletopProblem.cpp
  PUBLIC hbf_collision hbf_geometry hbf_motion hbf_planner hbf_robot hbf_scene
  PRIVATE hbf_util
)
