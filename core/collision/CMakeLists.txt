target_sources(hbf_core PRIVATE
  BulletShape.cpp
  ConvexCore.cpp
  CollisionWorld.cpp
  CollisionWorldSegments.cpp
  PairTest.cpp
  RobotGeometry.cpp
  SweptVolume.cpp
)
target_link_libraries(hbf_core PRIVATE hbf_dep_bullet)
