#pragma once

#include "bench/Trial.h"

#include <cstddef>
#include <string>

namespace hbf::bench {

// How a trial's child process ended, as BenchmarkRunner saw it.
struct ChildExit {
    int waitStatus = 0;   // waitpid's status
    bool killed = false;  // killed by the runner after its budget and grace period
    double wallS = 0;     // from start to exit
    std::string out;      // stdout: `hbf plan --json` prints one JSON summary line
    std::string err;      // the end of stderr
};

// The exit codes of `hbf plan` (docs/cli.md): 0 solved (and its own check passed), 1 not solved
// (or its own check failed), 2 bad input, 3 internal error. Any other code is a crash.
enum PlanExitCode : int {
    kPlanSolved = 0,
    kPlanNotSolved = 1,
    kPlanBadInput = 2,
    kPlanInternalError = 3,
};

// Fills `trial` from its child's exit: status, the planner's time and counters from the JSON
// summary, and a one-line message for a failure. A solved trial still needs the independent
// re-validation of its plan file (BenchmarkRunner does it). `timeoutS` is the trial's budget (for
// the message of a killed trial).
void recordChildOutcome(Trial& trial, const ChildExit& exit, double timeoutS);

// Writes the child's stdout and stderr next to its plan (FOLDER/trialN.out, .err), the evidence
// kept for an invalid plan. Best effort: a failure to write is ignored.
void writeEvidence(const std::string& folder, std::size_t index, const ChildExit& exit);

}  // namespace hbf::bench
