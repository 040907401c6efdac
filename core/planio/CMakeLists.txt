# Plan files (docs/plan-format.md): the CLI writes and re-validates them, the GUI exports them.
hbf_core_library(planio SOURCES
  ActionWords.cpp
  MotionFields.cpp
  ParamCatalogue.cpp
  PlanExport.cpp
  PlanReader.cpp
  PlanReplay.cpp
  PlanWriter.cpp
  PlanCheck.cpp
  ProblemFile.cpp
  SceneHash.cpp
  PUBLIC hbf_io hbf_planner hbf_scene hbf_util
  PRIVATE hbf_blocksworld hbf_manipulation
)
