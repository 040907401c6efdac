#include "PlanHelpers.h"

#include <iostream>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

void report(const char* name, const PlanRun& run) {
    std::cout << name << ": " << planner::toString(run.result.status) << ", " << run.result.plan.size() << " actions, "
              << run.seconds << " s, visited " << run.result.stats.statesVisited << ", samples "
              << run.result.stats.samplesAccepted << "/" << run.result.stats.samplesTried << "\n"
              << planText(run.result);
    if (!run.result.solved()) std::cout << run.result.message << "\n" << run.result.diagnosis.summary << "\n";
}

}  // namespace

TEST(ManipulationPlan, PusherMovesBFirstThenPushesAIntoTheCabinet) {
    const PlanRun run = planScene(loadExample("scenes/examples/push_cabinet.json"));
    report("push_cabinet", run);
    ASSERT_TRUE(run.result.solved()) << run.result.diagnosis.summary;
    EXPECT_TRUE(run.model.valid) << run.model.message;
    EXPECT_TRUE(run.geometric.valid) << run.geometric.message;
}

TEST(ManipulationPlan, GripperPicksAndPlacesAPastThePost) {
    const PlanRun run = planScene(loadExample("scenes/examples/pick_place_gripper.json"));
    report("pick_place_gripper", run);
    ASSERT_TRUE(run.result.solved()) << run.result.diagnosis.summary;
    EXPECT_TRUE(run.model.valid) << run.model.message;
    EXPECT_TRUE(run.geometric.valid) << run.geometric.message;
}

TEST(ManipulationPlan, KitchenCleansCooksAndServes) {
    const PlanRun run = planScene(loadExample("scenes/examples/kitchen.json"));
    report("kitchen", run);
    ASSERT_TRUE(run.result.solved()) << run.result.diagnosis.summary;
    EXPECT_TRUE(run.model.valid) << run.model.message;
    EXPECT_TRUE(run.geometric.valid) << run.geometric.message;
}

TEST(ManipulationPlan, PandaPicksAndPlaces) {
    const PlanRun run = planScene(loadExample("scenes/examples/pick_place_panda.json"));
    report("pick_place_panda", run);
    ASSERT_TRUE(run.result.solved()) << run.result.diagnosis.summary;
    EXPECT_TRUE(run.model.valid) << run.model.message;
    EXPECT_TRUE(run.geometric.valid) << run.geometric.message;
}
