target_sources(hbf_core PRIVATE
  ConvexHull.cpp
  MeshLoader.cpp
  Pose.cpp
  Shape.cpp
)
target_link_libraries(hbf_core PRIVATE assimp::assimp)
