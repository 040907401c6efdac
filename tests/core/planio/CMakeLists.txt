hbf_add_core_test(planio_tests
  PlanIoTest.cpp
  RunParamsTest.cpp
)

hbf_add_core_test(planio_words_tests
  ActionWordsTest.cpp
)
