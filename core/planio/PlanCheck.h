#pragma once

#include "planio/PlanFile.h"
#include "planio/ProblemFile.h"

#include <string>

namespace hbf::planio {

// The outcome of re-validating a plan file against its scene, independently of the planner that
// wrote it (`hbf validate FILE --plan PLAN`, and every solved trial of `hbf bench`).
enum class PlanCheckStatus {
    Valid,          // the plan re-simulates and reaches the goal
    Invalid,        // well-formed, but a step fails (or it holds no plan): exit 1
    BadPlanFile,    // the plan file cannot be read (syntax, unknown key, ...): exit 2
    SceneMismatch,  // the plan names another scene (hash or kind differ): exit 2
};

struct PlanCheckResult {
    PlanCheckStatus status = PlanCheckStatus::Invalid;
    int failedStep = -1;  // 0-based index of the first failing action, -1 when not one step
    std::size_t length = 0;
    std::string message;  // one line: "file:line:column: field: ..." or the validator's words
};

const char* toString(PlanCheckStatus status);

// Reads `planPath` strictly, checks it belongs to `scene` (kind and the scene file's hash), turns
// it back into actions (PlanReplay) and re-validates them: tabletop plans with
// manipulation::ManipulationPlanValidator (trajectories against every object, grasps, placements,
// pushes, goal), blocksworld plans with planner::PlanValidator on actions re-grounded by the
// domain's own samplers. Never throws for a bad plan; `scene.problem` may grow (re-grounding).
PlanCheckResult checkPlanFile(LoadedProblem& scene, const std::string& planPath);
// The same for a plan already read.
PlanCheckResult checkPlan(LoadedProblem& scene, const PlanFile& plan, const std::string& planName);

}  // namespace hbf::planio
