# The benchmark runner's trials are child processes of the real `hbf` (and of the stand-ins in
# tests/cli that crash, hang or lie), so these tests need the executable built.
hbf_add_core_test(bench_tests
  BenchmarkRunnerTest.cpp
  BenchmarkSummaryTest.cpp
)
add_dependencies(bench_tests hbf)
target_compile_definitions(bench_tests PRIVATE
  HBF_EXECUTABLE="$<TARGET_FILE:hbf>" HBF_CLI_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/cli")
