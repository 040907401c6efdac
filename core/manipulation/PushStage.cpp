#include "manipulation/PushStage.h"

#include "manipulation/ManipulationDomain.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/PathChecks.h"
#include "planner/model/Control.h"
#include "planner/model/Sampler.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace hbf::manipulation {

using planner::Action;
using planner::ConstraintId;
using planner::SampleBatch;
using planner::SamplerContext;
using planner::ValueId;
using Target = RelocationTarget;

namespace {

// A push shorter than this moves nothing, m.
constexpr double kMinPushLength = 1e-4;
// A realised end pose within this of the requested one (m and rad) is the requested one: IK
// round-off, not a different pose.
constexpr double kSamePose = 1e-9;

// The length and the horizontal direction of a push from p1 to p2; nullopt when too short.
std::optional<std::pair<double, Eigen::Vector3d>> pushLine(const geometry::Pose& p1,
                                                           const geometry::Pose& p2) {
    Eigen::Vector3d delta = p2.translation() - p1.translation();
    delta.z() = 0;
    const double dist = delta.norm();
    if (dist < kMinPushLength) return std::nullopt;
    return std::make_pair(dist, Eigen::Vector3d(delta / dist));
}

}  // namespace

bool PushStage::push(SamplerContext& ctx, const geometry::Pose& p1, ValueId p1v,
                     const geometry::Pose& p2, SampleBatch& batch) {
    ManipulationDomain& dom = d_;
    const ManipulationWorld& wo = d_.world();
    const auto line = pushLine(p1, p2);
    if (!line) return false;
    const auto [dist, dir] = *line;
    const double reach = objectReach(p1, dir);
    const double contact = pusherRadius() + reach + wo.params().pushContactGap;
    const double toolZ = wo.toolPose(wo.homeConfiguration()).translation().z();
    auto toolAt = [&](const Eigen::Vector3d& c) {
        geometry::Pose t = geometry::Pose::Identity();
        t.translation() = Eigen::Vector3d(c.x(), c.y(), toolZ);
        return t;
    };
    const auto q1 =
        dom.solveIk(toolAt(p1.translation() - dir * (contact + wo.params().pushStandoff)), ctx.rng,
                    ctx.control);
    const auto qc = dom.solveIk(toolAt(p1.translation() - dir * contact), ctx.rng, ctx.control);
    const auto q2 = dom.solveIk(toolAt(p2.translation() - dir * contact), ctx.rng, ctx.control);
    if (!q1 || !qc || !q2) {
        batch.stats.reject("no IK solution");
        return false;
    }
    // The object follows the disk exactly: its final pose is the start pose moved by the disk's
    // displacement, so playback and validation see the same numbers.
    const collision::Attachment att{object_, wo.toolPose(*qc).inverse() * p1};
    const geometry::Pose end = wo.toolPose(*q2) * att.grasp;
    std::string blocker;
    if (!segmentFree(wo, *q1, *qc, std::nullopt, {}, &blocker) ||
        !segmentFree(wo, *qc, *q2, att, {}, &blocker)) {
        batch.stats.reject("in collision with " + blocker);
        return false;
    }
    return pushAction(ctx.state, batch, {*q1, *qc, *q2}, att, p1v, p2, {p1, p1, end});
}

// The Push action along `path`, a sample whose segments are collision-free: its first segment
// approaches the object empty-handed, the rest moves it (attached by `att`) towards `p2`;
// `objectPath` is the object's pose at each waypoint. False (rejected) when the end pose is
// outside the target region, off every support (a target in a region that overhangs the
// support's top, or one the IK reaches only approximately, must not leave the object in the
// air: the validator refuses it), or misses an exact target pose. Both pushes, the disk's and
// the hand's, end here, so both check the same things.
bool PushStage::pushAction(const planner::State& s, planner::SampleBatch& batch,
                           const std::vector<Eigen::VectorXd>& path,
                           const collision::Attachment& att, ValueId p1v, const geometry::Pose& p2,
                           std::vector<geometry::Pose> objectPath) {
    ManipulationDomain& dom = d_;
    const ManipulationWorld& wo = d_.world();
    const ManipulationLayout& l = dom.layout();
    const geometry::Pose& end = objectPath.back();
    if (target_.kind == Target::Kind::Region && !wo.inRegion(object_, end, target_.region)) {
        batch.stats.reject("outside region");
        return false;
    }
    if (wo.supportUnder(object_, end) < 0) {
        batch.stats.reject("pushed off its support");
        return false;
    }
    batch.stats.accept();
    const ValueId endValue = target_.kind == Target::Kind::ExactPose &&
                                     geometry::approxEqual(end, p2, kSamePose, kSamePose)
                                 ? target_.pose
                                 : dom.addPose(object_, end);
    if (target_.kind == Target::Kind::ExactPose && endValue != target_.pose) {
        // The realised pose missed the requested one by IK round-off: it does not achieve p_o =
        // v.
        batch.stats.reject("push misses the pose");
        return false;
    }
    const ValueId q1v = dom.addConfig(path.front(), ConfigTag{});
    const ValueId q2v = dom.addConfig(path.back(), ConfigTag{});
    MotionRecord rec;
    rec.path = path;
    rec.moved = object_;
    rec.sweeps.push_back(sweepOf(dom, {path[0], path[1]}, std::nullopt));
    rec.sweeps.push_back(
        sweepOf(dom, std::vector<Eigen::VectorXd>(path.begin() + 1, path.end()), att));
    const int motion = dom.addMotion(rec, s);
    Action a;
    a.actionTemplate = l.push;
    const auto& qt = dom.problem().variable(l.config).values;
    const auto& pt = dom.problem().variable(l.pose[static_cast<size_t>(object_)]).values;
    a.name = callName("Push", {qt.label(q1v), qt.label(q2v), wo.object(object_).id, pt.label(p1v),
                               pt.label(endValue)});
    a.args = {q1v, q2v, object_, p1v, endValue};
    a.preconditions = {dom.atConfig(q1v), dom.handEmpty(), dom.poseIs(object_, p1v)};
    for (ConstraintId c : dom.clearance(motion)) a.preconditions.push_back(c);
    a.effects = {{l.config, q2v}, {l.pose[static_cast<size_t>(object_)], endValue}};
    auto payload = std::make_shared<ManipulationPayload>();
    payload->kind = ManipulationActionKind::Push;
    payload->path = path;
    payload->object = object_;
    payload->objectBefore = objectPath.front();
    payload->objectAfter = objectPath.back();
    payload->objectPath = std::move(objectPath);
    a.payload = std::move(payload);
    batch.actions.push_back(std::move(a));
    return true;
}

// How far the object reaches from its centre along -dir (its support in the local frame).
double PushStage::objectReach(const geometry::Pose& p1, const Eigen::Vector3d& dir) const {
    const ManipulationWorld& wo = d_.world();
    const Eigen::Vector3d local = p1.linear().transpose() * dir;
    const Eigen::AlignedBox3d b = wo.objectShape(object_).localBounds();
    const geometry::ShapeKind kind = wo.objectShape(object_).kind;
    return kind == geometry::ShapeKind::Cylinder || kind == geometry::ShapeKind::Sphere
               ? wo.objectShape(object_).radius
               : std::abs(local.x()) * b.max().x() + std::abs(local.y()) * b.max().y();
}

bool PushStage::handPush(SamplerContext& ctx, const geometry::Pose& p1, ValueId p1v,
                         const geometry::Pose& p2, SampleBatch& batch) {
    ManipulationDomain& dom = d_;
    const ManipulationWorld& wo = d_.world();
    const auto line = pushLine(p1, p2);
    if (!line) return false;
    const auto [dist, dir] = *line;
    const Eigen::AlignedBox3d ob = wo.objectShape(object_).worldBounds(p1);
    const double bottom = ob.min().z(), top = ob.max().z();
    double tip = -1e9;
    for (const Eigen::AlignedBox3d& b : wo.handBoxes()) tip = std::max(tip, b.max().z());
    // Tool z points down: a hand point at tool depth z is at world height toolZ - z.
    const double toolZ = bottom + wo.params().handPushClearance + tip;
    double front = -1e9;
    for (const Eigen::AlignedBox3d& b : wo.handBoxes()) {
        if (toolZ - b.min().z() < bottom || toolZ - b.max().z() > top) continue;
        front = std::max(front, b.max().x());
    }
    if (front < -1e8) {
        batch.stats.reject("the hand cannot reach the object's height");
        return false;
    }
    const double contact = objectReach(p1, dir) + front + wo.params().pushContactGap;
    const double yaw = std::atan2(dir.y(), dir.x());
    auto toolAt = [&](const Eigen::Vector3d& c) {
        geometry::Pose t = geometry::Pose::Identity();
        t.linear() = robot::IkTarget::topDownRotation(yaw);
        t.translation() = Eigen::Vector3d(c.x(), c.y(), toolZ);
        return t;
    };
    robot::IkOptions io = wo.ik().options();
    io.maxAttempts = 1;
    io.cancel = [&ctx] { return ctx.control.shouldStop(); };
    const robot::InverseKinematics near(wo.robot(), io);
    auto solveNear = [&](const geometry::Pose& t,
                         const Eigen::VectorXd& seed) -> std::optional<Eigen::VectorXd> {
        dom.counters().add(dom.counters().ikCalls);
        const robot::IkResult r =
            near.solve(robot::IkTarget::fullPose(t, false), wo.base(), seed, ctx.rng);
        // A continuous chain: no joint jumps by more than this between neighbours.
        if (!r.solved() || (r.q - seed).cwiseAbs().maxCoeff() > wo.params().ikMaxJointStep)
            return std::nullopt;
        return r.q;
    };
    const Eigen::Vector3d c0 = p1.translation() - dir * contact;
    const auto q1 = dom.solveIk(toolAt(c0 - dir * wo.params().pushStandoff), ctx.rng, ctx.control);
    if (!q1) {
        batch.stats.reject("no IK solution");
        return false;
    }
    std::vector<Eigen::VectorXd> path{*q1};
    const int steps = std::max(1, static_cast<int>(std::ceil(dist / wo.params().handPushStep)));
    for (int k = 0; k <= steps && !ctx.control.shouldStop(); ++k) {
        const auto q = solveNear(toolAt(c0 + dir * (dist * k / steps)), path.back());
        if (!q) {
            batch.stats.reject("push leaves the arm's reach");
            return false;
        }
        path.push_back(*q);
    }
    if (static_cast<int>(path.size()) != steps + 2) return false;  // stopped
    const geometry::Pose toolC = wo.toolPose(path[1]);
    const collision::Attachment att{object_, toolC.inverse() * p1};
    std::vector<geometry::Pose> objectPath{p1, p1};
    for (size_t k = 2; k < path.size(); ++k) objectPath.push_back(wo.toolPose(path[k]) * att.grasp);
    std::string blocker;
    if (!segmentFree(wo, path[0], path[1], std::nullopt, {}, &blocker)) {
        batch.stats.reject("in collision with " + blocker);
        return false;
    }
    for (size_t k = 2; k < path.size(); ++k) {
        if (!segmentFree(wo, path[k - 1], path[k], att, {}, &blocker)) {
            batch.stats.reject("in collision with " + blocker);
            return false;
        }
    }
    return pushAction(ctx.state, batch, path, att, p1v, p2, std::move(objectPath));
}

// The radius of the pusher's tool: the largest of its collision shapes' horizontal reach.
double PushStage::pusherRadius() const {
    double r = 0.0;
    for (const robot::Link& link : d_.world().robot().links()) {
        for (const robot::CollisionShape& c : link.collision) {
            const geometry::Shape& s = c.shape;
            if (s.kind == geometry::ShapeKind::Cylinder || s.kind == geometry::ShapeKind::Sphere ||
                s.kind == geometry::ShapeKind::Capsule) {
                r = std::max(r, s.radius);
            } else {
                r = std::max(r, 0.5 * s.localBounds().sizes().head<2>().norm());
            }
        }
    }
    return r;
}

}  // namespace hbf::manipulation
