hbf_add_core_test(manipulation_tests
  DomainStatisticsTest.cpp
  ManipulationStagesTest.cpp
  ManipulationPlanTest.cpp
  ManipulationSamplerTest.cpp
  PaperProblemsTest.cpp
  SearchTraceTest.cpp
)
