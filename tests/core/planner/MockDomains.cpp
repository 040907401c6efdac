#include "MockDomains.h"

#include "planner/model/Control.h"
#include "planner/model/Sampler.h"
#include "util/Random.h"

#include <chrono>
#include <sstream>
#include <thread>

namespace hbf::planner::testing {
namespace {

// Yields, in one batch, every listed action that writes var: to the value v (Match::Value, the
// achievers of the equality constraint var = v), or to any other value (Match::OtherValue).
class ListSampler final : public Sampler {
  public:
    enum class Match { Value, OtherValue };
    ListSampler(std::shared_ptr<const std::vector<Action>> actions, VarId var, ValueId value,
                Match match = Match::Value)
        : actions_(std::move(actions)), var_(var), value_(value), match_(match) {}
    std::string name() const override { return match_ == Match::Value ? "list" : "other-value"; }
    SampleBatch next(SamplerContext&) override {
        SampleBatch b;
        b.status = SampleStatus::Exhausted;
        for (const Action& a : *actions_) {
            for (const Effect& e : a.effects) {
                if (e.var == var_ && (e.value == value_) == (match_ == Match::Value)) {
                    b.actions.push_back(a);
                    b.stats.accept();
                    break;
                }
            }
        }
        return b;
    }

  private:
    std::shared_ptr<const std::vector<Action>> actions_;
    VarId var_;
    ValueId value_;
    Match match_;
};

class InRegion final : public TestConstraint {
  public:
    InRegion(VarId x, double lo, double hi, const Problem& p)
        : x_(x), lo_(lo), hi_(hi), vars_{x}, problem_(p) {}
    bool holds(const State& s) const override {
        const auto& d = problem_.variable(x_).values.data(s[x_]);
        return !d.empty() && d[0] >= lo_ && d[0] <= hi_;
    }
    const std::vector<VarId>& variables() const override { return vars_; }
    std::string type() const override { return "InRegion"; }
    std::string key() const override {
        std::ostringstream o;
        o << x_ << ":" << lo_ << ":" << hi_;
        return o.str();
    }
    std::string describe(const Problem&) const override {
        std::ostringstream o;
        o << "x in [" << lo_ << ", " << hi_ << "]";
        return o.str();
    }
    double lo() const { return lo_; }
    double hi() const { return hi_; }

  private:
    VarId x_;
    double lo_, hi_;
    std::vector<VarId> vars_;
    const Problem& problem_;
};

class RegionSampler final : public Sampler {
  public:
    RegionSampler(VarId x, double lo, double hi, TemplateId t, int draws, int delay)
        : x_(x), lo_(lo), hi_(hi), t_(t), draws_(draws), delay_(delay) {}
    std::string name() const override { return "region"; }
    SampleBatch next(SamplerContext& ctx) override {
        SampleBatch b;
        for (int i = 0; i < draws_; ++i) {
            if (ctx.control.shouldStop()) break;
            if (delay_ > 0) std::this_thread::sleep_for(std::chrono::microseconds(delay_));
            const double v = ctx.rng.uniform(0.0, 10.0);
            if (v < lo_ || v > hi_) {
                b.stats.reject("outside region");
                continue;
            }
            b.stats.accept();
            std::ostringstream label;
            label << v;
            const ValueId id = ctx.problem.values(x_).addSample({v}, label.str());
            Action a;
            a.actionTemplate = t_;
            a.name = "move-to(" + label.str() + ")";
            a.args = {id};
            a.effects = {{x_, id}};
            b.actions.push_back(std::move(a));
        }
        return b;
    }

  private:
    VarId x_;
    double lo_, hi_;
    TemplateId t_;
    int draws_, delay_;
};

// a != v: holds when the variable's value is not v; achieved by any action that writes another
// value.
class NotEqual final : public TestConstraint {
  public:
    NotEqual(VarId var, ValueId value, std::string text)
        : var_(var), value_(value), vars_{var}, text_(std::move(text)) {}
    bool holds(const State& s) const override { return s[var_] != value_; }
    const std::vector<VarId>& variables() const override { return vars_; }
    std::string type() const override { return "NotEqual"; }
    std::string key() const override { return std::to_string(var_) + ":" + std::to_string(value_); }
    std::string describe(const Problem&) const override { return text_; }

  private:
    VarId var_;
    ValueId value_;
    std::vector<VarId> vars_;
    std::string text_;
};

// The ListSampler, and for robot = target also a move to target from a new, unreachable place on
// every call: never exhausted.
class WanderSampler final : public Sampler {
  public:
    WanderSampler(std::shared_ptr<const std::vector<Action>> actions, VarId var, ValueId value,
                  TemplateId move)
        : list_(std::move(actions), var, value), var_(var), value_(value), move_(move) {}
    std::string name() const override { return "wander"; }
    SampleBatch next(SamplerContext& ctx) override {
        SampleBatch b;
        if (first_) b = list_.next(ctx);
        first_ = false;
        b.status = SampleStatus::Produced;
        const std::string place = "far" + std::to_string(++count_);
        const ValueId from = ctx.problem.values(var_).addDiscrete(place);
        Action a;
        a.actionTemplate = move_;
        a.name = "move(" + place + ",r1)";
        a.args = {from, value_};
        a.preconditions = {ctx.problem.constraints().equality(var_, from)};
        a.effects = {{var_, value_}};
        b.actions.push_back(std::move(a));
        b.stats.accept();
        return b;
    }

  private:
    ListSampler list_;
    VarId var_;
    ValueId value_;
    TemplateId move_;
    bool first_ = true;
    int count_ = 0;
};

// Appends a ground action to a mock domain's list (its ListSamplers offer it).
void addAction(std::vector<Action>& list, TemplateId t, std::string name,
               std::vector<std::int64_t> args, std::vector<ConstraintId> pre,
               std::vector<Effect> eff) {
    Action x;
    x.actionTemplate = t;
    x.name = std::move(name);
    x.args = std::move(args);
    x.preconditions = std::move(pre);
    x.effects = std::move(eff);
    list.push_back(std::move(x));
}

// Every equality constraint gets a ListSampler over the domain's actions.
void offerByEquality(Problem& p, std::shared_ptr<const std::vector<Action>> list) {
    p.samplers().add(
        "equality",
        [list](ConstraintId, const Constraint& k, const Problem&) -> std::unique_ptr<Sampler> {
            const auto& eq = static_cast<const EqualityConstraint&>(k);
            return std::make_unique<ListSampler>(list, eq.var(), eq.value());
        });
}

}  // namespace

std::unique_ptr<Problem> twoGraspProblem() {
    auto p = std::make_unique<Problem>();
    p->name = "two-grasp";
    const VarId hand = p->addVariable("hand");
    const ValueId empty = p->values(hand).addDiscrete("empty");
    const ValueId holdsA = p->values(hand).addDiscrete("A");
    const VarId grasp = p->addVariable("grasp");
    const ValueId none = p->values(grasp).addDiscrete("none");
    const ValueId g0 = p->values(grasp).addDiscrete("g0");
    const ValueId g1 = p->values(grasp).addDiscrete("g1");
    const VarId a = p->addVariable("a");
    const ValueId table = p->values(a).addDiscrete("table");
    const ValueId held = p->values(a).addDiscrete("held");
    const ValueId goal = p->values(a).addDiscrete("goal");
    const TemplateId pick = p->addTemplate({"pick", {"g"}, ""});
    const TemplateId place = p->addTemplate({"place", {"g"}, ""});
    ConstraintRegistry& c = p->constraints();
    auto actions = std::make_shared<std::vector<Action>>();
    for (const auto& [g, name] : {std::pair{g0, "pick-g0"}, std::pair{g1, "pick-g1"}}) {
        addAction(*actions, pick, name, {g}, {c.equality(hand, empty), c.equality(a, table)},
                  {{hand, holdsA}, {grasp, g}, {a, held}});
    }
    addAction(*actions, place, "place-g1", {g1}, {c.equality(hand, holdsA), c.equality(grasp, g1)},
              {{hand, empty}, {grasp, none}, {a, goal}});
    p->setInitialState(State({empty, none, table}));
    p->addGoal(c.equality(a, goal));
    offerByEquality(*p, actions);
    return p;
}

std::unique_ptr<Problem> plateauProblem() {
    auto p = std::make_unique<Problem>();
    p->name = "plateau";
    const VarId robot = p->addVariable("robot");
    const ValueId r0 = p->values(robot).addDiscrete("r0");
    const ValueId r1 = p->values(robot).addDiscrete("r1");
    const VarId hand = p->addVariable("hand");
    const ValueId empty = p->values(hand).addDiscrete("empty");
    const ValueId holdsA = p->values(hand).addDiscrete("A");
    const VarId a = p->addVariable("a");
    const ValueId onB = p->values(a).addDiscrete("on-b");
    const ValueId held = p->values(a).addDiscrete("held");
    const ValueId away = p->values(a).addDiscrete("away");
    const VarId b = p->addVariable("b");
    const ValueId start = p->values(b).addDiscrete("start");
    const ValueId goal = p->values(b).addDiscrete("goal");
    const TemplateId move = p->addTemplate({"move", {"from", "to"}, ""});
    const TemplateId pick = p->addTemplate({"pick-a", {}, ""});
    const TemplateId place = p->addTemplate({"place-a", {}, ""});
    const TemplateId push = p->addTemplate({"push-b", {}, ""});
    ConstraintRegistry& c = p->constraints();
    const ConstraintId aOffB = c.intern(std::make_unique<NotEqual>(a, onB, "a off b"));
    auto actions = std::make_shared<std::vector<Action>>();
    addAction(*actions, move, "move(r0,r1)", {r0, r1}, {c.equality(robot, r0)}, {{robot, r1}});
    addAction(*actions, move, "move(r1,r0)", {r1, r0}, {c.equality(robot, r1)}, {{robot, r0}});
    addAction(*actions, pick, "pick-a", {},
              {c.equality(robot, r0), c.equality(hand, empty), c.equality(a, onB)},
              {{hand, holdsA}, {a, held}});
    addAction(*actions, place, "place-a", {}, {c.equality(robot, r1), c.equality(hand, holdsA)},
              {{hand, empty}, {a, away}});
    addAction(*actions, push, "push-b", {}, {c.equality(hand, empty), aOffB}, {{b, goal}});
    p->setInitialState(State({r0, empty, onB, start}));
    p->addGoal(c.equality(b, goal));
    std::shared_ptr<const std::vector<Action>> list = actions;
    p->samplers().add("equality",
                      [list, robot, r1, move](ConstraintId, const Constraint& k,
                                              const Problem&) -> std::unique_ptr<Sampler> {
                          const auto& eq = static_cast<const EqualityConstraint&>(k);
                          if (eq.var() == robot && eq.value() == r1)
                              return std::make_unique<WanderSampler>(list, eq.var(), eq.value(),
                                                                     move);
                          return std::make_unique<ListSampler>(list, eq.var(), eq.value());
                      });
    p->samplers().add("NotEqual",
                      [list, a, onB](ConstraintId, const Constraint&,
                                     const Problem&) -> std::unique_ptr<Sampler> {
                          return std::make_unique<ListSampler>(list, a, onB,
                                                               ListSampler::Match::OtherValue);
                      });
    return p;
}

std::unique_ptr<Problem> keyDoorProblem(bool returnHome, bool withKey, bool withEstimate) {
    auto p = std::make_unique<Problem>();
    p->name = "key-door";
    const VarId robot = p->addVariable("robot");
    const ValueId r0 = p->values(robot).addDiscrete("r0");
    const ValueId r1 = p->values(robot).addDiscrete("r1");
    const ValueId r2 = p->values(robot).addDiscrete("r2");
    const VarId key = p->addVariable("key");
    const ValueId atR1 = p->values(key).addDiscrete("at-r1");
    const ValueId held = p->values(key).addDiscrete("held");
    const VarId door = p->addVariable("door");
    const ValueId locked = p->values(door).addDiscrete("locked");
    const ValueId open = p->values(door).addDiscrete("open");
    const TemplateId move = p->addTemplate({"move", {"from", "to"}, ""});
    const TemplateId pick = p->addTemplate({"pick-key", {}, ""});
    const TemplateId unlock = p->addTemplate({"unlock", {}, ""});
    ConstraintRegistry& c = p->constraints();
    auto actions = std::make_shared<std::vector<Action>>();
    addAction(*actions, move, "move(r0,r1)", {0, 1}, {c.equality(robot, r0)}, {{robot, r1}});
    addAction(*actions, move, "move(r1,r0)", {1, 0}, {c.equality(robot, r1)}, {{robot, r0}});
    addAction(*actions, move, "move(r1,r2)", {1, 2},
              {c.equality(robot, r1), c.equality(door, open)}, {{robot, r2}});
    if (withKey)
        addAction(*actions, pick, "pick-key", {}, {c.equality(robot, r1), c.equality(key, atR1)},
                  {{key, held}});
    addAction(*actions, unlock, "unlock", {}, {c.equality(robot, r1), c.equality(key, held)},
              {{door, open}});
    if (withEstimate) {
        addAction(*actions, move, "move(r0,r2) [estimate]", {0, 2}, {c.equality(robot, r0)},
                  {{robot, r2}});
        actions->back().estimate = true;
    }
    p->setInitialState(State({r0, atR1, locked}));
    if (returnHome) {
        p->addGoal(c.equality(robot, r0));
        p->addGoal(c.equality(door, open));
    } else {
        p->addGoal(c.equality(robot, r2));
    }
    offerByEquality(*p, actions);
    return p;
}

std::unique_ptr<Problem> regionProblem(double lo, double hi, int drawsPerCall, int delayMicros) {
    auto p = std::make_unique<Problem>();
    p->name = "region";
    const VarId x = p->addVariable("x", VariableKind::Continuous);
    const ValueId x0 = p->values(x).addSample({0.0}, "0");
    const TemplateId t = p->addTemplate({"move-to", {"x"}, ""});
    p->setInitialState(State({x0}));
    p->addGoal(p->constraints().intern(std::make_unique<InRegion>(x, lo, hi, *p)));
    p->samplers().add(
        "InRegion",
        [=](ConstraintId, const Constraint& k, const Problem&) -> std::unique_ptr<Sampler> {
            const auto& r = static_cast<const InRegion&>(k);
            return std::make_unique<RegionSampler>(x, r.lo(), r.hi(), t, drawsPerCall, delayMicros);
        });
    return p;
}

}  // namespace hbf::planner::testing
