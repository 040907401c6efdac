hbf_add_core_test(planner_tests
  MockDomains.cpp
  PlannerTest.cpp
)
