#include "PlanHelpers.h"
#include "SeedSweep.h"

#include "manipulation/ManipulationPayload.h"

#include <atomic>
#include <thread>
#include <vector>

#include <cstdlib>
#include <iostream>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

void report(const char* name, const PlanRun& run) {
    std::cout << name << ": " << planner::toString(run.result.status) << ", "
              << run.result.plan.size() << " actions, " << run.seconds << " s, visited "
              << run.result.stats.statesVisited << ", samples " << run.result.stats.samplesAccepted
              << "/" << run.result.stats.samplesTried << "\n"
              << planText(run.result);
    if (!run.result.solved())
        std::cout << run.result.message << "\n" << run.result.diagnosis.summary << "\n";
}

}  // namespace

// Each scene below is planned on several seeds (SeedSweep.h): every plan found passes both
// validators, its length lies within the bounds its goal and scene imply, and at least k of the n
// seeds solve it, k set with a margin below the rate measured over seeds 1-60.

TEST(ManipulationPlan, PusherMovesBFirstThenPushesAIntoTheCabinet) {
    const scene::Scene scene = loadExample("scenes/examples/push_cabinet.json");
    // B stands between A and the cabinet: every plan pushes B aside before it pushes A in.
    planOverSeeds(scene, "push_cabinet", {5, 4}, [](const PlanRun& run) {
        const ManipulationWorld& w = run.problem.domain->world();
        int firstB = -1, lastA = -1;
        for (size_t i = 0; i < run.result.plan.size(); ++i) {
            const auto* p =
                dynamic_cast<const ManipulationPayload*>(run.result.plan[i].payload.get());
            if (p->kind != ManipulationActionKind::Push) continue;
            if (p->object == w.objectIndex("B") && firstB < 0) firstB = static_cast<int>(i);
            if (p->object == w.objectIndex("A")) lastA = static_cast<int>(i);
        }
        ASSERT_GE(firstB, 0) << planText(run.result);
        EXPECT_LT(firstB, lastA) << planText(run.result);
    });
}

TEST(ManipulationPlan, GripperPicksAndPlacesAPastThePost) {
    planOverSeeds(loadExample("scenes/examples/pick_place_gripper.json"), "pick_place_gripper",
                  {5, 4});
}

TEST(ManipulationPlan, KitchenCleansCooksAndServes) {
    planOverSeeds(loadExample("scenes/examples/kitchen.json"), "kitchen",
                  SweepOptions(5, 4).withExpansions(200), [](const PlanRun& run) {
                      bool cleaned = false, cooked = false;
                      for (const planner::Action& a : run.result.plan) {
                          const auto& p = dynamic_cast<const ManipulationPayload&>(*a.payload);
                          cleaned = cleaned || p.kind == ManipulationActionKind::Clean;
                          cooked = cooked || p.kind == ManipulationActionKind::Cook;
                      }
                      EXPECT_TRUE(cleaned && cooked) << planText(run.result);
                  });
}

TEST(ManipulationPlan, PandaPicksAndPlaces) {
    planOverSeeds(loadExample("scenes/examples/pick_place_panda.json"), "pick_place_panda", {5, 4});
}

TEST(ManipulationPlan, PandaRegraspsFromASideGraspToATopGrasp) {
    // T stands under a roof (side grasps only) and must go into a walled bin (top grasps only):
    // every plan sets T down in the open and takes it again with another grasp. Not every seed
    // solves it: 27 of seeds 1-40 do within 100 expansions, each of them within 10 states, so 30
    // expansions lose none of them and keep the failing runs short (docs/manipulation.md).
    const scene::Scene scene = scene::loadScene(std::string(HBF_SOURCE_DIR) +
                                                "/tests/core/manipulation/data/regrasp_panda.json");
    planOverSeeds(scene, "regrasp_panda", SweepOptions(10, 4).withGreedyGrowth().withExpansions(30),
                  [](const PlanRun& run) {
                      std::vector<planner::ValueId> grasps;
                      for (const planner::Action& a : run.result.plan) {
                          if (a.actionTemplate == run.problem.domain->layout().pick)
                              grasps.push_back(a.args[2]);
                      }
                      ASSERT_GE(grasps.size(), 2u) << planText(run.result);
                      EXPECT_NE(grasps.front(), grasps.back()) << planText(run.result);
                  });
}

// Not part of the suite (minutes on 2 cores): the paper's six problems, for measuring.
TEST(ManipulationPlan, DISABLED_PaperProblems) {
    for (const char* p :
         {"p1_push", "p2_distractors", "p3_regrasp", "p4_stacking", "p5_crowded", "p6_separate"}) {
        const PlanRun run =
            planScene(loadExample(std::string("scenes/paper/") + p + ".json"), 1, 30.0);
        report(p, run);
        if (run.result.solved()) std::cout << "valid: " << run.geometric.message << "\n";
    }
}

TEST(ManipulationPlan, DISABLED_OneScene) {
    const char* f = std::getenv("HBF_SCENE");
    if (!f) GTEST_SKIP();
    const char* seed = std::getenv("HBF_SEED");
    const PlanRun run =
        planScene(loadExample(f), seed ? std::strtoull(seed, nullptr, 10) : 1, 10.0);
    report(f, run);
    if (run.result.solved()) std::cout << "valid: " << run.geometric.message << "\n";
}

static void expectSamePlans(const PlanRun& a, const PlanRun& b) {
    ASSERT_TRUE(a.result.solved());
    ASSERT_TRUE(b.result.solved());
    ASSERT_EQ(planText(a.result), planText(b.result));
    for (size_t i = 0; i < a.result.plan.size(); ++i) {
        const auto& pa = dynamic_cast<const ManipulationPayload&>(*a.result.plan[i].payload);
        const auto& pb = dynamic_cast<const ManipulationPayload&>(*b.result.plan[i].payload);
        ASSERT_EQ(pa.path.size(), pb.path.size());
        for (size_t k = 0; k < pa.path.size(); ++k) EXPECT_EQ(pa.path[k], pb.path[k]);
        EXPECT_TRUE(pa.objectAfter.isApprox(pb.objectAfter, 0.0));
    }
    EXPECT_EQ(a.result.stats.statesVisited, b.result.stats.statesVisited);
    EXPECT_EQ(a.result.stats.samplesTried, b.result.stats.samplesTried);
}

TEST(ManipulationPlan, SameSeedSamePlan) {
    const scene::Scene scene = loadExample("scenes/examples/pick_place_gripper.json");
    const PlanRun a = planScene(scene, 5), b = planScene(scene, 5);
    expectSamePlans(a, b);
}

TEST(ManipulationPlan, SameSeedSamePlanOnALoadedMachine) {
    // Motion queries stop on a collision-check budget, not the clock
    // (docs/collision-and-motion.md): two threads spinning beside the planner (on 2 cores) change
    // nothing in the plan.
    // The regrasp under a roof runs RRT-Connect queries, so the budget is exercised: the test
    // takes the first of the test seeds whose quiet run solves it through RRT-Connect. Both runs
    // end by the same expansion budget (the clock, a guard, never binds), so the load can only
    // make them slower.
    constexpr double kGuard = 300.0;
    constexpr std::int64_t kExpansions = 30;
    const scene::Scene scene = scene::loadScene(std::string(HBF_SOURCE_DIR) +
                                                "/tests/core/manipulation/data/regrasp_panda.json");
    const auto rrtQueries = [](const PlanRun& run) {
        for (const auto& [name, value] : run.problem.problem->domainStatistics())
            if (name == "rrt_queries") return value;
        return -1.0;
    };
    std::uint64_t seed = 0;
    std::optional<PlanRun> found;
    for (std::uint64_t s : testSeeds(10)) {
        PlanRun run = planScene(scene, s, kGuard, std::nullopt, kExpansions);
        if (run.result.solved() && rrtQueries(run) > 0) {
            seed = s;
            found.emplace(std::move(run));
            break;
        }
    }
    ASSERT_TRUE(found.has_value())
        << "no test seed solves the regrasp through RRT-Connect: the test would not exercise its "
           "budget";
    const PlanRun& quiet = *found;
    std::atomic<bool> done{false};
    std::vector<std::thread> hogs;
    for (int i = 0; i < 2; ++i)
        hogs.emplace_back([&done] {
            volatile double x = 0;
            while (!done) x = x + 1.0;
        });
    const PlanRun loaded = planScene(scene, seed, kGuard, std::nullopt, kExpansions);
    done = true;
    for (std::thread& t : hogs) t.join();
    expectSamePlans(quiet, loaded);
    EXPECT_GT(quiet.result.plan.size(), 0u);
    std::cout << "seed " << seed << ": rrt_queries = " << rrtQueries(quiet) << "\n";
}

TEST(ManipulationPlan, CancelStopsWithin100Milliseconds) {
    // An unsolvable variant (the goal region is inside the post) keeps the planner sampling.
    scene::Scene scene = loadExample("scenes/examples/pick_place_gripper.json");
    scene.regions[0].min = Eigen::Vector3d(-0.03, -0.03, 0);
    scene.regions[0].max = Eigen::Vector3d(0.03, 0.03, 0);
    TabletopProblem tp = buildTabletopProblem(scene);
    planner::Control control;
    std::chrono::steady_clock::time_point cancelledAt;
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        cancelledAt = std::chrono::steady_clock::now();
        control.cancel();
    });
    const planner::Result r = planner::Planner().solve(*tp.problem, control);
    const auto returned = std::chrono::steady_clock::now();
    canceller.join();
    EXPECT_EQ(r.status, planner::PlanStatus::Cancelled) << planner::toString(r.status);
    EXPECT_LT(std::chrono::duration<double>(returned - cancelledAt).count(), 0.1);
}

TEST(ManipulationPlan, GripperStacksAOnB) {
    scene::Scene scene = loadExample("scenes/examples/pick_place_gripper.json");
    scene::MovableObject b = scene.objects.front();
    b.id = "B";
    b.pose = scene::ScenePose::fromRpy(Eigen::Vector3d(0.3, 0.2, 0.765));
    scene.objects.push_back(b);
    scene.goal = {scene::GoalConstraint::on("A", "B"), scene::GoalConstraint::handEmpty()};
    planOverSeeds(scene, "stack", {5, 4}, [](const PlanRun& run) {
        EXPECT_EQ(run.result.plan.back().actionTemplate, run.problem.domain->layout().stack)
            << planText(run.result);
    });
}

TEST(ManipulationPlan, GripperUnstacksBeforeMovingTheBaseBlock) {
    // A rests on B; B must go to the target. A is taken off first (the pick's lift volume of B
    // makes A's CollisionFree a precondition), never carried along or left floating.
    scene::Scene scene = loadExample("scenes/examples/pick_place_gripper.json");
    scene::MovableObject b = scene.objects.front();
    b.id = "B";
    scene.objects.push_back(b);
    scene.objects.front().pose = scene::ScenePose::fromRpy(Eigen::Vector3d(-0.3, 0, 0.815));
    scene.goal = {scene::GoalConstraint::inRegion("B", "target"),
                  scene::GoalConstraint::handEmpty()};
    // Greedy growth: with the default (grow until the budget is spent) this takes over 10 s, see
    // docs/manipulation.md.
    planOverSeeds(scene, "unstack", SweepOptions(5, 4).withGreedyGrowth(), [](const PlanRun& run) {
        const ManipulationLayout& l = run.problem.domain->layout();
        for (const planner::Action& a : run.result.plan) {
            if (a.actionTemplate != l.pick) continue;
            EXPECT_EQ(a.args[1], 0) << "the first pick must take A off B\n" << planText(run.result);
            break;
        }
    });
}

TEST(ManipulationPlan, FailureDiagnosisNamesTheSamplersRejections) {
    // The goal region lies under the post: the planner's "why it failed" names the reason.
    scene::Scene scene = loadExample("scenes/examples/pick_place_gripper.json");
    scene.regions[0].min = Eigen::Vector3d(-0.03, -0.03, 0);
    scene.regions[0].max = Eigen::Vector3d(0.03, 0.03, 0);
    const PlanRun run = planScene(scene, 1, 0.3);
    ASSERT_FALSE(run.result.solved());
    EXPECT_NE(run.result.diagnosis.summary.find("InRegion(A, target)"), std::string::npos)
        << run.result.diagnosis.summary;
    EXPECT_NE(run.result.diagnosis.summary.find("in collision with post"), std::string::npos)
        << run.result.diagnosis.summary;
}

namespace {

// The pushes of a plan: the object moves along a straight horizontal line, upright.
void expectStraightHandPushes(const PlanRun& run, const std::string& object, int* pushes) {
    const ManipulationWorld& w = run.problem.domain->world();
    *pushes = 0;
    for (const planner::Action& a : run.result.plan) {
        const auto* p = dynamic_cast<const ManipulationPayload*>(a.payload.get());
        ASSERT_NE(p, nullptr);
        EXPECT_NE(p->kind, ManipulationActionKind::Pick) << "the object cannot be grasped";
        if (p->kind != ManipulationActionKind::Push) continue;
        ++*pushes;
        EXPECT_EQ(p->object, w.objectIndex(object));
        ASSERT_GE(p->objectPath.size(), 3u);
        ASSERT_EQ(p->objectPath.size(), p->path.size());
        const Eigen::Vector3d a0 = p->objectPath.front().translation();
        const Eigen::Vector3d a1 = p->objectPath.back().translation();
        ASSERT_GT((a1 - a0).norm(), 1e-3);
        const Eigen::Vector3d dir = (a1 - a0).normalized();
        for (const geometry::Pose& pose : p->objectPath) {
            const Eigen::Vector3d d = pose.translation() - a0;
            EXPECT_LT((d - d.dot(dir) * dir).norm(), 1e-4) << "off the push line";
            EXPECT_NEAR(pose.translation().z(), a0.z(), 1e-5);
            EXPECT_TRUE(pose.linear().isApprox(p->objectPath.front().linear(), 1e-5));
        }
    }
}

}  // namespace

TEST(ManipulationPlan, PandaPushesABlockTooWideToGrasp) {
    // Paper problem 1: a 12 cm block, the Panda's fingers open 8 cm: only a hand push moves it.
    const scene::Scene scene = loadExample("scenes/paper/p1_push.json");
    const SeedSweep sweep = planOverSeeds(scene, "p1_push", {5, 4}, [](const PlanRun& run) {
        EXPECT_TRUE(run.problem.domain->world().pushesObject(0));
        int pushes = 0;
        expectStraightHandPushes(run, "block", &pushes);
        EXPECT_GE(pushes, 1);
    });

    // The validator re-checks the push: an object path that leaves the hand is refused.
    const auto solved = std::find_if(sweep.runs.begin(), sweep.runs.end(),
                                     [](const PlanRun& r) { return r.result.solved(); });
    ASSERT_NE(solved, sweep.runs.end());
    const PlanRun& run = *solved;
    std::vector<planner::Action> tampered = run.result.plan;
    for (planner::Action& a : tampered) {
        const auto* p = dynamic_cast<const ManipulationPayload*>(a.payload.get());
        if (p->kind != ManipulationActionKind::Push) continue;
        auto copy = std::make_shared<ManipulationPayload>(*p);
        copy->objectPath.back().translation().y() += 0.01;
        a.payload = copy;
        break;
    }
    const planner::ValidationReport bad =
        ManipulationPlanValidator(run.problem.domain->world()).validate(tampered);
    EXPECT_FALSE(bad.valid);
    EXPECT_NE(bad.message.find("follow"), std::string::npos) << bad.message;
}

TEST(ManipulationPlan, GripperPushesABlockTooWideToGrasp) {
    // The gripper's fingers open 10 cm; a 12 cm block must be pushed into the target.
    scene::Scene scene = loadExample("scenes/examples/pick_place_gripper.json");
    scene.objects[0].shape.shape = geometry::Shape::box(0.12, 0.12, 0.05);
    scene.objects[0].pose =
        scene::ScenePose::fromRpy(Eigen::Vector3d(-0.3, 0.25, 0.765), Eigen::Vector3d::Zero());
    planOverSeeds(scene, "gripper_push", {5, 4}, [](const PlanRun& run) {
        int pushes = 0;
        expectStraightHandPushes(run, "A", &pushes);
        EXPECT_GE(pushes, 1);
    });
}
