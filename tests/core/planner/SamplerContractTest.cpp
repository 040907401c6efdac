// The planner–sampler contract (planner/model/Sampler.h): the backward search honours what a
// sampler says of a call (produced / idle / exhausted) and of its schedule (every call / once per
// growth), and owns the per-state slot the samplers' context gives access to.
#include "planner/Planner.h"
#include "planner/backward/BackwardSearch.h"
#include "planner/model/Control.h"
#include "planner/model/Problem.h"
#include "planner/model/SearchParams.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>

using namespace hbf;
using namespace hbf::planner;

namespace {

// A sampler whose every call is decided by a function; it counts its calls.
class ScriptedSampler final : public Sampler {
  public:
    using Script = std::function<SampleBatch(SamplerContext&, int call)>;
    ScriptedSampler(Script script, SamplerSchedule schedule, std::shared_ptr<int> calls)
        : script_(std::move(script)), schedule_(schedule), calls_(std::move(calls)) {}
    std::string name() const override { return "scripted"; }
    SamplerSchedule schedule() const override { return schedule_; }
    SampleBatch next(SamplerContext& ctx) override { return script_(ctx, ++*calls_); }

  private:
    Script script_;
    SamplerSchedule schedule_;
    std::shared_ptr<int> calls_;
};

// A call that tried one candidate and rejected it: work, but nothing for the graph.
SampleBatch rejectedOne(SamplerContext&, int) {
    SampleBatch b;
    b.stats.reject("no luck");
    return b;
}

SampleBatch idle(SamplerContext&, int) {
    SampleBatch b;
    b.status = SampleStatus::Idle;
    return b;
}

// x in {a, b}, initially a, goal x = b; the samplers of x = b are the given ones (in order), and
// they never achieve it, so every growth runs until its budget or its queue says stop.
struct Fixture {
    std::unique_ptr<Problem> problem = std::make_unique<Problem>();
    std::vector<std::shared_ptr<int>> calls;
    SearchParams params;
    Control control;

    explicit Fixture(std::vector<std::pair<ScriptedSampler::Script, SamplerSchedule>> samplers,
                     std::int64_t budget = 5) {
        Problem& p = *problem;
        const VarId x = p.addVariable("x");
        const ValueId a = p.values(x).addDiscrete("a");
        const ValueId b = p.values(x).addDiscrete("b");
        p.setInitialState(State({a}));
        p.addGoal(p.constraints().equality(x, b));
        for (auto& [script, schedule] : samplers) {
            auto n = std::make_shared<int>(0);
            calls.push_back(n);
            p.samplers().add(
                "equality", [script, schedule, n](ConstraintId, const Constraint&, const Problem&) {
                    return std::make_unique<ScriptedSampler>(script, schedule, n);
                });
        }
        PlannerOptions o;
        o.with("search.sampler_calls_per_expansion", static_cast<double>(budget));
        params = SearchParams::read(o.resolve(p.preset()));
        control.start();
    }
    BackwardSearch search() { return BackwardSearch(*problem, params, 1, control, nullptr); }
};

TEST(SamplerContract, AnIdleCallIsNotCountedAgainstTheBudgetAndWaitsForTheNextGrowth) {
    Fixture f({{idle, SamplerSchedule::EveryCall}, {rejectedOne, SamplerSchedule::EveryCall}}, 5);
    BackwardSearch bw = f.search();
    const State& s = f.problem->initialState();
    for (int growth = 1; growth <= 3; ++growth) {
        const GrowthResult r = bw.grow(s, 0, 1);
        EXPECT_EQ(r.workingCalls, 5) << "growth " << growth;
        EXPECT_EQ(r.samplerCalls, 6) << "growth " << growth;  // the idle call, once
        EXPECT_FALSE(r.exhausted);
        EXPECT_FALSE(r.goalReachable);
        EXPECT_EQ(*f.calls[0], growth);  // once per growth: idle drops it for the growth
        EXPECT_EQ(*f.calls[1], 5 * growth);
    }
}

TEST(SamplerContract, AnExhaustedSamplerIsNeverCalledAgain) {
    const auto exhausted = [](SamplerContext&, int) {
        SampleBatch b;
        b.status = SampleStatus::Exhausted;
        b.stats.reject("nothing there");
        return b;
    };
    Fixture f({{exhausted, SamplerSchedule::EveryCall}});
    BackwardSearch bw = f.search();
    for (int growth = 1; growth <= 4; ++growth) {
        const GrowthResult r = bw.grow(f.problem->initialState(), 0, growth);
        // Only the first growth calls it; after that the queue is empty: the cone is exhausted.
        EXPECT_TRUE(r.exhausted) << "growth " << growth;
        EXPECT_EQ(r.samplerCalls, growth == 1 ? 1 : 0);
    }
    EXPECT_EQ(*f.calls[0], 1);
    EXPECT_TRUE(bw.samplers().front().exhausted);
}

TEST(SamplerContract, AOncePerGrowthSamplerIsCalledOncePerGrowth) {
    Fixture f(
        {{rejectedOne, SamplerSchedule::OncePerGrowth}, {rejectedOne, SamplerSchedule::EveryCall}},
        7);
    BackwardSearch bw = f.search();
    for (int growth = 1; growth <= 5; ++growth) {
        // Several states and generations: the schedule is per growth, whatever the state.
        const GrowthResult r = bw.grow(f.problem->initialState(), growth % 2, 1 + growth % 3);
        EXPECT_FALSE(r.exhausted) << "a live sampler waits for the next growth";
        EXPECT_EQ(*f.calls[0], growth);
        EXPECT_EQ(r.workingCalls, r.samplerCalls);  // both produce: every call counts
    }
    // Alone, it still gets exactly one call a growth, and the growth is not exhausted.
    Fixture alone({{rejectedOne, SamplerSchedule::OncePerGrowth}}, 0);
    BackwardSearch bw2 = alone.search();
    for (int growth = 1; growth <= 3; ++growth) {
        const GrowthResult r = bw2.grow(alone.problem->initialState(), 0, 1);
        EXPECT_EQ(r.samplerCalls, 1);
        EXPECT_FALSE(r.exhausted);
    }
    EXPECT_EQ(*alone.calls[0], 3);
}

TEST(SamplerContract, TheSearchOwnsOneSlotPerStateForTheSamplers) {
    // Counts, in the state's slot, how often the state's samplers were called.
    const auto note = [](SamplerContext& ctx, int) {
        ++ctx.stateData<int>();
        SampleBatch b;
        b.stats.reject(std::to_string(ctx.stateData<int>()));
        EXPECT_TRUE(ctx.scheduled);
        EXPECT_NE(ctx.slot, nullptr);
        return b;
    };
    Fixture f({{note, SamplerSchedule::OncePerGrowth}});
    BackwardSearch bw = f.search();
    const State& s = f.problem->initialState();
    bw.grow(s, 0, 1);
    bw.grow(s, 0, 2);
    bw.grow(s, 3, 1);
    bw.grow(s, 0, 3);
    const SamplerStats& total = bw.samplers().front().total;
    // State 0 saw 1, 2, 3 in its slot; state 3 started its own at 1.
    ASSERT_EQ(total.rejected.size(), 3u);
    EXPECT_EQ(total.rejected[0], (std::pair<std::string, std::int64_t>{"1", 2}));
    EXPECT_EQ(total.rejected[1].first, "2");
    EXPECT_EQ(total.rejected[2].first, "3");
}

TEST(SamplerContract, OutsideASearchTheContextHasItsOwnSlot) {
    Problem p;
    const State s;
    Rng rng(1);
    Control control;
    SamplerContext ctx{p, s, 0, rng, control};
    EXPECT_FALSE(ctx.scheduled);
    EXPECT_EQ(ctx.slot, nullptr);
    ctx.stateData<int>() = 4;
    EXPECT_EQ(ctx.stateData<int>(), 4);
    EXPECT_THROW(ctx.stateData<double>(), std::logic_error);
}

TEST(SamplerContract, AnIdleBatchWithActionsIsAnError) {
    const auto liar = [](SamplerContext& ctx, int) {
        SampleBatch b;
        b.status = SampleStatus::Idle;
        b.actions.push_back(Action{});
        return b;
    };
    Fixture f({{liar, SamplerSchedule::EveryCall}});
    const Result r = Planner().solve(*f.problem, f.control);
    EXPECT_EQ(r.status, PlanStatus::Error);
    EXPECT_NE(r.message.find("idle"), std::string::npos) << r.message;
}

}  // namespace
