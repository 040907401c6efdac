// Plan soundness on generated random scenes (issue 7, docs/reliability.md): every scene the
// generator makes is a valid scene file (it survives the writer and the full loader), planning it
// never throws or crashes, and every plan returned passes both independent validators (the
// model's PlanValidator and ManipulationPlanValidator at 4x the planner's finest resolution). On
// the solved ones, the invariances of InvarianceTest: the world moved rigidly, the objects renamed,
// a far obstacle; each variant's plan, when it finds one within the budget, passes both validators.
//
// The ctest runs a few scenes; scripts/random-scenes runs hundreds. Environment:
//   HBF_RANDOM_SCENES (default 8), HBF_RANDOM_FIRST (first seed, default 1),
//   HBF_RANDOM_BUDGET (seconds per plan, default 3), HBF_RANDOM_EXPANSIONS (forward expansions
//   per plan, default 20; 0 for none, then only the clock bounds a run), HBF_RANDOM_VARIANTS (how
//   many solved scenes get the three variants; default 2, -1 for all), HBF_RANDOM_VERBOSE=1 (a line
//   per scene), HBF_RANDOM_DUMP=DIR (writes every scene whose plan fails a validator, or whose run
//   throws, as DIR/random-SEED.json, to replay with `hbf plan`).
#include "RandomScene.h"
#include "SceneVariants.h"
#include "manipulation/ManipulationPlanValidator.h"
#include "manipulation/TabletopProblem.h"
#include "planner/model/PlanValidator.h"
#include "planner/Planner.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

namespace {

namespace m = hbf::manipulation;
namespace p = hbf::planner;
namespace s = hbf::scene;
namespace t = hbf::test;

double envNumber(const char* name, double fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::atof(v) : fallback;
}

enum class Outcome { Solved, Unsolved, Invalid, Rejected, Error };

struct PlanRun {
    Outcome outcome = Outcome::Error;
    std::string message;
    std::size_t actions = 0;
};

// `expansions` > 0 bounds the search by expansions (then the outcome does not depend on the
// machine: a time limit that binds first can only cut the same search short).
PlanRun planAndCheck(const s::Scene& scene, std::uint64_t seed, double budget,
                     std::int64_t expansions) {
    PlanRun run;
    try {
        m::TabletopProblem tp;
        try {
            tp = m::buildTabletopProblem(scene);
        } catch (const std::invalid_argument& e) {
            run.outcome = Outcome::Rejected;  // what the domain cannot model (should not happen)
            run.message = e.what();
            return run;
        }
        p::PlannerOptions options;
        options.seed = seed;
        p::Control control;
        control.setTimeLimit(budget);
        if (expansions > 0) control.setIterationLimit(expansions);
        const p::Result r = p::Planner(options).solve(*tp.problem, control);
        if (!r.solved()) {
            run.outcome = Outcome::Unsolved;
            run.message = p::toString(r.status);
            return run;
        }
        run.actions = r.plan.size();
        const auto model = p::PlanValidator(*tp.problem).validate(r.plan);
        const auto geometric = m::ManipulationPlanValidator(tp.domain->world()).validate(r.plan);
        if (!model.valid || !geometric.valid) {
            run.outcome = Outcome::Invalid;
            run.message =
                !model.valid ? "model: " + model.message : "geometric: " + geometric.message;
            return run;
        }
        run.outcome = Outcome::Solved;
    } catch (const std::exception& e) {
        run.outcome = Outcome::Error;
        run.message = e.what();
    }
    return run;
}

const char* name(Outcome o) {
    switch (o) {
        case Outcome::Solved:
            return "solved";
        case Outcome::Unsolved:
            return "unsolved";
        case Outcome::Invalid:
            return "INVALID";
        case Outcome::Rejected:
            return "rejected";
        case Outcome::Error:
            return "ERROR";
    }
    return "?";
}

TEST(RandomScenes, GeneratorIsDeterministicAndVaried) {
    EXPECT_EQ(s::serializeScene(t::generateRandomScene(42)),
              s::serializeScene(t::generateRandomScene(42)));
    std::map<std::string, int> robots;
    std::size_t minObjects = 100, maxObjects = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const s::Scene scene = t::generateRandomScene(seed);
        ++robots[scene.robot.model];
        minObjects = std::min(minObjects, scene.objects.size());
        maxObjects = std::max(maxObjects, scene.objects.size());
        EXPECT_FALSE(scene.goal.empty());
    }
    EXPECT_EQ(robots.size(), 3u);
    EXPECT_GE(minObjects, 2u);
    EXPECT_LE(maxObjects, 8u);
    EXPECT_GE(maxObjects, 6u);
}

TEST(RandomScenes, EveryPlanPassesBothValidators) {
    const int count = int(envNumber("HBF_RANDOM_SCENES", 8));
    const auto first = std::uint64_t(envNumber("HBF_RANDOM_FIRST", 1));
    const double budget = envNumber("HBF_RANDOM_BUDGET", 3.0);
    const auto expansions = std::int64_t(envNumber("HBF_RANDOM_EXPANSIONS", 20));
    const int variantsWanted = int(envNumber("HBF_RANDOM_VARIANTS", 2));
    const bool verbose = envNumber("HBF_RANDOM_VERBOSE", 0) != 0;
    const char* dump = std::getenv("HBF_RANDOM_DUMP");

    std::map<Outcome, int> tally, variantTally;
    std::map<std::string, std::pair<int, int>> byRobot;  // solved, scenes
    int variantScenes = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::uint64_t seed = first; seed < first + std::uint64_t(count); ++seed) {
        const s::Scene generated = t::generateRandomScene(seed);
        // A valid scene file: written, read back by the full loader, written again to the same
        // bytes.
        const std::string text = s::serializeScene(generated);
        const std::string file = "random-" + std::to_string(seed) + ".json";
        s::Scene scene;
        try {
            scene = s::parseScene(text, file, HBF_SOURCE_DIR, s::fullLoadOptions());
        } catch (const std::exception& e) {
            ADD_FAILURE() << "seed " << seed << ": the generated scene is not valid: " << e.what();
            continue;
        }
        ASSERT_EQ(s::serializeScene(scene), text) << "seed " << seed;

        const PlanRun run = planAndCheck(scene, seed, budget, expansions);
        ++tally[run.outcome];
        auto& robot = byRobot[scene.robot.model];
        ++robot.second;
        if (run.outcome == Outcome::Solved) ++robot.first;
        if (verbose) {
            std::printf("seed %llu: %s, %zu objects, %zu goals: %s %s (%zu actions)\n",
                        static_cast<unsigned long long>(seed), scene.robot.model.c_str(),
                        scene.objects.size(), scene.goal.size(), name(run.outcome),
                        run.message.c_str(), run.actions);
            std::fflush(stdout);
        }
        EXPECT_NE(run.outcome, Outcome::Invalid) << "seed " << seed << ": " << run.message;
        EXPECT_NE(run.outcome, Outcome::Error) << "seed " << seed << ": " << run.message;
        if ((run.outcome == Outcome::Invalid || run.outcome == Outcome::Error) && dump) {
            std::ofstream(std::string(dump) + "/" + file) << text;
        }
        if (run.outcome != Outcome::Solved ||
            (variantsWanted >= 0 && variantScenes >= variantsWanted)) {
            continue;
        }
        ++variantScenes;
        const std::pair<const char*, s::Scene> variants[] = {
            {"translated", t::translated(scene, Eigen::Vector3d(1.7, -2.3, 0.4))},
            {"renamed", t::renamed(scene)},
            {"far obstacle", t::withFarObstacle(scene)}};
        for (const auto& [what, variant] : variants) {
            const PlanRun v = planAndCheck(variant, seed, budget, expansions);
            ++variantTally[v.outcome];
            EXPECT_NE(v.outcome, Outcome::Invalid)
                << "seed " << seed << ", " << what << ": " << v.message;
            EXPECT_NE(v.outcome, Outcome::Error)
                << "seed " << seed << ", " << what << ": " << v.message;
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "random scenes %llu..%llu, budget %.2f s and %lld expansions: %d scenes, %d solved, %d "
        "unsolved within "
        "the budget, %d invalid plans, %d rejected by the domain, %d errors; %.1f s\n",
        static_cast<unsigned long long>(first),
        static_cast<unsigned long long>(first + std::uint64_t(count) - 1), budget,
        static_cast<long long>(expansions), count, tally[Outcome::Solved], tally[Outcome::Unsolved],
        tally[Outcome::Invalid], tally[Outcome::Rejected], tally[Outcome::Error], seconds);
    for (const auto& [robot, counts] : byRobot) {
        std::printf("  %s: %d of %d solved\n", robot.c_str(), counts.first, counts.second);
    }
    std::printf(
        "variants (moved world, renamed objects, far obstacle) of %d solved scenes: %d solved, "
        "%d unsolved within the budget, %d invalid, %d errors\n",
        variantScenes, variantTally[Outcome::Solved], variantTally[Outcome::Unsolved],
        variantTally[Outcome::Invalid], variantTally[Outcome::Error]);
    EXPECT_EQ(tally[Outcome::Rejected], 0);
    // Not a test that asserts nothing: some scenes must solve (and so be validated).
    EXPECT_GT(tally[Outcome::Solved], 0);
}

}  // namespace
