# The benchmark runner (`hbf bench`, the GUI's Benchmark dock): trials in child processes, every
# solved plan re-validated, the paper's table, the CSV and JSON forms.
hbf_core_library(bench SOURCES
  BenchmarkConfig.cpp
  BenchmarkReport.cpp
  BenchmarkRunner.cpp
  CellSummary.cpp
  ChildOutcome.cpp
  ChildProcess.cpp
  Trial.cpp
  PRIVATE hbf_io hbf_planio hbf_util
)
