#pragma once

#include "planner/model/Action.h"
#include "planner/model/Ids.h"
#include "planner/model/SamplerStats.h"
#include "planner/events/SearchStatistics.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hbf::planner {

enum class PlanStatus {
    Solved,
    Timeout,  // a budget (time or iterations) ended the run
    Cancelled,
    Infeasible,  // every sampler is exhausted and no state is left to expand
    Error,       // the problem or a sampler was invalid; `message` says what
};
const char* toString(PlanStatus status);

// "Why did it fail?": per sampler of a frontier constraint, what it did over the whole run.
struct SamplerReport {
    std::string sampler;
    std::int64_t calls = 0;
    bool exhausted = false;
    SamplerStats stats;
};

// A constraint on the frontier of an unreachable goal: unreachable from the initial state, in the
// goal's backward cone, and with no reachable achiever.
struct FrontierConstraint {
    ConstraintId id = kNoId;
    std::string text;
    int achievers = 0;  // actions in the graph that achieve it (none reachable)
    std::vector<SamplerReport> samplers;
};

struct UnreachedGoal {
    ConstraintId id = kNoId;
    std::string text;
    std::vector<FrontierConstraint> frontier;
};

struct FailureDiagnosis {
    // Goal constraints that were never reachable in the relaxation from any expanded state.
    std::vector<UnreachedGoal> unreachedGoals;
    std::string summary;  // a few lines of text for a log or the CLI
};

struct Result {
    PlanStatus status = PlanStatus::Error;
    std::string message;
    std::vector<Action> plan;  // copies (payloads shared)
    double cost = 0.0;
    SearchStatistics stats;
    FailureDiagnosis diagnosis;  // filled when status != Solved
    std::uint64_t seed = 0;
    bool solved() const { return status == PlanStatus::Solved; }
};

}  // namespace hbf::planner
