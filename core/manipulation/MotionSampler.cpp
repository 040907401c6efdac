#include "manipulation/MotionSampler.h"

#include "manipulation/DomainSampler.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/MotionStrategies.h"
#include "manipulation/PathChecks.h"
#include "manipulation/PickConfiguration.h"
#include "planner/model/Control.h"

#include <deque>

namespace hbf::manipulation {

using planner::Action;
using planner::ConstraintId;
using planner::kNoId;
using planner::SampleBatch;
using planner::SamplerContext;
using planner::ValueId;

namespace {

// Whether every object but the one the motion moves is clear of its sweeps in s (one held in s
// counts as clear: the motion's condition on it asks for it to be put down out of the way, which
// a new motion would ask too).
bool motionFreeIn(const ManipulationDomain& d, int motion, const planner::State& s) {
    const int moved = d.motion(motion).moved;
    const int held = d.heldObject(s);
    for (int o = 0; o < d.world().objectCount(); ++o) {
        if (o == moved || o == held) continue;
        if (!d.poseClearOf(motion, o, s[d.layout().pose[static_cast<size_t>(o)]])) return false;
    }
    return true;
}

// Move or MoveHolding from `from` to `to` in hand context `tag` along `motion`. An estimate
// stands for a motion in a context the state is not in (docs/algorithm.md, choice 17): it starts
// where the context begins, at `from` (the configuration that picks the held object) or, with
// from = kNoId, anywhere (no configuration precondition); it needs the hand context's conditions
// and HandNotIn(tag) -- where the state is in the context, the real motion from its configuration
// counts instead. Relaxed graph only (Action::estimate).
Action makeMotionAction(ManipulationDomain& d, ValueId from, ValueId to, const ConfigTag& tag,
                        int motion, bool estimate = false) {
    const ManipulationLayout& l = d.layout();
    const ManipulationWorld& w = d.world();
    const MotionRecord& m = d.motion(motion);
    Action a;
    a.estimate = estimate;
    auto payload = std::make_shared<ManipulationPayload>();
    payload->path = m.path;
    payload->held = m.held;
    const auto& qt = d.problem().variable(l.config).values;
    const std::string fromLabel = from == kNoId ? "*" : qt.label(from);
    if (from != kNoId) a.preconditions.push_back(d.atConfig(from));
    if (tag.held < 0) {
        a.actionTemplate = l.move;
        a.name = callName("Move", {fromLabel, qt.label(to)});
        a.args = {from, to, motion};
        a.preconditions.push_back(d.handEmpty());
        payload->kind = ManipulationActionKind::Move;
    } else {
        a.actionTemplate = l.moveHolding;
        a.name = callName("MoveHolding", {fromLabel, qt.label(to), w.object(tag.held).id,
                                          d.problem().variable(l.grasp).values.label(tag.grasp)});
        a.args = {from, to, tag.held, tag.grasp, motion};
        a.preconditions.push_back(d.holding(tag.held));
        a.preconditions.push_back(d.graspIs(tag.grasp));
        payload->kind = ManipulationActionKind::MoveHolding;
        payload->object = tag.held;
    }
    if (estimate) {
        a.name += " [estimate]";
        a.preconditions.push_back(d.handNotIn(tag.held, tag.grasp));
    }
    for (ConstraintId c : d.clearance(motion)) a.preconditions.push_back(c);
    a.effects = {{l.config, to}};
    a.payload = std::move(payload);
    return a;
}
// q = v: Move (hand empty) or MoveHolding from the state's configuration to v, in every hand
// context v was sampled for (the home configuration: the state's own context).
class MotionSampler final : public DomainSampler {
  public:
    MotionSampler(std::shared_ptr<ManipulationDomain> domain, ValueId target)
        : DomainSampler(std::move(domain)), target_(target) {}
    std::string name() const override { return "motion"; }

    SampleBatch draw(SamplerContext& ctx) override {
        SampleBatch batch;
        if (!freshCall(ctx)) return batch;
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const ValueId from = ctx.state[l.config];
        if (from == target_) return batch;
        std::vector<ConfigTag> tags = dom.tagsOf(target_);
        // The initial and home configurations serve any hand context: the state's own. Every
        // other configuration was sampled for its tags' contexts only (a Pick's for the empty
        // hand): carrying another object there leads nowhere, and such motions, through the
        // relaxation's never-deleted facts, made sampled configurations hubs the search stalled on.
        if (tags.empty() || target_ == l.homeConfig ||
            target_ == dom.problem().initialState()[l.config]) {
            const int held = dom.heldObject(ctx.state);
            tags = {ConfigTag{held, held >= 0 ? ctx.state[l.grasp] : kNoId}};
        }
        const int heldNow = dom.heldObject(ctx.state);
        const ConfigTag own{heldNow, heldNow >= 0 ? ctx.state[l.grasp] : kNoId};
        for (const ConfigTag& tag : tags) {
            if (ctx.control.shouldStop()) break;
            if (!(tag == own)) {
                // Another hand context than the state's: the motion cannot start here, it only
                // informs the heuristic. An estimate stands for it (docs/algorithm.md, choice 17).
                const Action* e = estimate(ctx, tag);
                if (!e) continue;
                batch.stats.accept();
                batch.actions.push_back(*e);
                continue;
            }
            // Reuse a motion already found when it is clear of the objects in this state.
            const auto& known = dom.motionsBetween(from, target_, tag);
            int chosen = -1;
            for (int m : known) {
                if (motionFreeIn(dom, m, ctx.state)) {
                    chosen = m;
                    break;
                }
            }
            if (chosen < 0 && static_cast<int>(known.size()) < w().params().motionsPerPair) {
                std::optional<collision::Attachment> held;
                if (tag.held >= 0) held = dom.grasp(tag.grasp).attachment();
                // Holding v's object with v's grasp at the state's configuration may put the
                // object inside a fixture (the configuration was sampled for another hand
                // context): no motion can start there, so none is searched.
                if (w().collision().robotCollidesWithFixtures(dom.config(from), held)) {
                    batch.stats.reject("no motion found (start in collision)");
                    continue;
                }
                std::string why;
                chosen = findMotion(dom, ctx, dom.config(from), dom.config(target_), held, why);
                if (chosen < 0) {
                    batch.stats.reject(why);
                    continue;
                }
                dom.rememberMotion(from, target_, tag, chosen);
            } else if (chosen < 0) {
                chosen = known.back();
            }
            batch.stats.accept();
            batch.actions.push_back(makeMotionAction(dom, from, target_, tag, chosen));
        }
        return batch;
    }

  private:
    // The estimate of the motion into target_ in hand context `tag`. It ends with the target's
    // retreat path (raised, backed out, the target), whose sweep the objects around the target
    // must keep clear of (the target alone when it has none). Where the state does not hold the
    // context's object, the context begins with the Pick of the object where it stands: the
    // estimate starts at that Pick's configuration and begins with its retreat, carrying the
    // object, a sweep the other objects must keep clear of too (an object set down out of the way
    // of the hand coming in may stand in the way of the held object going out, and could not be
    // moved once the other is in the hand). Elsewhere (the object held with another grasp, or no
    // Pick where it stands: the regrasp) it starts anywhere. One per context and start, built
    // once and offered to every state; null when cancelled.
    const Action* estimate(SamplerContext& ctx, const ConfigTag& tag) {
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        ValueId source = kNoId;
        if (tag.held >= 0 && w().articulated()) {
            const ValueId pv = ctx.state[l.pose[static_cast<size_t>(tag.held)]];
            if (const auto p = dom.pose(tag.held, pv))
                source = pickConfiguration(dom, ctx, tag.held, *p, pv, tag.grasp, nullptr);
            if (ctx.control.shouldStop()) return nullptr;
        }
        for (const auto& e : estimates_)
            if (e.tag == tag && e.source == source) return &e.action;
        const Eigen::VectorXd q = dom.config(target_);
        MotionRecord rec;
        rec.held = tag.held >= 0 ? std::optional(dom.grasp(tag.grasp).attachment()) : std::nullopt;
        rec.moved = tag.held;
        std::vector<Eigen::VectorXd> into{q};
        if (w().canGrasp()) {
            const auto& r = dom.retreat(q, ctx.control);
            if (ctx.control.shouldStop()) return nullptr;
            if (!r.empty()) into = {r[1], r[0], q};
        }
        if (source != kNoId) {
            const Eigen::VectorXd qs = dom.config(source);
            const auto& r = dom.retreat(qs, ctx.control);  // not empty: pickConfiguration
            if (ctx.control.shouldStop()) return nullptr;
            std::vector<Eigen::VectorXd> exit{qs};
            exit.insert(exit.end(), r.begin(), r.end());
            rec.sweeps.push_back(sweepOf(dom, exit, rec.held));
            rec.path = std::move(exit);
        }
        rec.sweeps.push_back(sweepOf(dom, into, rec.held));
        rec.path.insert(rec.path.end(), into.begin(), into.end());
        const int m = dom.addMotion(std::move(rec), ctx.state);
        estimates_.push_back({tag, source, makeMotionAction(dom, source, target_, tag, m, true)});
        return &estimates_.back().action;
    }

    ValueId target_;
    struct Estimate {
        ConfigTag tag;
        ValueId source;  // where it starts (a Pick's configuration), kNoId: anywhere
        Action action;
    };
    std::deque<Estimate> estimates_;  // stable addresses
};

}  // namespace

std::unique_ptr<planner::Sampler> makeMotionSampler(std::shared_ptr<ManipulationDomain> domain,
                                                    ValueId target) {
    return std::make_unique<MotionSampler>(std::move(domain), target);
}

}  // namespace hbf::manipulation
