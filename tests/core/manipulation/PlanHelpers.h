#pragma once

#include "manipulation/ManipulationPlanValidator.h"
#include "manipulation/TabletopProblem.h"
#include "planner/model/PlanValidator.h"
#include "planner/Planner.h"
#include "scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <string>

namespace hbf::manipulation::test {

inline scene::Scene loadExample(const std::string& relative) {
    return scene::loadScene(std::string(HBF_SOURCE_DIR) + "/" + relative);
}

struct PlanRun {
    TabletopProblem problem;
    planner::Result result;
    planner::ValidationReport model, geometric;
    double seconds = 0.0;
};

// greedy: unset leaves the growth to the problem's preference (greedy for the tabletop domain);
// HBF_GREEDY=0/1 in the environment overrides it for measurements. expansions > 0 also bounds the
// search by forward expansions: then the outcome does not depend on the machine's speed (the time
// limit, which should not bind, only guards against a run that hangs).
inline PlanRun planScene(const scene::Scene& scene, std::uint64_t seed = 1, double timeLimit = 10.0,
                         std::optional<bool> greedy = std::nullopt, std::int64_t expansions = 0) {
    PlanRun run;
    run.problem = buildTabletopProblem(scene);
    planner::PlannerOptions options;
    options.seed = seed;
    if (greedy) options.with("search.greedy_growth", *greedy ? 1.0 : 0.0);
    if (const char* g = std::getenv("HBF_GREEDY"))
        options.with("search.greedy_growth", std::atoi(g) != 0 ? 1.0 : 0.0);
    if (std::getenv("HBF_HILL")) options.search = planner::SearchKind::HillClimbing;
    if (const char* b = std::getenv("HBF_BUDGET"))
        options.with("search.sampler_calls_per_expansion", std::atoi(b));
    if (const char* b = std::getenv("HBF_REGROWTH"))
        options.with("search.regrowth_calls_per_expansion", std::atoi(b));
    planner::Control control;
    control.setTimeLimit(timeLimit);
    if (expansions > 0) control.setIterationLimit(expansions);
    const auto t0 = std::chrono::steady_clock::now();
    run.result = planner::Planner(options).solve(*run.problem.problem, control);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (run.result.solved()) {
        run.model = planner::PlanValidator(*run.problem.problem).validate(run.result.plan);
        run.geometric =
            ManipulationPlanValidator(run.problem.domain->world()).validate(run.result.plan);
    }
    return run;
}

inline std::string planText(const planner::Result& r) {
    std::string out;
    for (const planner::Action& a : r.plan) out += a.name + "\n";
    return out;
}

}  // namespace hbf::manipulation::test
