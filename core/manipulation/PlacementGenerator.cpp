#include "manipulation/PlacementGenerator.h"

#include "manipulation/ManipulationDomain.h"
#include "planner/model/Sampler.h"
#include "util/Random.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hbf::manipulation {

using planner::SamplerContext;
using planner::ValueId;
using Target = RelocationTarget;

bool tooCloseToTheBase(const ManipulationWorld& w, const geometry::Pose& p) {
    if (!w.articulated()) return false;
    return (p.translation() - w.base().translation()).head<2>().norm() < w.params().minBaseDistance;
}

bool PlacementGenerator::satisfies(ValueId v) const {
    const auto p = d_.pose(object_, v);
    if (!p) return false;
    // A known pose resting on another object (a Stack's, drawn while that object stood where
    // it stood then) is no Place target: a Place has no condition on the object below, which
    // may have moved by the time the Place is done (the object would be left in mid-air).
    if (d_.world().supportUnder(object_, *p) < 0) return false;
    switch (target_.kind) {
        case Target::Kind::Region:
            return d_.world().inRegion(object_, *p, target_.region);
        case Target::Kind::FixtureTop:
            return d_.world().supportUnder(object_, *p) == target_.fixture;
        case Target::Kind::OutOfSweep:
            return d_.poseClearOf(target_.motion, object_, v);
        default:
            return false;
    }
}

std::optional<geometry::Pose> PlacementGenerator::propose(
    SamplerContext& ctx, const std::optional<geometry::Pose>& current,
    const std::optional<geometry::Pose>& basePose) const {
    const ManipulationWorld& wo = d_.world();
    double yaw = current && pushes() ? geometry::yawOf(*current)
                                     : ctx.rng.uniform(-std::numbers::pi, std::numbers::pi);
    if (pushes() && !current) yaw = 0.0;
    // Half the placements are axis-aligned: a box turned by an arbitrary yaw often does not fit
    // a narrow region (a 5 cm cube needs 7 cm at 45 degrees).
    if (!pushes() && ctx.rng.uniform01() < wo.params().axisAlignedShare)
        yaw = std::round(yaw / (std::numbers::pi / 2)) * (std::numbers::pi / 2);
    const double margin = pushes() ? wo.footprintRadius(object_) : 0.0;
    Eigen::Vector2d lo, hi;
    double top = 0.0;
    switch (target_.kind) {
        case Target::Kind::Region: {
            const Eigen::AlignedBox3d box = wo.scene().regionBox(wo.region(target_.region));
            lo = box.min().head<2>();
            hi = box.max().head<2>();
            top = box.min().z();
            break;
        }
        case Target::Kind::FixtureTop: {
            const Eigen::AlignedBox3d box = wo.fixtureTopBox(target_.fixture);
            lo = box.min().head<2>();
            hi = box.max().head<2>();
            top = box.max().z();
            break;
        }
        case Target::Kind::OnObject: {
            const Eigen::AlignedBox3d box = wo.objectShape(target_.base).worldBounds(*basePose);
            const Eigen::Vector2d c = basePose->translation().head<2>();
            const Eigen::Vector2d half = wo.params().stackArea * (box.max() - box.min()).head<2>();
            lo = c - half;
            hi = c + half;
            top = box.max().z();
            break;
        }
        default: {
            // Near the object (or, while it is held, below the hand), on the surface it stands
            // on.
            Eigen::Vector2d centre;
            int support = -1;
            if (current) {
                centre = current->translation().head<2>();
                support = wo.supportUnder(object_, *current);
            } else {
                const Eigen::VectorXd q = d_.config(ctx.state[d_.layout().config]);
                centre = wo.toolPose(q).translation().head<2>();
            }
            if (support < 0) {
                for (int f : wo.supportFixtures()) {
                    const Eigen::AlignedBox3d box = wo.fixtureTopBox(f);
                    if (centre.x() >= box.min().x() && centre.x() <= box.max().x() &&
                        centre.y() >= box.min().y() && centre.y() <= box.max().y()) {
                        support = f;
                        break;
                    }
                }
            }
            if (support < 0 && !wo.supportFixtures().empty())
                support = wo.supportFixtures().front();
            if (support < 0) return std::nullopt;
            const Eigen::AlignedBox3d box = wo.fixtureTopBox(support);
            const double r = wo.params().relocationRadius;
            lo = (centre.array() - r).max(box.min().head<2>().array());
            hi = (centre.array() + r).min(box.max().head<2>().array());
            top = box.max().z();
            break;
        }
    }
    lo.array() += margin;
    hi.array() -= margin;
    if ((hi.array() < lo.array()).any()) return std::nullopt;
    const double x = ctx.rng.uniform(lo.x(), hi.x());
    const double y = ctx.rng.uniform(lo.y(), hi.y());
    geometry::Pose p = geometry::makePose(x, y, top + wo.restingOffset(object_), yaw);
    if (current && pushes()) p.linear() = current->linear();
    return p;
}

bool PlacementGenerator::check(const geometry::Pose& p,
                               const std::optional<geometry::Pose>& basePose,
                               planner::SamplerStats& stats) const {
    const ManipulationWorld& wo = d_.world();
    if ((target_.kind == Target::Kind::OutOfSweep || target_.kind == Target::Kind::PutDown) &&
        tooCloseToTheBase(wo, p)) {
        stats.reject("too close to the robot's base");
        return false;
    }
    std::vector<collision::ObjectPlacement> others;
    if (basePose) others.push_back({target_.base, *basePose});
    const auto hits = wo.collision().objectContacts(object_, p, others, true);
    if (!hits.empty()) {
        stats.reject("in collision with " + wo.collision().bodyName(hits.front()));
        return false;
    }
    if (target_.kind == Target::Kind::Region && !wo.inRegion(object_, p, target_.region)) {
        stats.reject("outside region");
        return false;
    }
    if (target_.kind == Target::Kind::OutOfSweep && !d_.poseClearOf(target_.motion, object_, p)) {
        stats.reject("inside the swept volume");
        return false;
    }
    return true;
}

double PlacementGenerator::score(const geometry::Pose& p, const planner::State& state,
                                 const std::vector<int>& otherSweeps) const {
    const ManipulationWorld& wo = d_.world();
    const ManipulationParams& pm = wo.params();
    double score = 0.0;
    for (int m : otherSweeps)
        if (!d_.poseClearOf(m, object_, p)) score += 1.0;
    const Eigen::Vector2d at = p.translation().head<2>();
    if (pm.reachWeight > 0 && wo.articulated())
        score += pm.reachWeight * (at - wo.base().translation().head<2>()).norm();
    if (pm.clearanceWeight > 0 && pm.clearanceCap > 0) {
        double clearance = pm.clearanceCap;
        const double own = wo.footprintRadius(object_);
        for (int j = 0; j < wo.objectCount() && clearance > 0; ++j) {
            if (j == object_) continue;
            const auto q = d_.pose(j, state[d_.layout().pose[static_cast<size_t>(j)]]);
            if (!q) continue;  // held: it moves with the hand
            const double gap = (q->translation().head<2>() - at).norm() - own - wo.footprintRadius(j);
            clearance = std::min(clearance, std::max(0.0, gap));
        }
        score -= pm.clearanceWeight * clearance;
    }
    return score;
}

bool PlacementGenerator::pushes() const {
    return d_.world().pushesObject(object_);
}

}  // namespace hbf::manipulation
