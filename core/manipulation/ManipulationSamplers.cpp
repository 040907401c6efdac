#include "manipulation/ManipulationSamplers.h"

#include "manipulation/AttributeSampler.h"
#include "manipulation/CollisionFreeConstraint.h"
#include "manipulation/InRegionConstraint.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/MotionSampler.h"
#include "manipulation/OnConstraint.h"
#include "manipulation/PickSampler.h"
#include "manipulation/PutDownSampler.h"
#include "manipulation/RelocateSampler.h"
#include "manipulation/SweepClearSampler.h"

#include <algorithm>

namespace hbf::manipulation {

using planner::ConstraintId;
using planner::kNoId;
using Target = RelocationTarget;

namespace {

int indexOf(const std::vector<planner::VarId>& vars, planner::VarId v) {
    auto it = std::find(vars.begin(), vars.end(), v);
    return it == vars.end() ? -1 : static_cast<int>(it - vars.begin());
}

}  // namespace

void registerSamplers(const std::shared_ptr<ManipulationDomain>& domain) {
    // The factories own the domain: it lives as long as the problem (it only refers back to it).
    std::shared_ptr<ManipulationDomain> owner = domain;
    planner::Problem& problem = domain->problem();
    problem.samplers().add(
        "equality",
        [owner](ConstraintId, const planner::Constraint& c,
                const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
            const std::shared_ptr<ManipulationDomain>& dom = owner;
            const auto& eq = static_cast<const planner::EqualityConstraint&>(c);
            const ManipulationLayout& l = dom->layout();
            const ManipulationWorld& w = dom->world();
            if (eq.var() == l.config) return makeMotionSampler(dom, eq.value());
            if (eq.var() == l.holding) {
                if (eq.value() == l.holdingNone)
                    return w.canGrasp() ? makePutDownSampler(dom) : nullptr;
                const int o = indexOf(l.holdingObject, eq.value());
                return w.canGrasp() ? makePickSampler(dom, o, kNoId) : nullptr;
            }
            if (eq.var() == l.grasp) {
                if (eq.value() == l.graspNone || !w.canGrasp()) return nullptr;
                return makePickSampler(dom, dom->grasp(eq.value()).object, eq.value());
            }
            if (const int o = indexOf(l.pose, eq.var()); o >= 0) {
                if (eq.value() == l.poseHeld[static_cast<size_t>(o)]) {
                    return w.canGrasp() ? makePickSampler(dom, o, kNoId) : nullptr;
                }
                Target t;
                t.kind = Target::Kind::ExactPose;
                t.pose = eq.value();
                return makeRelocateSampler(dom, o, t);
            }
            if (eq.value() != l.yes) return nullptr;
            if (const int o = indexOf(l.cleaned, eq.var()); o >= 0)
                return makeAttributeSampler(dom, o, false);
            if (const int o = indexOf(l.cooked, eq.var()); o >= 0)
                return makeAttributeSampler(dom, o, true);
            return nullptr;
        });
    problem.samplers().add("InRegion",
                           [owner](ConstraintId, const planner::Constraint& c,
                                   const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
                               const std::shared_ptr<ManipulationDomain>& dom = owner;
                               const auto& k = static_cast<const InRegionConstraint&>(c);
                               Target t;
                               t.kind = Target::Kind::Region;
                               t.region = k.region();
                               return makeRelocateSampler(dom, k.object(), t);
                           });
    problem.samplers().add("On",
                           [owner](ConstraintId, const planner::Constraint& c,
                                   const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
                               const std::shared_ptr<ManipulationDomain>& dom = owner;
                               const auto& k = static_cast<const OnConstraint&>(c);
                               Target t;
                               if (k.baseObject() >= 0) {
                                   if (!dom->world().canGrasp()) return nullptr;
                                   t.kind = Target::Kind::OnObject;
                                   t.base = k.baseObject();
                               } else {
                                   t.kind = Target::Kind::FixtureTop;
                                   t.fixture = k.fixture();
                               }
                               return makeRelocateSampler(dom, k.object(), t);
                           });
    problem.samplers().add("CollisionFree",
                           [owner](ConstraintId, const planner::Constraint& c,
                                   const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
                               const std::shared_ptr<ManipulationDomain>& dom = owner;
                               const auto& k = static_cast<const CollisionFreeConstraint&>(c);
                               Target t;
                               t.kind = Target::Kind::OutOfSweep;
                               t.motion = k.motion();
                               return makeRelocateSampler(dom, k.object(), t);
                           });
    problem.samplers().add("SweepClear",
                           [owner](ConstraintId, const planner::Constraint& c,
                                   const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
                               const auto& k = static_cast<const SweepClearConstraint&>(c);
                               return makeSweepClearSampler(owner, k.motion(), k.objects());
                           });
}

}  // namespace hbf::manipulation
