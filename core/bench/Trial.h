#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace hbf::bench {

// What became of one trial. The first four are the planner's own answers (`hbf plan --json`
// "status"); the others are the runner's verdicts on a child that did not answer cleanly.
enum class TrialStatus {
    Pending,     // not run (yet)
    Solved,      // solved, and the plan passed the independent re-validation
    Timeout,     // out of budget
    Infeasible,  // the planner proved there is no plan
    Cancelled,   // cancelled (the planner's cancel, or the runner's cancel())
    Invalid,     // a solved plan that the independent validator refused
    Crash,       // the child died from a signal, or exited with an unexpected code
    Killed,      // the child outlived its budget plus the grace period and was killed
    Error,       // the child reported an error, or printed no summary, or could not start
};

// "pending", "solved", "timeout", ... (the CSV and JSON `status` values, docs/cli.md).
const char* toString(TrialStatus status);
std::optional<TrialStatus> parseTrialStatus(std::string_view text);

// One trial: what to run (a problem file, a heuristic, a search, a seed) and what happened. The
// counters are -1 and the times NaN where a value does not exist (a crash has no counters; a
// blocksworld problem has no collision checks).
struct Trial {
    static constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

    // What to run.
    std::size_t file = 0;  // index into BenchmarkConfig::files
    std::string problem;   // the file's stem: the table's row name
    std::string heuristic;
    std::string search;
    std::uint64_t seed = 0;

    // What happened.
    TrialStatus status = TrialStatus::Pending;
    double timeS = kNoValue;  // the planner's own time (`hbf plan --json` time_s)
    double wallS = kNoValue;  // the child process's wall time, loading included
    std::int64_t length = -1, visited = -1, expanded = -1, samples = -1, collisionChecks = -1;
    double motionShare = kNoValue;  // motion_planning_s / time_s
    // The run's non-default declared parameters as `hbf plan --json` reports them ("params"),
    // "name=value" separated by spaces in declaration order; empty when all are defaults.
    std::string params;
    std::string message;  // why it failed, one line

    // A trial still to run.
    static Trial planned(std::size_t file, std::string problem, std::string heuristic,
                         std::string search, std::uint64_t seed);

    bool success() const { return status == TrialStatus::Solved; }
    // A failure of the trial rather than of the planner: an invalid plan, a crash, a hang, an
    // error. These make `hbf bench` exit 1 and are reported one by one.
    bool failedLoudly() const;
    // Crashed, killed or errored (the table's "crashed/hung/error" count).
    bool childFailed() const;
};

}  // namespace hbf::bench
