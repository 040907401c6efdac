hbf_add_core_test(manipulation_tests
  ManipulationPlanTest.cpp
  ManipulationSamplerTest.cpp
)
