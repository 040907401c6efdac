#include "MockDomains.h"

#include "planner/Planner.h"
#include "planner/events/EventLog.h"
#include "planner/model/PlanValidator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

using namespace hbf::planner;
using hbf::planner::testing::keyDoorProblem;
using hbf::planner::testing::plateauProblem;
using hbf::planner::testing::regionProblem;
using hbf::planner::testing::twoGraspProblem;

namespace {

std::vector<std::string> names(const std::vector<Action>& plan) {
    std::vector<std::string> out;
    for (const Action& a : plan) out.push_back(a.name);
    return out;
}

// Solves p with the given heuristic (other options default), recording the search's events.
Result solveLogged(Problem& p, HeuristicKind kind, EventLog& log) {
    PlannerOptions o;
    o.heuristic = kind;
    Planner planner(o);
    planner.setObserver(&log);
    Control control;
    return planner.solve(p, control);
}

// h of the initial state, read from the first StateExpanded event.
double rootH(HeuristicKind kind, bool returnHome) {
    auto p = keyDoorProblem(returnHome);
    EventLog log;
    solveLogged(*p, kind, log);
    for (const SearchEvent& e : log.events()) {
        if (const auto* x = std::get_if<StateExpanded>(&e)) return x->h;
    }
    return -1.0;
}

}  // namespace

TEST(Planner, KeyDoorOptimalPlanWithEverySearchAndHeuristic) {
    for (SearchKind search : {SearchKind::GreedyBestFirst, SearchKind::HillClimbing}) {
        for (HeuristicKind h :
             {HeuristicKind::Ff, HeuristicKind::Add, HeuristicKind::Max, HeuristicKind::Zero}) {
            auto p = keyDoorProblem();
            PlannerOptions o;
            o.search = search;
            o.heuristic = h;
            Control control;
            control.setTimeLimit(10);
            const Result r = Planner(o).solve(*p, control);
            ASSERT_TRUE(r.solved()) << toString(search) << "/" << toString(h) << ": " << r.message;
            EXPECT_EQ(names(r.plan), (std::vector<std::string>{"move(r0,r1)", "pick-key", "unlock",
                                                               "move(r1,r2)"}));
            EXPECT_DOUBLE_EQ(r.cost, 4.0);
            EXPECT_TRUE(PlanValidator(*p).validate(r.plan).valid);
        }
    }
}

TEST(Planner, ReturnHomeNeedsTheDeletedFactBack) {
    auto p = keyDoorProblem(true);
    Control control;
    const Result r = Planner().solve(*p, control);
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(names(r.plan),
              (std::vector<std::string>{"move(r0,r1)", "pick-key", "unlock", "move(r1,r0)"}));
    EXPECT_TRUE(PlanValidator(*p).validate(r.plan).valid);
}

TEST(Heuristics, MatchHandComputedValues) {
    EXPECT_DOUBLE_EQ(rootH(HeuristicKind::Ff, false), 4.0);
    EXPECT_DOUBLE_EQ(rootH(HeuristicKind::Add, false), 6.0);
    EXPECT_DOUBLE_EQ(rootH(HeuristicKind::Max, false), 4.0);
    EXPECT_DOUBLE_EQ(rootH(HeuristicKind::Zero, false), 0.0);
    // The delete relaxation believes robot = r0 still holds after leaving: one action short.
    EXPECT_DOUBLE_EQ(rootH(HeuristicKind::Ff, true), 3.0);
    EXPECT_DOUBLE_EQ(rootH(HeuristicKind::Add, true), 4.0);
}

TEST(Heuristics, ApproximatePlanIsTheRelaxedPlanInOrder) {
    auto p = keyDoorProblem();
    EventLog log;
    Planner planner;
    planner.setObserver(&log);
    Control control;
    planner.solve(*p, control);
    const ApproximatePlan* first = nullptr;
    for (const SearchEvent& e : log.events()) {
        if ((first = std::get_if<ApproximatePlan>(&e))) break;
    }
    ASSERT_NE(first, nullptr);
    std::vector<std::string> plan;
    for (ActionId a : first->actions) plan.push_back(p->actions().get(a).name);
    EXPECT_EQ(plan, (std::vector<std::string>{"move(r0,r1)", "pick-key", "unlock", "move(r1,r2)"}));
}

TEST(Planner, EstimatesInformTheHeuristicButAreNeverApplied) {
    auto p = keyDoorProblem(false, true, true);
    EventLog log;
    const Result r = solveLogged(*p, HeuristicKind::Ff, log);
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(names(r.plan),
              (std::vector<std::string>{"move(r0,r1)", "pick-key", "unlock", "move(r1,r2)"}));
    bool sawRoot = false;
    for (const SearchEvent& e : log.events()) {
        if (const auto* x = std::get_if<StateExpanded>(&e); x && !sawRoot) {
            EXPECT_DOUBLE_EQ(x->h, 1.0) << "the relaxed plan is the estimate alone";
            sawRoot = true;
        }
    }
    EXPECT_TRUE(sawRoot);
    const Action* estimate = nullptr;
    for (ActionId a = 0; a < p->actions().size(); ++a) {
        if (p->actions().get(a).estimate) estimate = &p->actions().get(a);
    }
    ASSERT_NE(estimate, nullptr);
    const ValidationReport v = PlanValidator(*p).validate({*estimate});
    EXPECT_FALSE(v.valid);
    EXPECT_EQ(v.failedStep, 0);
    EXPECT_NE(v.message.find("estimate"), std::string::npos) << v.message;
}

TEST(PlanValidator, RejectsCorruptedPlans) {
    auto p = keyDoorProblem();
    Control control;
    const Result r = Planner().solve(*p, control);
    ASSERT_TRUE(r.solved());
    const PlanValidator v(*p);
    EXPECT_TRUE(v.validate(r.plan).valid);

    auto swapped = r.plan;
    std::swap(swapped[1], swapped[2]);
    const ValidationReport s = v.validate(swapped);
    EXPECT_FALSE(s.valid);
    EXPECT_EQ(s.failedStep, 1);
    EXPECT_NE(s.message.find("key = held"), std::string::npos) << s.message;

    auto truncated = r.plan;
    truncated.pop_back();
    const ValidationReport t = v.validate(truncated);
    EXPECT_FALSE(t.valid);
    EXPECT_NE(t.message.find("goal 'robot = r2'"), std::string::npos) << t.message;

    auto badEffect = r.plan;
    badEffect[0].effects[0].value = 99;
    EXPECT_FALSE(v.validate(badEffect).valid);

    auto badPre = r.plan;
    badPre[0].preconditions.push_back(12345);
    EXPECT_FALSE(v.validate(badPre).valid);
}

TEST(Planner, ContinuousSamplerSolvesTestGoal) {
    // On every seed of 1-10 (docs/decisions/0060-test-seeds.md): one sampled value in the region
    // is the whole plan, and samples outside it were drawn and refused on the way.
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        auto p = regionProblem(4.0, 5.0);
        PlannerOptions o;
        o.seed = seed;
        Control control;
        control.setIterationLimit(200);
        const Result r = Planner(o).solve(*p, control);
        ASSERT_TRUE(r.solved()) << "seed " << seed << ": " << r.message;
        ASSERT_EQ(r.plan.size(), 1u) << "seed " << seed;
        EXPECT_TRUE(PlanValidator(*p).validate(r.plan).valid) << "seed " << seed;
        EXPECT_GT(r.stats.samplesTried, r.stats.samplesAccepted) << "seed " << seed;
    }
}

TEST(Planner, InfeasibleWhenEverySamplerIsExhaustedAndSaysWhy) {
    auto p = keyDoorProblem(false, /*withKey=*/false);
    Control control;
    const Result r = Planner().solve(*p, control);
    EXPECT_EQ(r.status, PlanStatus::Infeasible) << r.message;
    ASSERT_EQ(r.diagnosis.unreachedGoals.size(), 1u);
    const UnreachedGoal& g = r.diagnosis.unreachedGoals[0];
    EXPECT_EQ(g.text, "robot = r2");
    bool keyOnFrontier = false;
    for (const auto& f : g.frontier) keyOnFrontier = keyOnFrontier || f.text == "key = held";
    EXPECT_TRUE(keyOnFrontier) << r.diagnosis.summary;
}

TEST(Planner, BudgetEndsUnreachableRegionWithRejectionReasons) {
    auto p = regionProblem(20.0, 30.0);
    Control control;
    control.setIterationLimit(5);
    PlannerOptions o;
    o.with("search.sampler_calls_per_expansion", 3);
    const Result r = Planner(o).solve(*p, control);
    EXPECT_EQ(r.status, PlanStatus::Timeout);  // never "infeasible": the sampler can still produce
    EXPECT_EQ(r.stats.expansions, 5);
    ASSERT_EQ(r.diagnosis.unreachedGoals.size(), 1u);
    const auto& frontier = r.diagnosis.unreachedGoals[0].frontier;
    ASSERT_EQ(frontier.size(), 1u);
    ASSERT_EQ(frontier[0].samplers.size(), 1u);
    const SamplerReport& s = frontier[0].samplers[0];
    ASSERT_EQ(s.stats.rejected.size(), 1u);
    EXPECT_EQ(s.stats.rejected[0].first, "outside region");
    EXPECT_EQ(s.stats.rejected[0].second, s.stats.tried);
    EXPECT_NE(r.diagnosis.summary.find("rejected: outside region"), std::string::npos)
        << r.diagnosis.summary;
}

TEST(Planner, ResamplingGrowsWithRegeneration) {
    // The k-th expansion of a state may make k * search.sampler_calls_per_expansion calls.
    auto p = regionProblem(20.0, 30.0);
    Control control;
    control.setIterationLimit(3);
    PlannerOptions o;
    o.with("search.sampler_calls_per_expansion", 2);
    const Result r = Planner(o).solve(*p, control);
    EXPECT_EQ(r.stats.samplerCalls, 2 + 4 + 6);
}

TEST(Planner, RegenerationWaitsBehindAnUphillStep) {
    // The start's H_FF (2) is below that of the only way forward (3, after pick-a), and its
    // sampler never exhausts. Re-queued with its own h, the start would be regenerated forever
    // ahead of the uphill step; with the regeneration penalty (h + k after the k-th expansion,
    // docs/algorithm.md choice 15) the step is taken after one regeneration.
    auto solve = [](double penalty) {
        auto p = plateauProblem();
        PlannerOptions o;
        o.with("search.sampler_calls_per_expansion", 2);
        o.with("search.regeneration_penalty", penalty);
        Control control;
        control.setIterationLimit(40);
        return Planner(o).solve(*p, control);
    };
    const Result r = solve(1.0);
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(names(r.plan),
              (std::vector<std::string>{"pick-a", "move(r0,r1)", "place-a", "push-b"}));
    EXPECT_LE(r.stats.expansions, 6);
    const Result plain = solve(0.0);  // the author's plain re-push
    EXPECT_FALSE(plain.solved()) << plain.stats.expansions;
}

TEST(Planner, OnePickSupportsBothPreconditionsOfThePlace) {
    // The FF extraction supports a consumer's open preconditions together (docs/algorithm.md,
    // choice 16): pick-g1 achieves both hand = A and grasp = g1, so the relaxed plan is pick-g1,
    // place-g1 (H_FF = 2), not pick-g0 (the h_add best supporter of hand = A), pick-g1, place-g1.
    // In p3 the extra pick made every state with blue displaced look one pick and one move
    // further from the goal than the start, and the search did not leave the start.
    for (HeuristicKind kind : {HeuristicKind::Ff, HeuristicKind::Add}) {
        auto p = twoGraspProblem();
        EventLog log;
        const Result r = solveLogged(*p, kind, log);
        ASSERT_TRUE(r.solved()) << r.message;
        EXPECT_EQ(names(r.plan), (std::vector<std::string>{"pick-g1", "place-g1"}));
        const ApproximatePlan* first = nullptr;
        for (const SearchEvent& e : log.events()) {
            if (const auto* x = std::get_if<ApproximatePlan>(&e)) {
                first = x;
                break;
            }
        }
        ASSERT_NE(first, nullptr);
        std::vector<std::string> plan;
        for (ActionId a : first->actions) plan.push_back(p->actions().get(a).name);
        EXPECT_EQ(plan, (std::vector<std::string>{"pick-g1", "place-g1"}));
        if (kind == HeuristicKind::Ff) {
            EXPECT_EQ(first->h, 2.0);
        } else {
            EXPECT_EQ(first->h, 3.0);  // h_add still counts hand = A and grasp = g1 apart
        }
    }
}

TEST(Planner, SamplerBugBecomesErrorResult) {
    auto p = keyDoorProblem();
    // A sampler that claims to achieve door = open with an action that does not.
    p->samplers() = SamplerRegistry();
    struct Liar final : Sampler {
        std::string name() const override { return "liar"; }
        SampleBatch next(SamplerContext&) override {
            SampleBatch b;
            Action a;
            a.name = "noop";
            b.actions.push_back(a);
            b.status = SampleStatus::Exhausted;
            return b;
        }
    };
    p->samplers().add(
        "equality",
        [](ConstraintId, const Constraint&, const Problem&) -> std::unique_ptr<Sampler> {
            return std::make_unique<Liar>();
        });
    Control control;
    const Result r = Planner().solve(*p, control);
    EXPECT_EQ(r.status, PlanStatus::Error);
    EXPECT_NE(r.message.find("noop"), std::string::npos) << r.message;
}

TEST(Determinism, SameSeedSameEventLogAndPlan) {
    auto run = [](std::uint64_t seed, std::vector<std::string>& lines) {
        auto p = regionProblem(4.0, 4.3, 2);
        EventLog log;
        PlannerOptions o;
        o.seed = seed;
        o.with("search.sampler_calls_per_expansion", 3);
        Planner planner(o);
        planner.setObserver(&log);
        Control control;
        control.setIterationLimit(500);
        const Result r = planner.solve(*p, control);
        lines = log.lines();
        return r;
    };
    std::vector<std::string> a, b, c;
    const Result ra = run(7, a);
    const Result rb = run(7, b);
    ASSERT_TRUE(ra.solved());
    EXPECT_EQ(a, b);
    EXPECT_EQ(names(ra.plan), names(rb.plan));
    EXPECT_EQ(ra.stats.samplesTried, rb.stats.samplesTried);
    run(8, c);
    EXPECT_NE(a, c);  // the seed matters
}

TEST(Control, CancelReturnsWithin100Milliseconds) {
    // A slow sampler (1 ms per draw) that never succeeds; cancel from another thread.
    auto p = regionProblem(20.0, 30.0, 1000, 1000);
    Control control;
    Result r;
    std::thread worker([&] { r = Planner().solve(*p, control); });
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    const auto t0 = std::chrono::steady_clock::now();
    control.cancel();
    worker.join();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, PlanStatus::Cancelled);
    EXPECT_LT(ms, 100.0);
}

namespace {

// Counts expansions and lets a test wait for a number of them.
class ExpansionCounter : public SearchObserver {
  public:
    void onEvent(const SearchEvent& e) override {
        if (std::holds_alternative<StateExpanded>(e)) {
            std::lock_guard lock(m_);
            ++n_;
            cv_.notify_all();
        }
        if (const auto* s = std::get_if<SamplerCalled>(&e)) {
            std::lock_guard lock(m_);
            ++calls_;
            (void)s;
            cv_.notify_all();
        }
    }
    int expansions() {
        std::lock_guard lock(m_);
        return n_;
    }
    int calls() {
        std::lock_guard lock(m_);
        return calls_;
    }
    bool waitFor(int n, int calls = 0) {
        std::unique_lock lock(m_);
        return cv_.wait_for(lock, std::chrono::seconds(5),
                            [&] { return n_ >= n && calls_ >= calls; });
    }

  private:
    std::mutex m_;
    std::condition_variable cv_;
    int n_ = 0;
    int calls_ = 0;
};

}  // namespace

TEST(Control, NSingleStepsGiveNExpansions) {
    auto p = regionProblem(20.0, 30.0);
    PlannerOptions o;
    o.with("search.sampler_calls_per_expansion", 2);
    Planner planner(o);
    ExpansionCounter counter;
    planner.setObserver(&counter);
    Control control;
    control.pause();
    Result r;
    std::thread worker([&] { r = planner.solve(*p, control); });
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    EXPECT_EQ(counter.expansions(), 0);
    constexpr int kSteps = 5;
    for (int i = 0; i < kSteps; ++i) control.stepExpansion();
    EXPECT_TRUE(counter.waitFor(kSteps));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(counter.expansions(), kSteps);
    // One sampler step: exactly one more sampler call.
    const int calls = counter.calls();
    control.stepSamplerCall();
    EXPECT_TRUE(counter.waitFor(kSteps, calls + 1));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(counter.calls(), calls + 1);
    control.cancel();
    worker.join();
    EXPECT_EQ(r.status, PlanStatus::Cancelled);
}

TEST(Control, PauseAndResumeGiveTheSamePlan) {
    auto run = [](bool pauseFirst, std::vector<std::string>& lines) {
        auto p = regionProblem(4.0, 4.3, 2);
        EventLog log;
        PlannerOptions o;
        o.seed = 3;
        o.with("search.sampler_calls_per_expansion", 3);
        Planner planner(o);
        planner.setObserver(&log);
        Control control;
        if (pauseFirst) control.pause();
        Result r;
        std::thread worker([&] { r = planner.solve(*p, control); });
        if (pauseFirst) {
            for (int i = 0; i < 3; ++i) {
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
                control.stepSamplerCall();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            control.stepExpansion();
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            control.resume();
        }
        worker.join();
        lines = log.lines();
        return r;
    };
    std::vector<std::string> a, b;
    const Result ra = run(false, a);
    const Result rb = run(true, b);
    ASSERT_TRUE(ra.solved());
    ASSERT_TRUE(rb.solved());
    EXPECT_EQ(names(ra.plan), names(rb.plan));
    EXPECT_EQ(a, b);
}

TEST(Planner, GoalAlreadyTrueGivesEmptyPlan) {
    auto p = keyDoorProblem();
    p->setInitialState(State({2, 0, 0}));
    Control control;
    const Result r = Planner().solve(*p, control);
    ASSERT_TRUE(r.solved());
    EXPECT_TRUE(r.plan.empty());
}

TEST(Planner, InvalidProblemIsAnError) {
    auto p = keyDoorProblem();
    p->setInitialState(State({0, 0}));
    Control control;
    const Result r = Planner().solve(*p, control);
    EXPECT_EQ(r.status, PlanStatus::Error);
    EXPECT_NE(r.message.find("initial state"), std::string::npos);
}
