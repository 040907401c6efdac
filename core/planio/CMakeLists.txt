# Plan files (docs/plan-format.md): the CLI writes and re-validates them, the GUI exports them.
target_sources(hbf_core PRIVATE
  MotionFields.cpp
  ParamCatalogue.cpp
  PlanExport.cpp
  PlanReader.cpp
  PlanReplay.cpp
  PlanWriter.cpp
  PlanCheck.cpp
  ProblemFile.cpp
  SceneHash.cpp
)
