// A small hybrid pick-and-place domain in the shape of the tabletop one: continuous
// robot configuration and object pose, a held flag, test goals on the pose, samplers that read the
// current state (Pick from where the object is) and reject samples with reasons.
#include "planner/Planner.h"
#include "planner/events/EventLog.h"
#include "planner/model/PlanValidator.h"
#include "planner/model/Sampler.h"
#include "util/Random.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace hbf::planner;

namespace {

struct Ids {
    VarId q = kNoId, p = kNoId, held = kNoId;
    ValueId no = kNoId, yes = kNoId;
    TemplateId move = kNoId, pick = kNoId, place = kNoId;
};

std::string label(double v) {
    std::ostringstream o;
    o.precision(4);
    o << v;
    return o.str();
}

class PoseIn final : public TestConstraint {
  public:
    PoseIn(VarId p, double lo, double hi, const Problem& problem)
        : p_(p), lo_(lo), hi_(hi), vars_{p}, problem_(problem) {}
    bool holds(const State& s) const override {
        const double x = problem_.variable(p_).values.data(s[p_])[0];
        return x >= lo_ && x <= hi_;
    }
    const std::vector<VarId>& variables() const override { return vars_; }
    std::string type() const override { return "PoseIn"; }
    std::string key() const override { return label(lo_) + ":" + label(hi_); }
    std::string describe(const Problem&) const override {
        return "p in [" + label(lo_) + ", " + label(hi_) + "]";
    }
    double lo() const { return lo_; }
    double hi() const { return hi_; }

  private:
    VarId p_;
    double lo_, hi_;
    std::vector<VarId> vars_;
    const Problem& problem_;
};

// The configuration that reaches pose x (a stand-in for inverse kinematics).
std::vector<double> reach(double x) {
    return {x, 1.0};
}

// Place: samples poses in the region, rejects those the "robot cannot reach" (x > 8); each accepted
// pose gives place(p): pre held = yes, q = reach(p); eff p := pose, held := no.
class PlaceSampler final : public Sampler {
  public:
    PlaceSampler(Ids ids, double lo, double hi) : ids_(ids), lo_(lo), hi_(hi) {}
    std::string name() const override { return "place"; }
    SampleBatch next(SamplerContext& ctx) override {
        SampleBatch b;
        for (int i = 0; i < 3; ++i) {
            const double x = ctx.rng.uniform(lo_, hi_);
            if (x > 8.0) {
                b.stats.reject("no IK solution");
                continue;
            }
            b.stats.accept();
            Problem& P = ctx.problem;
            const ValueId pose = P.values(ids_.p).addSample({x}, "p" + label(x));
            const ValueId conf = P.values(ids_.q).addSample(reach(x), "q" + label(x));
            Action a;
            a.actionTemplate = ids_.place;
            a.name = "place(" + label(x) + ")";
            a.args = {pose};
            a.preconditions = {P.constraints().equality(ids_.held, ids_.yes),
                               P.constraints().equality(ids_.q, conf)};
            a.effects = {{ids_.p, pose}, {ids_.held, ids_.no}};
            b.actions.push_back(std::move(a));
        }
        return b;
    }

  private:
    Ids ids_;
    double lo_, hi_;
};

// Pick: from the object's pose in the current state (a "relevant existing value"), one action.
class PickSampler final : public Sampler {
  public:
    explicit PickSampler(Ids ids) : ids_(ids) {}
    std::string name() const override { return "pick"; }
    SampleBatch next(SamplerContext& ctx) override {
        SampleBatch b;
        Problem& P = ctx.problem;
        const ValueId pose = ctx.state[ids_.p];
        const double x = P.variable(ids_.p).values.data(pose)[0];
        const ValueId conf = P.values(ids_.q).addSample(reach(x), "q" + label(x));
        Action a;
        a.actionTemplate = ids_.pick;
        a.name = "pick(" + label(x) + ")";
        a.args = {pose};
        a.preconditions = {P.constraints().equality(ids_.held, ids_.no),
                           P.constraints().equality(ids_.p, pose),
                           P.constraints().equality(ids_.q, conf)};
        a.effects = {{ids_.held, ids_.yes}};
        b.actions.push_back(std::move(a));
        b.stats.accept();
        return b;  // not exhausted: another state may have the object elsewhere
    }

  private:
    Ids ids_;
};

// Move to a configuration: one action, from anywhere (motion planning always succeeds here).
class MoveSampler final : public Sampler {
  public:
    MoveSampler(Ids ids, ValueId target) : ids_(ids), target_(target) {}
    std::string name() const override { return "move"; }
    SampleBatch next(SamplerContext& ctx) override {
        SampleBatch b;
        Action a;
        a.actionTemplate = ids_.move;
        a.name = "move(" + ctx.problem.variable(ids_.q).values.label(target_) + ")";
        a.args = {target_};
        a.effects = {{ids_.q, target_}};
        b.actions.push_back(std::move(a));
        b.stats.accept();
        b.status = SampleStatus::Exhausted;
        return b;
    }

  private:
    Ids ids_;
    ValueId target_;
};

std::unique_ptr<Problem> pickPlace(std::vector<std::pair<double, double>> goalRegions) {
    auto P = std::make_unique<Problem>();
    Ids ids;
    ids.q = P->addVariable("q", VariableKind::Continuous);
    ids.p = P->addVariable("p", VariableKind::Continuous);
    ids.held = P->addVariable("held");
    ids.no = P->values(ids.held).addDiscrete("no");
    ids.yes = P->values(ids.held).addDiscrete("yes");
    ids.move = P->addTemplate({"Move", {"q"}, ""});
    ids.pick = P->addTemplate({"Pick", {"p"}, ""});
    ids.place = P->addTemplate({"Place", {"p"}, ""});
    const ValueId q0 = P->values(ids.q).addSample({0.0, 0.0}, "q0");
    const ValueId p0 = P->values(ids.p).addSample({1.0}, "p1");
    P->setInitialState(State({q0, p0, ids.no}));
    for (auto [lo, hi] : goalRegions)
        P->addGoal(P->constraints().intern(std::make_unique<PoseIn>(ids.p, lo, hi, *P)));
    P->samplers().add(
        "PoseIn",
        [ids](ConstraintId, const Constraint& c, const Problem&) -> std::unique_ptr<Sampler> {
            const auto& r = static_cast<const PoseIn&>(c);
            return std::make_unique<PlaceSampler>(ids, r.lo(), r.hi());
        });
    P->samplers().add(
        "equality",
        [ids](ConstraintId, const Constraint& c, const Problem&) -> std::unique_ptr<Sampler> {
            const auto& eq = static_cast<const EqualityConstraint&>(c);
            if (eq.var() == ids.q) return std::make_unique<MoveSampler>(ids, eq.value());
            if (eq.var() == ids.held && eq.value() == ids.yes)
                return std::make_unique<PickSampler>(ids);
            return nullptr;  // no sampler for p = value or held = no: only Place changes them
        });
    return P;
}

std::vector<std::string> templates(const Problem& P, const std::vector<Action>& plan) {
    std::vector<std::string> out;
    for (const Action& a : plan) out.push_back(P.actionTemplate(a.actionTemplate).name);
    return out;
}

}  // namespace

namespace {

// The sampled poses depend on the seed; the plans' shape must not: each test below holds on every
// seed of 1-10 (docs/decisions/0060-test-seeds.md).
constexpr std::uint64_t kSeeds = 10;

// Solves P with `seed` and `search` (other options default) in at most `expansions`, and checks a
// solved plan with the independent validator.
Result solveSeeded(Problem& P, std::uint64_t seed, std::int64_t expansions,
                   SearchKind search = SearchKind::GreedyBestFirst) {
    PlannerOptions o;
    o.search = search;
    o.seed = seed;
    Control control;
    control.setIterationLimit(expansions);
    Result r = Planner(o).solve(P, control);
    if (r.solved()) {
        EXPECT_TRUE(PlanValidator(P).validate(r.plan).valid) << "seed " << seed;
    }
    return r;
}

}  // namespace

TEST(HybridDomain, PickAndPlaceIntoARegion) {
    for (SearchKind search : {SearchKind::GreedyBestFirst, SearchKind::HillClimbing}) {
        for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
            auto P = pickPlace({{5.0, 6.0}});
            const Result r = solveSeeded(*P, seed, 100, search);
            ASSERT_TRUE(r.solved()) << "seed " << seed << ": " << r.message;
            EXPECT_EQ(templates(*P, r.plan),
                      (std::vector<std::string>{"Move", "Pick", "Move", "Place"}))
                << "seed " << seed;
        }
    }
}

TEST(HybridDomain, OneSampledPoseServesTwoOverlappingRegions) {
    // Poses sampled for [4, 6] that also lie in [5, 7] achieve both goals: the action is linked to
    // the second test when it joins the graph (reuse of samples).
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        auto P = pickPlace({{4.0, 6.0}, {5.0, 7.0}});
        const Result r = solveSeeded(*P, seed, 200);
        ASSERT_TRUE(r.solved()) << "seed " << seed << ": " << r.message;
        EXPECT_EQ(r.plan.size(), 4u) << "seed " << seed;
    }
}

TEST(HybridDomain, UnreachableRegionReportsTheRejectionReason) {
    auto P = pickPlace({{9.0, 10.0}});
    Control control;
    control.setIterationLimit(4);
    const Result r = Planner().solve(*P, control);
    EXPECT_EQ(r.status, PlanStatus::Timeout);
    ASSERT_EQ(r.diagnosis.unreachedGoals.size(), 1u);
    EXPECT_NE(r.diagnosis.summary.find("rejected: no IK solution"), std::string::npos)
        << r.diagnosis.summary;
}

TEST(HybridDomain, Deterministic) {
    auto run = [] {
        auto P = pickPlace({{5.0, 6.0}});
        EventLog log;
        Planner planner;
        planner.setObserver(&log);
        Control control;
        control.setIterationLimit(100);
        planner.solve(*P, control);
        return log.lines();
    };
    EXPECT_EQ(run(), run());
}
