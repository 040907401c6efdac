hbf_add_core_test(blocksworld_tests
  BlocksWorldPlanTest.cpp
)
