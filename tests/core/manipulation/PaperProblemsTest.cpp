// The paper's problems (scenes/paper/, README.md there) planned to a solution on several seeds:
// every plan passes both independent validators and keeps within the bounds of its goal and scene
// (SeedSweep.h), shows what the problem is about (the blocker moved first, the regrasp, ...), and
// at least k of the n seeds solve it. The budget is forward expansions, so the rates do not depend
// on the machine's load; k leaves a margin below the rate over seeds 1-60. (p1 is
// ManipulationPlan.PandaPushesABlockTooWideToGrasp.) Each test takes a few seconds on an idle
// machine and well under a minute on a loaded one.
#include "PlanHelpers.h"
#include "SeedSweep.h"

#include "manipulation/ManipulationPayload.h"

#include <set>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

scene::Scene paper(const char* name) {
    return loadExample(std::string("scenes/paper/") + name + ".json");
}

const ManipulationPayload& payloadOf(const planner::Action& a) {
    return dynamic_cast<const ManipulationPayload&>(*a.payload);
}

// The objects the plan picks, in order (one entry per Pick).
std::vector<int> picks(const PlanRun& run) {
    std::vector<int> out;
    for (const planner::Action& a : run.result.plan)
        if (payloadOf(a).kind == ManipulationActionKind::Pick) out.push_back(payloadOf(a).object);
    return out;
}

}  // namespace

TEST(PaperProblems, P2DistractorsAreLeftAlone) {
    // Nothing stands between green and its region: a plan moves green alone.
    planOverSeeds(paper("p2_distractors"), "p2", SweepOptions(10, 9).withExpansions(50),
                  [](const PlanRun& run) {
                      const int green = run.problem.domain->world().objectIndex("green");
                      for (int o : picks(run)) EXPECT_EQ(o, green) << planText(run.result);
                  });
}

TEST(PaperProblems, P3MovesBlueAndRegraspsGreen) {
    // Blue is in the way of green's only grasp; green leaves its slot with a side grasp and enters
    // the bin with a top grasp: a plan picks blue, and picks green twice with two grasps.
    planOverSeeds(paper("p3_regrasp"), "p3", {5, 4}, [](const PlanRun& run) {
        const ManipulationWorld& w = run.problem.domain->world();
        const int green = w.objectIndex("green"), blue = w.objectIndex("blue");
        std::set<planner::ValueId> greenGrasps;
        bool blueMoved = false;
        for (const planner::Action& a : run.result.plan) {
            const ManipulationPayload& p = payloadOf(a);
            if (p.kind != ManipulationActionKind::Pick) continue;
            if (p.object == green) greenGrasps.insert(a.args[2]);
            blueMoved = blueMoved || p.object == blue;
        }
        EXPECT_TRUE(blueMoved) << planText(run.result);
        EXPECT_GE(greenGrasps.size(), 2u) << planText(run.result);
    });
}

TEST(PaperProblems, P4UnstacksRedThenStacksBlackOnBlue) {
    // Red rests on black: the first pick takes red off, and the plan ends stacking black on blue.
    planOverSeeds(paper("p4_stacking"), "p4", SweepOptions(10, 9).withExpansions(50),
                  [](const PlanRun& run) {
                      const ManipulationWorld& w = run.problem.domain->world();
                      const std::vector<int> p = picks(run);
                      ASSERT_FALSE(p.empty());
                      EXPECT_EQ(p.front(), w.objectIndex("red")) << planText(run.result);
                      const ManipulationPayload& last = payloadOf(run.result.plan.back());
                      EXPECT_EQ(last.kind, ManipulationActionKind::Stack) << planText(run.result);
                      EXPECT_EQ(last.object, w.objectIndex("black")) << planText(run.result);
                      EXPECT_EQ(last.base, w.objectIndex("blue")) << planText(run.result);
                  });
}

TEST(PaperProblems, P5ClearsTwoCylindersBeforeTakingRed) {
    // Red is boxed in by its eight neighbours: no grasp of red is free until two of them have
    // moved (the scene's design), so a plan picks at least two other cylinders before red.
    planOverSeeds(paper("p5_crowded"), "p5", SweepOptions(6, 5).withExpansions(40).withoutRuns(),
                  [](const PlanRun& run) {
                      const int red = run.problem.domain->world().objectIndex("red");
                      const std::vector<int> p = picks(run);
                      ASSERT_FALSE(p.empty());
                      EXPECT_EQ(p.back(), red) << planText(run.result);
                      const std::set<int> before(p.begin(), p.end() - 1);
                      EXPECT_GE(before.size() - before.count(red), 2u) << planText(run.result);
                  });
}

TEST(PaperProblems, P6SeparatesTheBlueAndGreenBlocks) {
    // Ten blocks, each outside its region at the start: each is picked and put down (SeedSweep's
    // checks), so a plan has 20 actions at least.
    planOverSeeds(paper("p6_separate"), "p6", SweepOptions(8, 7).withoutRuns());
}
