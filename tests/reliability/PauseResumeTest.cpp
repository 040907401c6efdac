// Pausing and resuming gives the same plan as an uninterrupted run (issue 7, docs/reliability.md):
// a run is paused at random instants (sampling, IK, motion planning alike) for a while each time,
// then resumed; the plan, action by action and path by path, equals the uninterrupted run's.
// As a test on examples/kitchen.json (about 0.1 s of planning under greedy growth); HBF_PAUSE_SCENE=scenes/paper/...
// runs it on another scene (p5_crowded: about 8 s per run).
#include "manipulation/ManipulationPayload.h"
#include "manipulation/TabletopProblem.h"
#include "planner/model/Control.h"
#include "planner/Planner.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>

namespace {

namespace m = hbf::manipulation;
namespace p = hbf::planner;

struct PlanRun {
    p::Result result;
    int pauses = 0;
};

PlanRun plan(const hbf::scene::Scene& scene, bool interrupt) {
    m::TabletopProblem tp = m::buildTabletopProblem(scene);
    p::PlannerOptions options;
    options.seed = 1;
    p::Control control;
    control.setTimeLimit(120.0);
    std::atomic<bool> done{false};
    PlanRun run;
    std::thread pauser;
    if (interrupt) {
        pauser = std::thread([&] {
            std::mt19937 rng(11);
            // Short gaps: the kitchen plans in a few tens of milliseconds of CPU under greedy
            // growth, and the time held paused does not count (the planner's clock stands still).
            std::uniform_int_distribution<int> gap(1, 5), hold(2, 10);
            while (!done.load()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(gap(rng)));
                if (done.load()) break;
                control.pause();
                ++run.pauses;
                std::this_thread::sleep_for(std::chrono::milliseconds(hold(rng)));
                control.resume();
            }
        });
    }
    run.result = p::Planner(options).solve(*tp.problem, control);
    done = true;
    if (pauser.joinable()) pauser.join();
    return run;
}

}  // namespace

TEST(PauseResume, SamePlanAsAnUninterruptedRun) {
    const char* env = std::getenv("HBF_PAUSE_SCENE");
    const std::string relative = env ? env : "scenes/examples/kitchen.json";
    const hbf::scene::Scene scene = hbf::scene::loadScene(
        std::string(HBF_SOURCE_DIR) + "/" + relative, hbf::scene::fullLoadOptions());
    const PlanRun straight = plan(scene, false);
    ASSERT_TRUE(straight.result.solved()) << relative;
    const PlanRun paused = plan(scene, true);
    ASSERT_TRUE(paused.result.solved()) << relative;
    EXPECT_GT(paused.pauses, 2) << "the run was hardly paused";
    ASSERT_EQ(straight.result.plan.size(), paused.result.plan.size());
    for (std::size_t i = 0; i < straight.result.plan.size(); ++i) {
        const p::Action& a = straight.result.plan[i];
        const p::Action& b = paused.result.plan[i];
        EXPECT_EQ(a.name, b.name) << "action " << i;
        EXPECT_EQ(a.args, b.args) << "action " << i;
        const auto* pa = dynamic_cast<const m::ManipulationPayload*>(a.payload.get());
        const auto* pb = dynamic_cast<const m::ManipulationPayload*>(b.payload.get());
        ASSERT_EQ(pa == nullptr, pb == nullptr);
        if (!pa) continue;
        ASSERT_EQ(pa->path.size(), pb->path.size()) << "action " << i;
        for (std::size_t k = 0; k < pa->path.size(); ++k)
            EXPECT_EQ(pa->path[k], pb->path[k]) << "action " << i << ", waypoint " << k;
    }
    std::printf("%s: %zu actions, identical after %d pauses\n", relative.c_str(),
                paused.result.plan.size(), paused.pauses);
}
