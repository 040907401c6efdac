# The benchmark runner (`hbf bench`, the GUI's Benchmark dock): trials in child processes, every
# solved plan re-validated, the paper's table, the CSV and JSON forms.
target_sources(hbf_core PRIVATE
  BenchmarkConfig.cpp
  BenchmarkReport.cpp
  BenchmarkRunner.cpp
  CellSummary.cpp
  ChildOutcome.cpp
  ChildProcess.cpp
  Trial.cpp
)
