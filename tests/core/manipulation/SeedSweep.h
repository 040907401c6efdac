#pragma once
// Properties of planning over several seeds (docs/decisions/0060-test-seeds.md): a test plans a
// scene on seeds 1..n and asserts what must hold on every seed (each plan accepted by both
// independent validators, its length within bounds the problem implies, each object the goal
// names moved) and how often it must solve (at least k of n), never what one seed does.
//
// HBF_TEST_SEEDS=FIRST-LAST plans on that range instead (e.g. 1-60 to measure a rate, 61-120 for
// the held-out seeds) and scales k to the range; HBF_TEST_EXPANSIONS=N replaces every sweep's
// expansion budget (to measure how many a problem needs). Every sweep prints its rate.
#include "PlanHelpers.h"

#include "manipulation/ManipulationPayload.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace hbf::manipulation::test {

// The seeds a test plans with: 1..n, or the range HBF_TEST_SEEDS names.
inline std::vector<std::uint64_t> testSeeds(int n) {
    std::uint64_t first = 1, last = static_cast<std::uint64_t>(n);
    if (const char* range = std::getenv("HBF_TEST_SEEDS")) {
        unsigned long long a = 0, b = 0;
        if (std::sscanf(range, "%llu-%llu", &a, &b) == 2 && a <= b) {
            first = a;
            last = b;
        }
    }
    std::vector<std::uint64_t> seeds;
    for (std::uint64_t s = first; s <= last; ++s) seeds.push_back(s);
    return seeds;
}

// How many of `count` seeds must solve when the test asks for k of n (k itself on 1..n).
inline int requiredSolved(int k, int n, std::size_t count) {
    return static_cast<int>(std::floor(double(k) * double(count) / double(n)));
}

// The objects whose goal does not hold at the start and that a plan must therefore move (an
// InRegion or On goal) or take (a Holding goal).
struct GoalObjects {
    std::set<int> moved, taken;
};

inline GoalObjects goalObjects(const scene::Scene& scene, const TabletopProblem& tp) {
    GoalObjects out;
    const planner::Problem& p = *tp.problem;
    const ManipulationWorld& w = tp.domain->world();
    using T = scene::GoalConstraint::Type;
    for (std::size_t i = 0; i < scene.goal.size() && i < p.goal().size(); ++i) {
        const scene::GoalConstraint& g = scene.goal[i];
        if (p.constraints().holds(p.goal()[i], p.initialState())) continue;
        if (g.type == T::InRegion || g.type == T::On) out.moved.insert(w.objectIndex(g.object));
        if (g.type == T::Holding) out.taken.insert(w.objectIndex(g.object));
    }
    return out;
}

// The fewest actions the goal allows: an object to move is picked and then placed or stacked, or
// is pushed from a standoff the robot must move to first (two actions either way); an object to
// hold is picked.
inline std::size_t goalLowerBound(const GoalObjects& g) {
    std::set<int> taken = g.taken;
    for (int o : g.moved) taken.erase(o);
    return 2 * g.moved.size() + taken.size();
}

// The most actions a sensible plan of the scene needs: each goal constraint one relocation of its
// object (a move to it, its pick, the move holding it, its place) and one action of its own (a
// Clean, a Cook), each movable object moved out of the way at most twice more, and one move (to
// the home configuration). A longer plan shuffles objects to and fro.
inline std::size_t sceneUpperBound(const scene::Scene& scene) {
    return 5 * scene.goal.size() + 8 * scene.objects.size() + 1;
}

// Every solved run: both validators accept the plan, its length lies within the bounds, and the
// plan picks or pushes every object the goal moves and picks every object it holds.
inline void expectSolvedPlanProperties(const scene::Scene& scene, const PlanRun& run,
                                       const std::string& what) {
    ASSERT_TRUE(run.result.solved());
    EXPECT_TRUE(run.model.valid) << what << ": " << run.model.message << "\n"
                                 << planText(run.result);
    EXPECT_TRUE(run.geometric.valid) << what << ": " << run.geometric.message << "\n"
                                     << planText(run.result);
    const GoalObjects g = goalObjects(scene, run.problem);
    EXPECT_GE(run.result.plan.size(), goalLowerBound(g)) << what << "\n" << planText(run.result);
    EXPECT_LE(run.result.plan.size(), sceneUpperBound(scene)) << what << "\n"
                                                              << planText(run.result);
    std::set<int> picked, pushed, put;
    for (const planner::Action& a : run.result.plan) {
        const auto* p = dynamic_cast<const ManipulationPayload*>(a.payload.get());
        ASSERT_NE(p, nullptr) << what << ": " << a.name << " has no payload";
        if (p->kind == ManipulationActionKind::Pick) picked.insert(p->object);
        if (p->kind == ManipulationActionKind::Push) pushed.insert(p->object);
        if (p->kind == ManipulationActionKind::Place || p->kind == ManipulationActionKind::Stack)
            put.insert(p->object);
    }
    for (int o : g.moved) {
        EXPECT_TRUE(pushed.count(o) || (picked.count(o) && put.count(o)))
            << what << ": object " << o << " is neither pushed nor picked and put down\n"
            << planText(run.result);
    }
    for (int o : g.taken)
        EXPECT_TRUE(picked.count(o)) << what << ": object " << o << " is never picked\n"
                                     << planText(run.result);
}

struct SeedSweep {
    std::vector<std::uint64_t> seeds;
    std::vector<PlanRun> runs;  // one a seed, in the order of `seeds`
    int solved = 0;
};

struct SweepOptions {
    SweepOptions(int seeds, int solved) : n(seeds), k(solved) {}
    SweepOptions& withExpansions(std::int64_t e) {
        expansions = e;
        return *this;
    }
    SweepOptions& withGreedyGrowth() {
        greedy = true;
        return *this;
    }
    SweepOptions& withoutRuns() {
        keepRuns = false;
        return *this;
    }
    int n;  // seeds 1..n
    int k;  // at least k of them must solve
    // The budget: forward expansions (machine-independent, so the rate does not depend on the
    // load), and a time limit that should never bind (a guard against a run that hangs).
    std::int64_t expansions = 100;
    double timeLimit = 60.0;
    std::optional<bool> greedy;
    bool keepRuns = true;  // false: keep only the count of solved seeds (large problems)
};

// Plans `scene` on testSeeds(n), checks every solved plan (expectSolvedPlanProperties, then
// `each` for the test's own properties), and expects at least k solved. Prints the rate.
inline SeedSweep planOverSeeds(const scene::Scene& scene, const std::string& what,
                               const SweepOptions& o,
                               const std::function<void(const PlanRun&)>& each = {}) {
    SeedSweep sweep;
    sweep.seeds = testSeeds(o.n);
    const char* budget = std::getenv("HBF_TEST_EXPANSIONS");
    const std::int64_t expansions = budget ? std::atoll(budget) : o.expansions;
    std::vector<double> seconds;
    std::vector<std::int64_t> visited;
    std::size_t shortest = 0, longest = 0;
    for (std::uint64_t seed : sweep.seeds) {
        PlanRun run = planScene(scene, seed, o.timeLimit, o.greedy, expansions);
        seconds.push_back(run.seconds);
        const std::string label = what + ", seed " + std::to_string(seed);
        if (run.result.solved()) {
            ++sweep.solved;
            visited.push_back(run.result.stats.statesVisited);
            const std::size_t n = run.result.plan.size();
            shortest = shortest == 0 ? n : std::min(shortest, n);
            longest = std::max(longest, n);
            expectSolvedPlanProperties(scene, run, label);
            if (each) each(run);
        } else {
            std::printf("%s: %s after %lld visited, %.3f s\n", label.c_str(),
                        planner::toString(run.result.status),
                        static_cast<long long>(run.result.stats.statesVisited), run.seconds);
        }
        if (o.keepRuns) sweep.runs.push_back(std::move(run));
    }
    std::sort(seconds.begin(), seconds.end());
    std::sort(visited.begin(), visited.end());
    const auto median = [](const auto& v) { return v.empty() ? 0 : v[v.size() / 2]; };
    std::printf(
        "%s: %d of %zu solved (seeds %llu-%llu, at most %lld expansions), %zu-%zu "
        "actions, visited median %lld max %lld, median %.3f s, max %.3f s\n",
        what.c_str(), sweep.solved, sweep.seeds.size(),
        static_cast<unsigned long long>(sweep.seeds.front()),
        static_cast<unsigned long long>(sweep.seeds.back()), static_cast<long long>(expansions),
        shortest, longest, static_cast<long long>(median(visited)),
        static_cast<long long>(visited.empty() ? 0 : visited.back()), median(seconds),
        seconds.back());
    std::fflush(stdout);
    EXPECT_GE(sweep.solved, requiredSolved(o.k, o.n, sweep.seeds.size()))
        << what << ": too few seeds solved";
    return sweep;
}

}  // namespace hbf::manipulation::test
