hbf_add_core_test(planio_tests
  PlanIoTest.cpp
  RunParamsTest.cpp
)
