#include "manipulation/PickConfiguration.h"

#include "manipulation/ManipulationDomain.h"
#include "manipulation/PathChecks.h"
#include "planner/model/Control.h"
#include "planner/model/Sampler.h"

namespace hbf::manipulation {

using planner::kNoId;
using planner::ValueId;

bool handCanLeave(ManipulationDomain& d, const Eigen::VectorXd& q, int object,
                  const geometry::Pose& p, const collision::Attachment& grasp,
                  const planner::Control& control) {
    const ManipulationWorld& w = d.world();
    if (!w.articulated()) return true;
    const auto& r = d.retreat(q, control);
    if (r.empty()) return false;
    const collision::ObjectPlacement self{object, p};
    for (const Eigen::VectorXd& x : r) {
        // The carrying hand's fixture test covers the empty hand's (the same links and more).
        if (w.collision().robotCollidesWithFixtures(x, grasp) ||
            w.collision().robotCollidesWithObjects(x, std::nullopt, std::span(&self, 1)))
            return false;
    }
    return true;
}

ValueId pickConfiguration(ManipulationDomain& d, planner::SamplerContext& ctx, int object,
                          const geometry::Pose& p, ValueId pv, ValueId g, std::string* why) {
    auto& memo = d.pickConfigs();
    const auto key = std::make_tuple(object, pv, g);
    if (auto it = memo.find(key); it != memo.end()) {
        if (why) *why = it->second.rejected;
        return it->second.config;
    }
    const ManipulationWorld& w = d.world();
    const GraspInfo& gi = d.grasp(g);
    ManipulationDomain::PickConfig out;
    const auto q = d.solveIk(p * gi.toolInObject, ctx.rng, ctx.control);
    const collision::ObjectPlacement self{object, p};
    if (!q) {
        out.rejected = "no IK solution";
    } else if (w.collision().robotCollidesWithFixtures(*q)) {
        out.rejected = "in collision with " + blockerAt(w, *q, std::nullopt, {});
    } else if (w.collision().robotCollidesWithObjects(*q, std::nullopt, std::span(&self, 1))) {
        out.rejected = "hand in collision with " + w.object(object).id;
    } else if (!handCanLeave(d, *q, object, p, gi.attachment(), ctx.control)) {
        out.rejected = "no retreat from the grasp";
    } else {
        out.config = d.addConfig(*q, ConfigTag{});
    }
    if (ctx.control.shouldStop() && out.config == kNoId) {
        if (why) *why = "cancelled";
        return kNoId;  // not memoised: a cancelled IK or retreat may have cut the search short
    }
    if (why) *why = out.rejected;
    return memo.emplace(key, std::move(out)).first->second.config;
}

}  // namespace hbf::manipulation
