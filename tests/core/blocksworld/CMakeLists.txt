hbf_add_core_test(blocksworld_tests
  BlocksWorldLoaderTest.cpp
  BlocksWorldPlanTest.cpp
)
