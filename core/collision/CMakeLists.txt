hbf_core_library(collision SOURCES
  BulletShape.cpp
  ConvexCore.cpp
  CollisionWorld.cpp
  CollisionWorldSegments.cpp
  PairTest.cpp
  RobotGeometry.cpp
  SweptVolume.cpp
  PUBLIC hbf_geometry hbf_dep_bullet
  PRIVATE hbf_robot
)
