// The domain's test constraints: InRegion, On, CollisionFree, SweepClear and HandNotIn.
#include "manipulation/CollisionFreeConstraint.h"
#include "manipulation/HandContextConstraint.h"
#include "manipulation/InRegionConstraint.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/OnConstraint.h"

#include <algorithm>

namespace hbf::manipulation {
namespace {

std::int8_t& memoSlot(std::vector<std::int8_t>& memo, planner::ValueId v) {
    if (static_cast<size_t>(v) >= memo.size()) memo.resize(static_cast<size_t>(v) * 2 + 16, -1);
    return memo[static_cast<size_t>(v)];
}

}  // namespace

InRegionConstraint::InRegionConstraint(std::shared_ptr<const ManipulationDomain> domain, int object,
                                       int region)
    : domain_(std::move(domain)),
      object_(object),
      region_(region),
      vars_{domain_->layout().pose.at(static_cast<size_t>(object))} {}

bool InRegionConstraint::holds(const planner::State& state) const {
    const planner::ValueId v = state[vars_[0]];
    std::int8_t& m = memoSlot(memo_, v);
    if (m < 0) {
        const auto p = domain_->pose(object_, v);
        m = p && domain_->world().inRegion(object_, *p, region_) ? 1 : 0;
    }
    return m == 1;
}

std::string InRegionConstraint::key() const {
    return std::to_string(object_) + "@" + std::to_string(region_);
}

std::string InRegionConstraint::describe(const planner::Problem&) const {
    const ManipulationWorld& w = domain_->world();
    return "InRegion(" + w.object(object_).id + ", " + w.region(region_).id + ")";
}

OnConstraint::OnConstraint(std::shared_ptr<const ManipulationDomain> domain, int object,
                           int fixture, int baseObject)
    : domain_(std::move(domain)), object_(object), fixture_(fixture), base_(baseObject) {
    vars_.push_back(domain_->layout().pose.at(static_cast<size_t>(object)));
    if (base_ >= 0) vars_.push_back(domain_->layout().pose.at(static_cast<size_t>(base_)));
}

bool OnConstraint::holds(const planner::State& state) const {
    const auto p = domain_->pose(object_, state[vars_[0]]);
    if (!p) return false;
    const ManipulationWorld& w = domain_->world();
    if (base_ < 0) return w.supportUnder(object_, *p) == fixture_;
    const auto pb = domain_->pose(base_, state[vars_[1]]);
    return pb && w.restsOnObject(object_, *p, base_, *pb);
}

std::string OnConstraint::key() const {
    return std::to_string(object_) +
           (base_ >= 0 ? "/o" + std::to_string(base_) : "/f" + std::to_string(fixture_));
}

std::string OnConstraint::describe(const planner::Problem&) const {
    const ManipulationWorld& w = domain_->world();
    const std::string below =
        base_ >= 0 ? w.object(base_).id : w.scene().fixtures.at(static_cast<size_t>(fixture_)).id;
    return "On(" + w.object(object_).id + ", " + below + ")";
}

CollisionFreeConstraint::CollisionFreeConstraint(std::shared_ptr<const ManipulationDomain> domain,
                                                 int object, int motion)
    : domain_(std::move(domain)),
      object_(object),
      motion_(motion),
      vars_{domain_->layout().pose.at(static_cast<size_t>(object))} {}

bool CollisionFreeConstraint::holds(const planner::State& state) const {
    return poseIsFree(state[vars_[0]]);
}

bool CollisionFreeConstraint::poseIsFree(planner::ValueId v) const {
    // A blocker in the hand does not count as out of the way. Every action with a clearance
    // condition has the hand empty or holds the motion's own object, so this never makes a real
    // action inapplicable; but in the relaxation, where facts are never deleted, "pick it" would
    // otherwise clear the way for good, and "put it back where it was" (in the way) would count as
    // the Place that empties the hand (the paper's P5 stalled on exactly that plan).
    // docs/manipulation.md, "Collision conditions".
    if (v == domain_->layout().poseHeld[static_cast<size_t>(object_)]) return false;
    return domain_->poseClearOf(motion_, object_, v);
}

std::string CollisionFreeConstraint::key() const {
    return std::to_string(object_) + "~" + std::to_string(motion_);
}

std::string CollisionFreeConstraint::describe(const planner::Problem&) const {
    return "CollisionFree(" + domain_->world().object(object_).id + ", τ" +
           std::to_string(motion_) + ")";
}

SweepClearConstraint::SweepClearConstraint(std::shared_ptr<const ManipulationDomain> domain,
                                           int motion)
    : domain_(std::move(domain)), motion_(motion) {
    const MotionRecord& m = domain_->motion(motion);
    for (int o = 0; o < domain_->world().objectCount(); ++o) {
        if (o == m.moved || std::find(m.blockers.begin(), m.blockers.end(), o) != m.blockers.end())
            continue;
        objects_.push_back(o);
        vars_.push_back(domain_->layout().pose.at(static_cast<size_t>(o)));
    }
}

bool SweepClearConstraint::holds(const planner::State& state) const {
    for (size_t i = 0; i < objects_.size(); ++i) {
        if (!domain_->poseClearOf(motion_, objects_[i], state[vars_[i]])) return false;
    }
    return true;
}

std::vector<int> SweepClearConstraint::blockersIn(const planner::State& state) const {
    std::vector<int> out;
    for (size_t i = 0; i < objects_.size(); ++i) {
        if (!domain_->poseClearOf(motion_, objects_[i], state[vars_[i]]))
            out.push_back(objects_[i]);
    }
    return out;
}

std::string SweepClearConstraint::describe(const planner::Problem&) const {
    return "SweepClear(" + std::to_string(objects_.size()) + " objects, τ" +
           std::to_string(motion_) + ")";
}

HandNotInConstraint::HandNotInConstraint(std::shared_ptr<const ManipulationDomain> domain,
                                         int object, planner::ValueId grasp)
    : domain_(std::move(domain)), object_(object), grasp_(grasp) {}

bool HandNotInConstraint::holds(const planner::State& state) const {
    const ManipulationLayout& l = domain_->layout();
    if (object_ < 0) return state[l.holding] != l.holdingNone;
    return state[l.holding] != l.holdingObject.at(static_cast<size_t>(object_)) ||
           state[l.grasp] != grasp_;
}

std::string HandNotInConstraint::key() const {
    return std::to_string(object_) + "/" + std::to_string(grasp_);
}

std::string HandNotInConstraint::describe(const planner::Problem& problem) const {
    if (object_ < 0) return "HandNotEmpty";
    return "HandNotIn(" + domain_->world().object(object_).id + ", " +
           problem.variable(domain_->layout().grasp).values.label(grasp_) + ")";
}

}  // namespace hbf::manipulation
