hbf_add_core_test(planner_tests
  MockDomains.cpp
  HybridDomainTest.cpp
  ControlTest.cpp
  PlannerTest.cpp
  SamplerContractTest.cpp
  SearchParamsTest.cpp
)
