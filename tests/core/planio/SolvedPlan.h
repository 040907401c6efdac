#pragma once

#include "planio/PlanExport.h"
#include "planio/ProblemFile.h"
#include "planner/Planner.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace hbf::planio::test {

// One headless run of a problem file of the repository (path relative to its root) and its plan
// file, as `hbf plan FILE --seed N --out` writes it; a run that does not solve fails the test.
struct SolvedPlan {
    LoadedProblem scene;
    PlanFile plan;
};

inline SolvedPlan solvePlan(const std::string& relative, std::uint64_t seed,
                            double timeLimitS = 20.0) {
    SolvedPlan s{loadProblemFile(std::string(HBF_SOURCE_DIR) + "/" + relative), {}};
    planner::PlannerOptions options;
    options.seed = seed;
    planner::Control control;
    control.setTimeLimit(timeLimitS);
    const planner::Result r = planner::Planner(options).solve(*s.scene.problem, control);
    EXPECT_TRUE(r.solved()) << relative << ", seed " << seed << ": " << r.message;
    PlanOrigin origin{relative, s.scene.kind, s.scene.hash, timeLimitS, std::nullopt, {}};
    s.plan = exportPlan(*s.scene.problem, r, options, origin, s.scene.world());
    return s;
}

}  // namespace hbf::planio::test
