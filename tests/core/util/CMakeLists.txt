hbf_add_core_test(util_tests RandomTest.cpp ParamsTest.cpp)
