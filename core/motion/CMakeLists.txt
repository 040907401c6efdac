hbf_core_library(motion SOURCES
  MotionPlanner.cpp
  Trajectory.cpp
  PUBLIC hbf_collision
  PRIVATE hbf_util hbf_dep_ompl
)
