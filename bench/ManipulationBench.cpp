// End-to-end tabletop planning (core/manipulation): build the problem from a scene file and solve
// it with the default planner options (and with greedy growth), seed 1. docs/manipulation.md.
#include "manipulation/TabletopProblem.h"
#include "planner/Planner.h"
#include "scene/SceneLoader.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

void planScene(benchmark::State& state, const char* file, bool greedy) {
    const hbf::scene::Scene scene = hbf::scene::loadScene(std::string(HBF_SOURCE_DIR) + "/" + file);
    std::int64_t length = 0;
    for (auto _ : state) {
        auto problem = hbf::manipulation::buildProblem(scene);
        hbf::planner::PlannerOptions options;
        options.with("search.greedy_growth", greedy ? 1.0 : 0.0);
        hbf::planner::Control control;
        control.setTimeLimit(30.0);
        const hbf::planner::Result r = hbf::planner::Planner(options).solve(*problem, control);
        if (!r.solved()) state.SkipWithError("not solved");
        length = static_cast<std::int64_t>(r.plan.size());
    }
    state.counters["length"] = static_cast<double>(length);
}

}  // namespace

BENCHMARK_CAPTURE(planScene, push_cabinet, "scenes/examples/push_cabinet.json", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planScene, pick_place_gripper, "scenes/examples/pick_place_gripper.json", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planScene, pick_place_panda, "scenes/examples/pick_place_panda.json", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planScene, kitchen, "scenes/examples/kitchen.json", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planScene, p2_distractors, "scenes/paper/p2_distractors.json", false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planScene, p2_distractors_greedy, "scenes/paper/p2_distractors.json", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planScene, p4_stacking_greedy, "scenes/paper/p4_stacking.json", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(planScene, p5_crowded_greedy, "scenes/paper/p5_crowded.json", true)
    ->Unit(benchmark::kMillisecond);
