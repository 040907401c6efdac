#include "manipulation/PickSampler.h"

#include "manipulation/DomainSampler.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/PathChecks.h"
#include "manipulation/PickConfiguration.h"
#include "manipulation/PlacementGenerator.h"
#include "planner/model/Control.h"
#include "util/Random.h"

#include <map>
#include <numbers>

namespace hbf::manipulation {

using planner::Action;
using planner::ConstraintId;
using planner::kNoId;
using planner::SampleBatch;
using planner::SamplerContext;
using planner::ValueId;

namespace {

class PickSampler final : public DomainSampler {
  public:
    PickSampler(std::shared_ptr<ManipulationDomain> domain, int object, ValueId grasp)
        : DomainSampler(std::move(domain)), object_(object), grasp_(grasp) {}
    std::string name() const override { return "pick"; }

    SampleBatch draw(SamplerContext& ctx) override {
        SampleBatch batch;
        if (!freshCall(ctx)) return batch;
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const ValueId pv = ctx.state[l.pose[static_cast<size_t>(object_)]];
        const auto p = dom.pose(object_, pv);
        if (!p) return batch;  // already in the hand
        std::vector<ValueId> grasps =
            grasp_ != kNoId ? std::vector<ValueId>{grasp_} : dom.graspsOf(object_);
        bool pickedHere = false;
        for (ValueId g : grasps) {
            if (ctx.control.shouldStop()) break;
            if (const Action* a = pickAt(ctx, *p, pv, g, batch.stats)) {
                batch.actions.push_back(*a);
                pickedHere = true;
                // The same joint values as a Place configuration of o with g (the one that put o
                // here): pick from there too, without a Move between two values of one
                // configuration (docs/manipulation.md, "Configuration values").
                std::vector<double> twin = dom.problem().variable(l.config).values.data(a->args[0]);
                twin.push_back(static_cast<double>(object_));
                twin.push_back(static_cast<double>(g));
                const ValueId tq = dom.problem().variable(l.config).values.findSample(twin);
                if (tq != kNoId) {
                    Action t = *a;
                    t.args[0] = tq;
                    t.preconditions[0] = dom.atConfig(tq);
                    t.name = callName("Pick", {dom.problem().variable(l.config).values.label(tq),
                                               w().object(object_).id,
                                               dom.problem().variable(l.grasp).values.label(g)});
                    batch.actions.push_back(std::move(t));
                }
            }
        }
        // A grasp that does not work where the object stands may work elsewhere: offer picks from
        // other poses (known ones first, then new ones near the object). Their p_o = p'
        // precondition asks for a Place with another grasp first: the regrasp (the paper's P3).
        if (grasp_ != kNoId && !pickedHere) regraspPoses(ctx, *p, pv, batch);
        return batch;
    }

  private:
    const Action* pickAt(SamplerContext& ctx, const geometry::Pose& p, ValueId pv, ValueId g,
                         planner::SamplerStats& stats) {
        const auto key = std::make_pair(pv, g);
        auto it = done_.find(key);
        if (it == done_.end()) it = done_.emplace(key, makePick(ctx, p, pv, g, stats)).first;
        return it->second ? &*it->second : nullptr;
    }

    void regraspPoses(SamplerContext& ctx, const geometry::Pose& here, ValueId hereValue,
                      SampleBatch& batch) {
        ManipulationDomain& dom = d();
        const ManipulationWorld& wo = w();
        const planner::ValueTable& t =
            dom.problem().variable(dom.layout().pose[static_cast<size_t>(object_)]).values;
        int offered = 0;
        for (ValueId v = 0;
             v < t.size() && offered < wo.params().regraspKnownPoses && !ctx.control.shouldStop();
             ++v) {
            if (v == hereValue || t.data(v).empty() || done_.count({v, grasp_})) continue;
            ++offered;
            if (const Action* a = pickAt(ctx, *dom.pose(object_, v), v, grasp_, batch.stats))
                batch.actions.push_back(*a);
        }
        const int support = wo.supportUnder(object_, here);
        if (support < 0) return;
        const Eigen::AlignedBox3d box = wo.fixtureTopBox(support);
        const double r = wo.params().relocationRadius;
        const Eigen::Vector2d c = here.translation().head<2>();
        const Eigen::Vector2d lo = (c.array() - r).max(box.min().head<2>().array());
        const Eigen::Vector2d hi = (c.array() + r).min(box.max().head<2>().array());
        int accepted = 0;
        for (int k = 0; k < wo.params().triesPerSample && accepted < wo.params().samplesPerBatch;
             ++k) {
            if (ctx.control.shouldStop()) break;
            const geometry::Pose p =
                geometry::makePose(ctx.rng.uniform(lo.x(), hi.x()), ctx.rng.uniform(lo.y(), hi.y()),
                                   box.max().z() + wo.restingOffset(object_),
                                   ctx.rng.uniform(-std::numbers::pi, std::numbers::pi));
            if (tooCloseToTheBase(wo, p)) {
                batch.stats.reject("too close to the robot's base");
                continue;
            }
            const auto hits = wo.collision().objectContacts(object_, p, {}, true);
            if (!hits.empty()) {
                batch.stats.reject("in collision with " + wo.collision().bodyName(hits.front()));
                continue;
            }
            // The pose must also take the object from a grasp that works where it stands now
            // (the intersection of the two grasps' manifolds), or the regrasp leads nowhere.
            bool reachable = false;
            for (ValueId g : dom.graspsOf(object_)) {
                if (g == grasp_ || !pickAt(ctx, here, hereValue, g, batch.stats)) continue;
                const auto q = dom.solveIk(p * dom.grasp(g).toolInObject, ctx.rng, ctx.control);
                if (q && !wo.collision().robotCollidesWithFixtures(*q, dom.grasp(g).attachment())) {
                    reachable = true;
                    break;
                }
            }
            if (!reachable) {
                batch.stats.reject("no grasp to put it there");
                continue;
            }
            const ValueId v = dom.addPose(object_, p);
            if (const Action* a = pickAt(ctx, p, v, grasp_, batch.stats)) {
                batch.actions.push_back(*a);
                ++accepted;
            }
        }
    }

  private:
    std::optional<Action> makePick(SamplerContext& ctx, const geometry::Pose& p, ValueId pv,
                                   ValueId g, planner::SamplerStats& stats) {
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const GraspInfo& gi = dom.grasp(g);
        std::string why;
        const ValueId qv = pickConfiguration(dom, ctx, object_, p, pv, g, &why);
        if (qv == kNoId) {
            stats.reject(why);
            return std::nullopt;
        }
        stats.accept();
        const Eigen::VectorXd q = dom.config(qv);
        Action a;
        a.actionTemplate = l.pick;
        a.name = callName(
            "Pick", {dom.problem().variable(l.config).values.label(qv), w().object(object_).id,
                     dom.problem().variable(l.grasp).values.label(g)});
        a.args = {qv, object_, g, pv};
        a.preconditions = {dom.atConfig(qv), dom.handEmpty(), dom.poseIs(object_, pv)};
        // Nothing may rest on the object when it is lifted: the volume of the object raised a
        // little (manip.pick.lift_check) is a one-sample sweep, and every other object must be
        // CollisionFree of it (an object stacked on top intersects it and has to be moved first, as
        // in the paper's P4).
        if (w().objectCount() > 1) {
            const geometry::Pose tool = w().toolPose(q);
            geometry::Pose up = geometry::Pose::Identity();
            up.translation().z() = w().params().pickLiftCheck;
            const collision::Attachment lifted{object_,
                                               tool.inverse() * up * tool * gi.attachment().grasp};
            MotionRecord lift;
            lift.path = {q};
            lift.held = lifted;
            lift.moved = object_;
            lift.sweeps.push_back(
                std::make_shared<const LazySweep>(dom.worldPtr(), std::vector<Eigen::VectorXd>{q},
                                                  std::optional<collision::Attachment>(lifted)));
            const int m = dom.addMotion(std::move(lift), ctx.state);
            for (ConstraintId c : dom.clearance(m)) a.preconditions.push_back(c);
        }
        a.effects = {
            {l.holding, l.holdingObject[static_cast<size_t>(object_)]},
            {l.grasp, g},
            {l.pose[static_cast<size_t>(object_)], l.poseHeld[static_cast<size_t>(object_)]}};
        auto payload = std::make_shared<ManipulationPayload>();
        payload->kind = ManipulationActionKind::Pick;
        payload->path = {q};
        payload->held = gi.attachment();
        payload->object = object_;
        payload->objectBefore = p;
        a.payload = std::move(payload);
        return a;
    }

    int object_;
    ValueId grasp_;
    std::map<std::pair<ValueId, ValueId>, std::optional<Action>> done_;
};

}  // namespace

std::unique_ptr<planner::Sampler> makePickSampler(std::shared_ptr<ManipulationDomain> domain,
                                                  int object, ValueId grasp) {
    return std::make_unique<PickSampler>(std::move(domain), object, grasp);
}

}  // namespace hbf::manipulation
