# Benchmarks: Google Benchmark targets, built with the project but never run by ctest.
# Build a Release tree and run e.g. `build/release/bench/bench_util`. Numbers go to docs/benchmarks.md.
function(hbf_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hbf_core benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE HBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hbf_set_warnings(${name})
endfunction()

hbf_add_bench(bench_util UtilBench.cpp)
hbf_add_bench(bench_planner PlannerBench.cpp)
hbf_add_bench(bench_robot RobotBench.cpp)
hbf_add_bench(bench_collision CollisionBench.cpp)
target_link_libraries(bench_collision PRIVATE hbf_dep_bullet)
hbf_add_bench(bench_motion MotionBench.cpp)
hbf_add_bench(bench_manipulation ManipulationBench.cpp)
