target_sources(hbf_core PRIVATE
  MotionPlanner.cpp
  Trajectory.cpp
)
target_link_libraries(hbf_core PRIVATE hbf_dep_ompl)
