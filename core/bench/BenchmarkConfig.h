#pragma once

#include "bench/Trial.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hbf::bench {

// What a benchmark runs: every problem file × heuristic × search × seed, each trial a child
// process of `executable plan FILE --json --out PLAN --heuristic H --search S --seed N --timeout T`
// (docs/cli.md, `hbf bench`), at most `jobs` at a time.
struct BenchmarkConfig {
    // The grace period a child gets past its budget before it is killed as hung: loading the
    // problem, writing the plan, a machine busy with other work. Seconds: kGraceBaseS plus
    // kGraceShare of the budget.
    static constexpr double kGraceBaseS = 10.0;
    static constexpr double kGraceShare = 0.25;
    static constexpr int kMaxJobs = 256;  // children at a time: a bound on file descriptors

    std::vector<std::string> files;       // problem files, in table order
    std::vector<std::string> heuristics;  // "ff", "zero", ... (hbf plan --heuristic)
    std::vector<std::string> searches;    // "gbfs", "hill" (hbf plan --search)
    int trialsPerCell = 10;               // seeds seedBase .. seedBase + trialsPerCell - 1
    std::uint64_t seedBase = 1;
    double timeoutS = 60.0;  // each trial's budget, (0, 1e6] s
    double graceS = -1.0;    // seconds past the budget before a kill; < 0: defaultGrace()
    int jobs = 1;            // trials at a time, 1 .. kMaxJobs
    std::string executable;  // the `hbf` executable (or a stand-in speaking its protocol)
    // Declared parameters every trial runs with, "name=value" (hbf plan --set), checked by the
    // caller against the declaration; the same in every trial.
    std::vector<std::string> settings;

    double grace() const;
    static double defaultGrace(double timeoutS);
};

// The trials of `config` in table order: files, then heuristics, then searches, then seeds (trial
// i of a cell has seed seedBase + i). The same config always gives the same list. Throws
// std::invalid_argument for a config that runs nothing or is out of range.
std::vector<Trial> expandTrials(const BenchmarkConfig& config);

// The problem name of a file: its stem ("scenes/paper/p1_tunnel.json" -> "p1_tunnel").
std::string problemName(const std::string& file);

}  // namespace hbf::bench
