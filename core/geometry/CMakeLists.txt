target_sources(hbf_core PRIVATE
  Pose.cpp
  Shape.cpp
)
