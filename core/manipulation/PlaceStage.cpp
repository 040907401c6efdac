#include "manipulation/PlaceStage.h"

#include "manipulation/ManipulationDomain.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/PathChecks.h"
#include "manipulation/PickConfiguration.h"
#include "planner/model/Sampler.h"

namespace hbf::manipulation {

using planner::Action;
using planner::SampleBatch;
using planner::SamplerContext;
using planner::ValueId;
using Target = RelocationTarget;

bool placeAt(ManipulationDomain& dom, SamplerContext& ctx, int object, const Target& target,
             const geometry::Pose& p, ValueId v, ValueId g, ValueId baseValue, SampleBatch& batch) {
    const ManipulationLayout& l = dom.layout();
    const GraspInfo& gi = dom.grasp(g);
    // Fewer IK restarts for a drawn placement: another draw replaces one that fails, and such
    // failures, each costing every restart, can be most of a crowded scene's IK. An exact pose
    // (a regrasp's, a pick's elsewhere) has no replacement: all of them.
    const int attempts =
        target.kind == Target::Kind::ExactPose ? 0 : dom.world().params().ikPlaceRestarts;
    const auto q = dom.solveIk(p * gi.toolInObject, ctx.rng, ctx.control, attempts);
    if (!q) {
        batch.stats.reject("no IK solution");
        return false;
    }
    const collision::Attachment att = gi.attachment();
    if (dom.world().collision().robotCollidesWithFixtures(*q, att)) {
        batch.stats.reject("in collision with " + blockerAt(dom.world(), *q, att, {}));
        return false;
    }
    if (!handCanLeave(dom, *q, object, p, att, ctx.control)) {
        batch.stats.reject("no retreat from the grasp");
        return false;
    }
    batch.stats.accept();
    const ValueId qv = dom.addConfig(*q, ConfigTag{object, g});
    const bool stack = target.kind == Target::Kind::OnObject;
    Action a;
    a.actionTemplate = stack ? l.stack : l.place;
    const auto& qt = dom.problem().variable(l.config).values;
    const auto& gt = dom.problem().variable(l.grasp).values;
    a.name = stack ? callName("Stack", {qt.label(qv), dom.world().object(object).id, gt.label(g),
                                        dom.world().object(target.base).id})
                   : callName("Place", {qt.label(qv), dom.world().object(object).id, gt.label(g)});
    a.args = {qv, object, g, v};
    a.preconditions = {dom.atConfig(qv), dom.holding(object), dom.graspIs(g)};
    if (stack) {
        a.args.push_back(target.base);
        a.preconditions.push_back(dom.poseIs(target.base, baseValue));
    }
    a.effects = {{l.holding, l.holdingNone},
                 {l.grasp, l.graspNone},
                 {l.pose[static_cast<size_t>(object)], v}};
    auto payload = std::make_shared<ManipulationPayload>();
    payload->kind = stack ? ManipulationActionKind::Stack : ManipulationActionKind::Place;
    payload->path = {*q};
    payload->held = att;
    payload->object = object;
    payload->objectAfter = p;
    payload->base = stack ? target.base : -1;
    a.payload = std::move(payload);
    batch.actions.push_back(std::move(a));
    return true;
}

}  // namespace hbf::manipulation
