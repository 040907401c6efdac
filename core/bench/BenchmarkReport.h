#pragma once

#include "bench/BenchmarkConfig.h"
#include "bench/BenchmarkRunner.h"
#include "bench/Trial.h"

#include <string>
#include <vector>

namespace hbf::bench {

// The written forms of a benchmark (docs/cli.md, `hbf bench`). Numbers are written the same in
// every locale (std::to_chars), so a file written here always reads back.

// The header of the per-trial CSV rows (`hbf bench --csv`): problem, heuristic, search, seed,
// status, time_s, length, visited, expanded, samples, collision_checks, motion_share, wall_s (the
// JSON rows' keys too). readTrialsCsv refuses a file with another.
const std::string& trialsCsvHeader();

// The paper's table, one line per cell, and a last line with the batch's numbers:
//   problem                heur   success    runtime s (MAD)   length (MAD)   visited (MAD) notes
//   push_cabinet           ff       100 %      0.008 (0.006)      5.0 (1.0)       4.0 (1.0)
std::string formatTable(const BenchmarkConfig& config, const BenchmarkResult& result);

// One CSV row per trial under trialsCsvHeader(); empty cells where a value does not exist.
std::string trialsCsv(const std::vector<Trial>& trials);

// The rows of a file trialsCsv wrote (what `hbf plot` charts). Throws io::LocatedError naming the
// file, the line, the column and the field of the first problem; io::FileError when the file
// cannot be read.
std::vector<Trial> readTrialsCsv(const std::string& path);

// `{"trials_per_cell", "timeout_s", "grace_s", "jobs", "seed_base", "trials": [...rows...],
//   "summary": [...cells...]}`: the rows add `file` and, for a failure, `message`; a value that
// does not exist is null.
std::string benchmarkJson(const BenchmarkConfig& config, const BenchmarkResult& result);

}  // namespace hbf::bench
