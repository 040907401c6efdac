hbf_add_core_test(collision_tests
  CollisionAccuracyTest.cpp
  CollisionWorldTest.cpp
  SegmentCheckTest.cpp
  SweptVolumeTest.cpp
)
# The accuracy tests reach the internal Bullet pair tests.
target_link_libraries(collision_tests PRIVATE hbf_dep_bullet)
