#include "manipulation/RelocateSampler.h"

#include "manipulation/DomainSampler.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/PickConfiguration.h"
#include "manipulation/PlaceStage.h"
#include "manipulation/PlacementGenerator.h"
#include "manipulation/PushStage.h"
#include "planner/model/Control.h"

#include <algorithm>
#include <set>

namespace hbf::manipulation {

using planner::kNoId;
using planner::SampleBatch;
using planner::SamplerContext;
using planner::ValueId;
using Target = RelocationTarget;

namespace {

class RelocateSampler final : public DomainSampler {
  public:
    RelocateSampler(std::shared_ptr<ManipulationDomain> domain, int object, Target target)
        : DomainSampler(std::move(domain)),
          object_(object),
          target_(target),
          placements_(*domain_, object, target),
          pushStage_(*domain_, object, target) {}
    std::string name() const override {
        if (target_.kind == Target::Kind::OnObject) return "stack";
        return pushes() ? "push" : "place";
    }

    SampleBatch draw(SamplerContext& ctx) override {
        SampleBatch batch;
        noteClearRequest(ctx);
        if (!freshCall(ctx)) return batch;
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const planner::State& s = ctx.state;
        const ValueId current = s[l.pose[static_cast<size_t>(object_)]];
        const auto currentPose = dom.pose(object_, current);
        if (!pushes() && !w().canGrasp()) return batch;  // neither grasps nor pushes
        if (pushes() && !currentPose) return batch;
        if (pushes() && target_.kind == Target::Kind::OnObject)
            return batch;  // no stacking by push
        if (w().canGrasp() && target_.kind == Target::Kind::PutDown && dom.heldObject(s) != object_)
            return batch;
        std::optional<geometry::Pose> basePose;
        ValueId baseValue = kNoId;
        if (target_.kind == Target::Kind::OnObject) {
            baseValue = s[l.pose[static_cast<size_t>(target_.base)]];
            basePose = dom.pose(target_.base, baseValue);
            if (!basePose) return batch;
        }
        int accepted = 0;
        for (ValueId v : knownCandidates(current)) {
            offered_.insert({current, v});
            const int made =
                relocate(ctx, currentPose, current, *dom.pose(object_, v), v, baseValue, batch);
            // One in another sweep the object must clear does not end the draws below.
            if (clearOfOthers(v)) accepted += made;
        }
        if (target_.kind == Target::Kind::ExactPose) return batch;
        const int wanted = w().params().samplesPerBatch;
        const int tries = wanted * w().params().triesPerSample;
        const auto pool = static_cast<std::size_t>(w().params().placementPool);
        int k = 0;
        bool noSupport = false;
        while (k < tries && accepted < wanted && !noSupport && !ctx.control.shouldStop()) {
            // Up to a pool of checked candidates, then relocated best first (scored placements).
            std::vector<std::pair<double, geometry::Pose>> candidates;
            while (k < tries && candidates.size() < pool) {
                ++k;
                const auto p = placements_.propose(ctx, currentPose, basePose);
                if (!p) {
                    batch.stats.reject("no support surface near the object");
                    noSupport = true;
                    break;
                }
                if (placements_.check(*p, basePose, batch.stats))
                    candidates.emplace_back(placements_.score(*p, s, others_), *p);
            }
            std::stable_sort(candidates.begin(), candidates.end(),
                             [](const auto& a, const auto& b) { return a.first < b.first; });
            for (const auto& [score, p] : candidates) {
                if (accepted >= wanted || ctx.control.shouldStop()) break;
                const ValueId v = dom.addPose(object_, p);
                offered_.insert({current, v});
                accepted += relocate(ctx, currentPose, current, p, v, baseValue, batch);
            }
        }
        return batch;
    }

  private:
    // Out of a sweep, the object prefers poses clear of the other sweeps it has been asked to
    // clear in the same state (StateNotes::clearRequests): one placement out of every way.
    void noteClearRequest(SamplerContext& ctx) {
        others_.clear();
        if (target_.kind != Target::Kind::OutOfSweep) return;
        std::vector<int>& asked = ctx.stateData<StateNotes>().clearRequests[object_];
        if (std::find(asked.begin(), asked.end(), target_.motion) == asked.end())
            asked.push_back(target_.motion);
        for (auto it = asked.rbegin();
             it != asked.rend() && static_cast<int>(others_.size()) < w().params().otherSweeps;
             ++it)
            if (*it != target_.motion) others_.push_back(*it);
    }

    // Existing values first (reuse, §3): the target pose itself, or known poses of the object that
    // satisfy the target, those clear of the other sweeps it must clear first.
    std::vector<ValueId> knownCandidates(ValueId current) {
        std::vector<ValueId> candidates;
        if (target_.kind == Target::Kind::ExactPose) {
            // A pose resting on another object is a Stack's (the OnObject sampler's, with its
            // condition on the object below), never a Place's (see satisfies()).
            const auto exact = d().pose(object_, target_.pose);
            if (exact && w().supportUnder(object_, *exact) >= 0) candidates.push_back(target_.pose);
            return candidates;
        }
        if (target_.kind == Target::Kind::OnObject || target_.kind == Target::Kind::PutDown)
            return candidates;
        const planner::ValueTable& t =
            d().problem().variable(d().layout().pose[static_cast<size_t>(object_)]).values;
        std::vector<ValueId> rest;
        const int known = w().params().knownPoses;
        for (ValueId v = 0; v < t.size() && static_cast<int>(candidates.size()) < known; ++v) {
            if (v == current || t.data(v).empty() || offered_.count({current, v})) continue;
            if (!placements_.satisfies(v)) continue;
            if (clearOfOthers(v))
                candidates.push_back(v);
            else
                rest.push_back(v);
        }
        for (size_t i = 0; i < rest.size() && static_cast<int>(candidates.size()) < known; ++i)
            candidates.push_back(rest[i]);
        return candidates;
    }

    bool clearOfOthers(ValueId v) {
        for (int m : others_)
            if (!d().poseClearOf(m, object_, v)) return false;
        return true;
    }
    bool clearOfOthers(const geometry::Pose& p) {
        for (int m : others_)
            if (!d().poseClearOf(m, object_, p)) return false;
        return true;
    }

    // Yields the actions that put the object at p (value v); returns 1 when at least one was made.
    int relocate(SamplerContext& ctx, const std::optional<geometry::Pose>& from, ValueId fromValue,
                 const geometry::Pose& p, ValueId v, ValueId baseValue, SampleBatch& batch) {
        if (!w().canGrasp()) return pushStage_.push(ctx, *from, fromValue, p, batch) ? 1 : 0;
        if (pushes()) return pushStage_.handPush(ctx, *from, fromValue, p, batch) ? 1 : 0;
        const auto& grasps = d().graspsOf(object_);
        if (target_.kind == Target::Kind::ExactPose) {
            // One pose, asked for by name: every grasp that can put the object there.
            int made = 0;
            for (size_t k = 0; k < grasps.size() && !ctx.control.shouldStop(); ++k) {
                if (placeAt(d(), ctx, object_, target_, p, v, grasps[k], baseValue, batch))
                    made = 1;
            }
            return made;
        }
        for (ValueId g : graspOrder(ctx, from, fromValue)) {
            if (ctx.control.shouldStop()) break;
            if (placeAt(d(), ctx, object_, target_, p, v, g, baseValue, batch)) {
                ++rotation_;
                return 1;
            }
        }
        ++rotation_;
        return 0;
    }

    // One grasp per pose, the first that works in an order rotated from pose to pose: every place
    // configuration costs a motion, and different poses still offer different grasps (what a
    // regrasp needs). Out of a sweep, the object is moved from where it stands: only with the
    // grasps that pick it there, when there are any (a placement with another grasp is reachable
    // only through another placement and a regrasp, so it brings no progress).
    std::vector<ValueId> graspOrder(SamplerContext& ctx, const std::optional<geometry::Pose>& from,
                                    ValueId fromValue) {
        const auto& grasps = d().graspsOf(object_);
        const size_t n = grasps.size();
        std::vector<ValueId> order;
        for (size_t k = 0; k < n; ++k) order.push_back(grasps[(rotation_ + k) % n]);
        if (target_.kind == Target::Kind::OutOfSweep && from) {
            std::vector<ValueId> here;
            for (ValueId g : order)
                if (pickConfiguration(d(), ctx, object_, *from, fromValue, g, nullptr) != kNoId)
                    here.push_back(g);
            if (!here.empty()) order = std::move(here);
        }
        return order;
    }

    bool pushes() const { return w().pushesObject(object_); }

    int object_;
    Target target_;
    PlacementGenerator placements_;
    PushStage pushStage_;
    std::set<std::pair<ValueId, ValueId>> offered_;
    std::vector<int> others_;  // the other motions this call must prefer to clear (clearRequests)
    size_t rotation_ = 0;
};

}  // namespace

std::unique_ptr<planner::Sampler> makeRelocateSampler(std::shared_ptr<ManipulationDomain> domain,
                                                      int object, const RelocationTarget& target) {
    return std::make_unique<RelocateSampler>(std::move(domain), object, target);
}

}  // namespace hbf::manipulation
