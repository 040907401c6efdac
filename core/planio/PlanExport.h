#pragma once

#include "planio/PlanFile.h"
#include "planner/model/PlannerOptions.h"
#include "planner/model/Problem.h"
#include "planner/Result.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hbf::manipulation {
class ManipulationWorld;
}

namespace hbf::planio {

// Where a plan comes from: the scene file (path as given, kind, sceneHash() of its bytes) and the
// budgets of the run.
struct PlanOrigin {
    std::string scenePath;
    std::string sceneKind;  // tabletop or blocksworld
    std::string sceneHash;
    std::optional<double> timeoutS;
    std::optional<std::int64_t> maxIterations;
    // The run's non-default declared parameters (LoadedProblem::params.changed()).
    std::vector<std::pair<std::string, double>> params;
    // Counters beyond the search's own (e.g. the domain's collision checks), appended in order.
    std::vector<std::pair<std::string, double>> extraStatistics;
};

// The plan file of one run. Tabletop plans (`world` given) carry each action's motion from its
// manipulation::ManipulationPayload, with object and region names for indices; discrete plans carry
// each action's effects as variable names and value labels. Throws std::invalid_argument when a
// tabletop action has no manipulation payload (a bug upstream).
PlanFile exportPlan(const planner::Problem& problem, const planner::Result& result,
                    const planner::PlannerOptions& options, const PlanOrigin& origin,
                    const manipulation::ManipulationWorld* world = nullptr);

}  // namespace hbf::planio
