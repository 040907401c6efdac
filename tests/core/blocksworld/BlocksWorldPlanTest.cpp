#include "blocksworld/BlocksWorldDomain.h"
#include "planner/events/EventLog.h"
#include "planner/model/PlanValidator.h"
#include "planner/Planner.h"

#include <gtest/gtest.h>

using namespace hbf::planner;
using namespace hbf::blocksworld;

namespace {

Result plan(const BlocksWorldSpec& spec, PlannerOptions options,
            std::unique_ptr<Problem>* keep = nullptr) {
    auto problem = BlocksWorldDomain(spec).makeProblem();
    Control control;
    control.setTimeLimit(20.0);
    Result r = Planner(options).solve(*problem, control);
    if (r.solved()) {
        const ValidationReport v = PlanValidator(*problem).validate(r.plan);
        EXPECT_TRUE(v.valid) << v.message;
    }
    if (keep) *keep = std::move(problem);
    return r;
}

}  // namespace

// The blocks-world samplers draw nothing at random, so a plan and its counts are the same on every
// seed: the exact lengths and state counts below are properties of the search, not of one seed
// (docs/decisions/0060-test-seeds.md).
TEST(BlocksWorldPlan, ThePlanDoesNotDependOnTheSeed) {
    const Result first = plan(restackSpec(10, 5), {});
    ASSERT_TRUE(first.solved()) << first.message;
    for (std::uint64_t seed = 2; seed <= 10; ++seed) {
        PlannerOptions o;
        o.seed = seed;
        const Result r = plan(restackSpec(10, 5), o);
        ASSERT_TRUE(r.solved()) << "seed " << seed << ": " << r.message;
        ASSERT_EQ(r.plan.size(), first.plan.size()) << "seed " << seed;
        for (std::size_t i = 0; i < r.plan.size(); ++i)
            EXPECT_EQ(r.plan[i].name, first.plan[i].name) << "seed " << seed << ", action " << i;
        EXPECT_EQ(r.stats.statesVisited, first.stats.statesVisited) << "seed " << seed;
    }
}

TEST(BlocksWorldPlan, Restack10Of5TakesTenActions) {
    Result r = plan(restackSpec(10, 5), {});
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(r.plan.size(), 10u);
    EXPECT_EQ(r.stats.statesVisited, 6);
}

TEST(BlocksWorldPlan, RestackRegressionBothSearchesBothHeuristics) {
    for (SearchKind search : {SearchKind::GreedyBestFirst, SearchKind::HillClimbing}) {
        for (HeuristicKind h : {HeuristicKind::Ff, HeuristicKind::Zero}) {
            // H_0 gives no guidance: the search is breadth-first over the helpful actions (the
            // paper's H_0 column), so it gets only the small cases.
            for (int height : {2, 5, 10}) {
                if (h == HeuristicKind::Zero && height > 5) continue;
                PlannerOptions o;
                o.search = search;
                o.heuristic = h;
                Result r = plan(restackSpec(2 * height, height), o);
                ASSERT_TRUE(r.solved())
                    << toString(search) << "/" << toString(h) << " " << height << ": " << r.message;
                EXPECT_EQ(r.plan.size(), static_cast<size_t>(2 * height))
                    << toString(search) << "/" << toString(h);
            }
        }
    }
}

TEST(BlocksWorldPlan, Restack40Of20VisitsTheReferenceStateCount) {
    // The author's Python HBF visits 6 / 11 / 21 states for 10/5, 20/10, 40/20 (issue 3).
    Result r = plan(restackSpec(40, 20), {});
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(r.plan.size(), 40u);
    EXPECT_EQ(r.stats.statesVisited, 21);
}

TEST(BlocksWorldPlan, GreedyGrowthGivesTheSamePlanWithASmallerGraph) {
    PlannerOptions greedy;
    greedy.with("search.greedy_growth", 1.0);
    Result a = plan(restackSpec(20, 10), {});
    Result b = plan(restackSpec(20, 10), greedy);
    ASSERT_TRUE(a.solved());
    ASSERT_TRUE(b.solved());
    EXPECT_EQ(b.plan.size(), 20u);
    EXPECT_LT(b.stats.graphActions, a.stats.graphActions);
}

TEST(BlocksWorldPlan, SussmanAnomalyAndSmallCases) {
    BlocksWorldSpec sussman;
    sussman.initial = {{"a", "c"}, {"b"}};
    sussman.goal = {{"a", "b", "c"}};
    Result r = plan(sussman, {});
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(r.plan.size(), 8u);  // greedy: builds c on b first, then undoes it (optimal is 6)

    BlocksWorldSpec solved;
    solved.initial = {{"a", "b"}};
    solved.goal = {{"a", "b"}};
    r = plan(solved, {});
    ASSERT_TRUE(r.solved());
    EXPECT_TRUE(r.plan.empty());

    BlocksWorldSpec tower;
    tower.initial = {{"a"}, {"b"}, {"c"}};
    tower.goal = {{"a", "b", "c"}};
    r = plan(tower, {});
    ASSERT_TRUE(r.solved());
    EXPECT_EQ(r.plan.size(), 4u);
    EXPECT_EQ(r.plan[0].name, "pick(b)");
}

TEST(BlocksWorldPlan, SameSeedSamePlanAndEvents) {
    auto run = [](std::vector<std::string>& lines) {
        auto problem = BlocksWorldDomain(restackSpec(8, 4)).makeProblem();
        hbf::planner::EventLog log;
        Planner planner;
        planner.setObserver(&log);
        Control control;
        control.setIterationLimit(100);
        Result r = planner.solve(*problem, control);
        lines = log.lines();
        return r;
    };
    std::vector<std::string> a, b;
    run(a);
    run(b);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
}
