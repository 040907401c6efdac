#include "manipulation/ManipulationSamplers.h"

#include "manipulation/CollisionFreeConstraint.h"
#include "manipulation/InRegionConstraint.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/OnConstraint.h"
#include "planner/model/Control.h"
#include "planner/model/Sampler.h"
#include "util/Random.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>
#include <set>

namespace hbf::manipulation {

using planner::Action;
using planner::ConstraintId;
using planner::kNoId;
using planner::SampleBatch;
using planner::SamplerContext;
using planner::StateId;
using planner::ValueId;

namespace {

// Gap kept between the pusher and the object it pushes: contact without interpenetration (the
// collision world lets bodies touch up to 0.1 mm, CollisionOptions::tolerance).
constexpr double kPushContactGap = 0.001;
// Hand pushes (gripper, arm): the hand's lowest point this far above the object's bottom (clear of
// the support), IK waypoints this far apart along the push, and the largest joint change allowed
// between neighbouring waypoints (rad or m; a larger one means the IK jumped to another branch).
constexpr double kHandPushClearance = 0.005;
constexpr double kHandPushStep = 0.02;
constexpr double kHandPushMaxJointStep = 0.3;
// Motions between two values are recomputed at most this often (different states may need
// different detours around the movable objects).
constexpr int kMaxMotionsPerPair = 3;
// IK restarts for a placement drawn at random (ManipulationDomain::solveIk; arms have 12).
constexpr int kPlaceIkAttempts = 8;

std::string callName(const char* f, std::initializer_list<std::string> args) {
    std::string out(f);
    out.append("(");
    bool first = true;
    for (const std::string& a : args) {
        if (!first) out.append(", ");
        out.append(a);
        first = false;
    }
    out.append(")");
    return out;
}

// Accepted motions and sweeps are checked at the motion planner's certified resolution (4x its
// search resolution), the density the independent validator re-checks at.
double checkResolution(const ManipulationWorld& w) {
    return w.motionPlanner().certifiedResolution();
}

// Arms (not the pusher, not the floating gripper) reach poses close to their base only folded up,
// and motions to and from such configurations mostly need RRT-Connect (100-300 ms each on p3, where
// regrasp placements 0.2 m from the base were the costly ones). Free placements (out of a sweep,
// put down, regrasp) keep this far from the base horizontally; goal regions are taken as given.
constexpr double kArmMinPlacementReach = 0.3;

bool tooCloseToTheBase(const ManipulationWorld& w, const geometry::Pose& p) {
    if (w.isPusher() || w.topGraspsOnly()) return false;
    return (p.translation() - w.base().translation()).head<2>().norm() < kArmMinPlacementReach;
}

// The movable objects at their poses in a state (the held one left out), for collision queries.
std::vector<collision::ObjectPlacement> objectsIn(const ManipulationDomain& d,
                                                  const planner::State& s, int exclude = -1) {
    std::vector<collision::ObjectPlacement> out;
    for (int o = 0; o < d.world().objectCount(); ++o) {
        if (o == exclude) continue;
        const auto p = d.pose(o, s[d.layout().pose[static_cast<size_t>(o)]]);
        if (p) out.push_back({o, *p});
    }
    return out;
}

// The name of what the robot hits at q ("table", "B"), or "itself".
std::string blockerAt(const ManipulationWorld& w, const Eigen::VectorXd& q,
                      const std::optional<collision::Attachment>& held,
                      std::span<const collision::ObjectPlacement> objects) {
    const auto contacts = w.collision().robotContacts(q, held, objects);
    for (const auto& c : contacts) {
        if (c.b.kind == collision::BodyKind::Fixture || c.b.kind == collision::BodyKind::Object) {
            return w.collision().bodyName(c.b);
        }
    }
    return "itself";
}

// Whether the straight segment a-b is free of fixtures, self-collision and the given objects, at
// the certified (validator's) resolution: every sample of Trajectory::densify, tested or proven
// free by CollisionWorld::checkSegment's clearance bound. Within the joint limits when both ends
// are (the limits are a box).
bool segmentFree(const ManipulationWorld& w, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                 const std::optional<collision::Attachment>& held,
                 std::span<const collision::ObjectPlacement> objects,
                 std::string* blocker = nullptr) {
    for (const Eigen::VectorXd* end : {&a, &b}) {
        if (!w.robot().withinLimits(*end, 1e-9)) {
            if (blocker) *blocker = blockerAt(w, *end, held, objects);
            return false;
        }
    }
    const double res = checkResolution(w);
    const collision::SegmentCheck r = w.collision().checkSegment(a, b, held, objects, res, true);
    if (r.free) return true;
    if (blocker) {
        const int steps = std::max(1, int(std::ceil((b - a).norm() / res)));
        const Eigen::VectorXd q = r.hitSample >= steps ? b : a + (b - a) * (double(r.hitSample) / steps);
        *blocker = blockerAt(w, q, held, objects);
    }
    return false;
}

bool pathFree(const ManipulationWorld& w, const std::vector<Eigen::VectorXd>& path,
              const std::optional<collision::Attachment>& held,
              std::span<const collision::ObjectPlacement> objects) {
    for (size_t i = 0; i + 1 < path.size(); ++i) {
        if (!segmentFree(w, path[i], path[i + 1], held, objects)) return false;
    }
    return true;
}

std::shared_ptr<const LazySweep> sweepOf(const ManipulationDomain& d,
                                         const std::vector<Eigen::VectorXd>& path,
                                         const std::optional<collision::Attachment>& held) {
    return std::make_shared<const LazySweep>(d.worldPtr(), path, checkResolution(d.world()), held);
}

// Whether an arm's hand can back out of (or come into) a grasp at q with the object at p: q's
// retreat exists (one IK branch, 2 cm steps); where the hand has backed out and where it has
// risen, the empty hand is clear of the fixtures and of the object, and the hand carrying the
// object with the grasp is clear of the fixtures (a Pick leaves that way, a Place arrives that
// way). The motions through the retreat are checked at the certified resolution when they are
// planned; this is the cheap filter. A Pick or Place configuration without one is a trap (p3
// seed 6: a side grasp the hand could only leave on another IK branch, its wrist swinging through
// the block just placed: every motion out of it had the block as a blocker, and the block could
// never be left).
// Always true for the pusher and the floating gripper (its lift leaves any top grasp).
bool handCanLeave(ManipulationDomain& d, const Eigen::VectorXd& q, int object,
                  const geometry::Pose& p, const collision::Attachment& grasp,
                  const planner::Control& control) {
    const ManipulationWorld& w = d.world();
    if (w.isPusher() || w.topGraspsOnly()) return true;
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

// The configuration that picks `object` at pose p (its value pv) with grasp g: an IK solution
// clear of the fixtures and of the object, from which the hand can leave (handCanLeave). Found
// once per (object, pose value, grasp) and shared by the pick sampler (the Pick's configuration)
// and the motion sampler (where an estimate of a motion carrying the object starts). kNoId when
// there is none; `why` then says why.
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

// Samplers share this: the domain, and the schedule that decides which calls draw new samples
// (docs/algorithm.md, item 14). Every sampler of this domain draws fresh values at most once per
// growth of the backward search (its draws cost IK and motion planning): it declares so, and the
// search calls it once per growth; the growth's budget counts the draws. Outside a search (tests,
// plan replay: an unscheduled context) the calls for one state back off: fresh values on the 1st,
// 16th, 256th, ... call, nothing new on the others.
class DomainSampler : public planner::Sampler {
  public:
    planner::SamplerSchedule schedule() const override {
        return planner::SamplerSchedule::OncePerGrowth;
    }
    // A call of this domain that tried nothing and yielded nothing had nothing to do for the
    // state now: it says so (idle), and the search does not count it.
    SampleBatch next(SamplerContext& ctx) final {
        SampleBatch batch = draw(ctx);
        if (batch.status == planner::SampleStatus::Produced && batch.actions.empty() &&
            batch.stats.tried == 0)
            batch.status = planner::SampleStatus::Idle;
        return batch;
    }

  protected:
    explicit DomainSampler(std::shared_ptr<ManipulationDomain> domain)
        : domain_(std::move(domain)) {}
    virtual SampleBatch draw(SamplerContext& ctx) = 0;

    bool freshCall(const SamplerContext& ctx) {
        if (ctx.scheduled) return true;  // the search calls it once per growth
        int& n = calls_[ctx.stateId];
        ++n;
        // n is a power of 16.
        return (n & (n - 1)) == 0 && (n & 0x11111111) != 0;
    }
    ManipulationDomain& d() { return *domain_; }
    const ManipulationWorld& w() const { return domain_->world(); }

    std::shared_ptr<ManipulationDomain> domain_;

  private:
    std::map<StateId, int> calls_;  // unscheduled calls only
};

// --- motions -------------------------------------------------------------------------------------

// Finds a motion from `from` to `to` in a hand context and records it (with its swept volumes).
// Prefers paths that also avoid the movable objects where they stand in the state (so the motion's
// CollisionFree preconditions hold there), cheapest first: the straight segment, a lift over the
// table for robots with a vertical joint, random via points; then, planned against the fixtures
// only as the paper does, the straight segment and RRT-Connect. Returns -1 when none was found.
int searchMotion(ManipulationDomain& d, SamplerContext& ctx, const Eigen::VectorXd& from,
                 const Eigen::VectorXd& to, const std::optional<collision::Attachment>& held,
                 std::string& why) {
    const ManipulationWorld& w = d.world();
    // Objects the robot touches at either end must move anyway (their CollisionFree cannot hold):
    // avoid only the others, so the motion does not also sweep through an object that could stay.
    std::vector<collision::ObjectPlacement> objects;
    for (const auto& o : objectsIn(d, ctx.state, held ? held->object : -1)) {
        const auto one = std::span(&o, 1);
        if (!w.collision().robotCollidesWithObjects(from, held, one) &&
            !w.collision().robotCollidesWithObjects(to, held, one)) {
            objects.push_back(o);
        }
    }
    std::vector<Eigen::VectorXd> path;
    bool avoided = true;  // path is free of `objects` (false: planned against the fixtures only)
    std::string blocker;
    // An arm tries the retreat-and-approach path before the straight segment: a straight joint
    // line out of a grasp swings the fingers sideways past the object just released, which can
    // graze it between the certified samples; the validator (4x denser) then refuses the plan
    // (p6 seed 6: Move right after a Place, the finger touching the placed block).
    const bool arm = !w.isPusher() && !w.topGraspsOnly();
    if (!arm && segmentFree(w, from, to, held, objects, &blocker)) {
        path = {from, to};
    }
    if (path.empty()) {
        // Lift: raise every prismatic vertical joint to its limit-clamped height above both ends.
        Eigen::VectorXd up1 = from, up2 = to;
        bool lifted = false;
        for (int i = 0; i < w.robot().dof(); ++i) {
            const robot::Joint& j =
                w.robot().joints()[static_cast<size_t>(w.robot().movableJoint(i))];
            if (j.type == robot::JointType::Prismatic && std::abs(j.axis.z()) > 0.99) {
                const double z =
                    std::min(w.robot().upperLimits()[i], std::max(from[i], to[i]) + 0.2);
                up1[i] = z;
                up2[i] = z;
                lifted = true;
            }
        }
        if (lifted) {
            std::vector<Eigen::VectorXd> cand{from, up1, up2, to};
            if (pathFree(w, cand, held, objects)) path = cand;
        }
    }
    if (path.empty() && !w.isPusher()) {
        // Retreat and approach: back the tool out along its approach axis, then up, at both ends
        // (the way a hand leaves and enters a grasp: a side grasp under a roof must slide out
        // before it can rise), then connect the two raised configurations.
        const auto& r1 = d.retreat(from, ctx.control);
        const auto& r2 = d.retreat(to, ctx.control);
        if (!r1.empty() && !r2.empty()) {
            const std::vector<Eigen::VectorXd> cand{from, r1[0], r1[1], r2[1], r2[0], to};
            if (pathFree(w, cand, held, objects)) path = cand;
            for (int k = 0; path.empty() && k < 2 && !ctx.control.shouldStop(); ++k) {
                Eigen::VectorXd via = 0.5 * (r1[1] + r2[1]);
                const Eigen::VectorXd range = w.robot().upperLimits() - w.robot().lowerLimits();
                for (int i = 0; i < via.size(); ++i)
                    via[i] += ctx.rng.uniform(-0.25, 0.25) * std::min(range[i], 4.0);
                via = w.robot().clampToLimits(via);
                const std::vector<Eigen::VectorXd> c2{from, r1[0], r1[1], via, r2[1], r2[0], to};
                if (pathFree(w, c2, held, objects)) path = c2;
            }
        }
    }
    if (path.empty() && arm && segmentFree(w, from, to, held, objects, &blocker)) {
        path = {from, to};
    }
    for (int k = 0; path.empty() && k < 3 && !ctx.control.shouldStop(); ++k) {
        const Eigen::VectorXd mid = 0.5 * (from + to);
        Eigen::VectorXd via = mid;
        const Eigen::VectorXd range = w.robot().upperLimits() - w.robot().lowerLimits();
        for (int i = 0; i < via.size(); ++i)
            via[i] += ctx.rng.uniform(-0.25, 0.25) * std::min(range[i], 4.0);
        via = w.robot().clampToLimits(via);
        std::vector<Eigen::VectorXd> cand{from, via, to};
        if (pathFree(w, cand, held, objects)) path = cand;
    }
    // Planned against the fixtures only, as the paper does: the objects in the sweep become the
    // motion's blockers. An arm still leaves and enters through the ends' retreats when they are
    // clear of the fixtures, and RRT-Connect joins the raised ends: a path that reaches a grasp
    // any other way can sweep through the very object the grasp is for (or the one just
    // released), a blocker no relocation can clear (p3 seed 47: every Move from green's release
    // configuration to blue's grasp swept through blue, and the state had h = inf).
    std::vector<Eigen::VectorXd> head, tail;  // from .. raised, raised .. to (arms)
    if (path.empty() && arm) {
        const auto& r1 = d.retreat(from, ctx.control);
        const auto& r2 = d.retreat(to, ctx.control);
        if (!r1.empty() && !r2.empty()) {
            std::vector<Eigen::VectorXd> h{from, r1[0], r1[1]}, t{r2[1], r2[0], to};
            if (pathFree(w, h, held, {}) && pathFree(w, t, held, {})) {
                head = std::move(h);
                tail = std::move(t);
                if (segmentFree(w, head.back(), tail.front(), held, {})) {
                    path = head;
                    path.insert(path.end(), tail.begin(), tail.end());
                    avoided = false;
                }
            }
        }
    }
    if (path.empty() && w.motionPlanner().isSegmentValid(from, to, held)) {
        path = {from, to};
        avoided = false;
    }
    if (path.empty() && !ctx.control.shouldStop()) {
        avoided = false;
        d.counters().add(d.counters().rrtQueries);
        const bool viaRetreats = !head.empty();
        motion::MotionRequest req{viaRetreats ? head.back() : from,
                                  viaRetreats ? tail.front() : to, held};
        const motion::MotionResult r =
            w.motionPlanner().plan(req, ctx.rng, [&ctx] { return ctx.control.shouldStop(); });
        if (r.solved() && pathFree(w, r.trajectory.waypoints(), held, {})) {
            // Through the retreats: head and tail were checked above; they share their raised
            // ends with the planned part.
            const auto& planned = r.trajectory.waypoints();
            if (viaRetreats) path.assign(head.begin(), head.end() - 1);
            path.insert(path.end(), planned.begin(), planned.end());
            if (viaRetreats) path.insert(path.end(), tail.begin() + 1, tail.end());
        } else if (r.solved()) {
            why = "no motion found (RRT-Connect's path fails the certified check)";
            return -1;
        } else {
            why = r.status == motion::MotionStatus::InvalidGoal ||
                          r.status == motion::MotionStatus::InvalidStart
                      ? "no motion found (" + r.message + ")"
                      : "no motion found";
            return -1;
        }
    }
    if (path.empty()) {
        why = "no motion found";
        return -1;
    }
    MotionRecord rec;
    rec.path = path;
    rec.held = held;
    rec.moved = held ? held->object : -1;
    rec.sweeps.push_back(sweepOf(d, path, held));
    std::vector<int> clear;
    if (avoided)
        for (const auto& o : objects) clear.push_back(o.object);
    return d.addMotion(std::move(rec), ctx.state, clear);
}

// searchMotion, counted and timed for the domain statistics.
int findMotion(ManipulationDomain& d, SamplerContext& ctx, const Eigen::VectorXd& from,
               const Eigen::VectorXd& to, const std::optional<collision::Attachment>& held,
               std::string& why) {
    const auto t0 = std::chrono::steady_clock::now();
    const int m = searchMotion(d, ctx, from, to, held, why);
    DomainCounters& c = d.counters();
    c.add(c.motionQueries);
    c.add(c.motionNanoseconds, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now() - t0)
                                   .count());
    return m;
}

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
        // relaxation's never-deleted facts, made sampled configurations hubs (p6 stalled on them).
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
            if (chosen < 0 && static_cast<int>(known.size()) < kMaxMotionsPerPair) {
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
    // object, a sweep the other objects must keep clear of too (p3 seed 53: blue set down beside
    // green's slot, out of the way of the empty hand coming in but in the way of green coming
    // out; once green was picked, every motion out had blue as a blocker, and blue could not be
    // moved with green in the hand). Elsewhere (the object held with another grasp, or no Pick
    // where it stands: the regrasp) it starts anywhere. One per context and start, built once
    // and offered to every state; null when cancelled.
    const Action* estimate(SamplerContext& ctx, const ConfigTag& tag) {
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        ValueId source = kNoId;
        if (tag.held >= 0 && !w().isPusher() && !w().topGraspsOnly()) {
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
        if (!w().isPusher()) {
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

// --- pick ---------------------------------------------------------------------------------------

// holding = o, grasp = g, or p_o = held: Pick(q, o, g) at the object's pose in the state, for every
// grasp of o (or just g) that has an IK solution clear of the fixtures and of the object itself.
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
        for (ValueId v = 0; v < t.size() && offered < 3 && !ctx.control.shouldStop(); ++v) {
            if (v == hereValue || t.data(v).empty() || done_.count({v, grasp_})) continue;
            ++offered;
            if (const Action* a = pickAt(ctx, *dom.pose(object_, v), v, grasp_, batch.stats))
                batch.actions.push_back(*a);
        }
        const int support = wo.supportUnder(object_, here);
        if (support < 0) return;
        const Eigen::AlignedBox3d box = wo.fixtureTopBox(support);
        const double r = wo.settings().relocationRadius;
        const Eigen::Vector2d c = here.translation().head<2>();
        const Eigen::Vector2d lo = (c.array() - r).max(box.min().head<2>().array());
        const Eigen::Vector2d hi = (c.array() + r).min(box.max().head<2>().array());
        int accepted = 0;
        for (int k = 0;
             k < wo.settings().triesPerSample && accepted < wo.settings().samplesPerBatch; ++k) {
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
        // Nothing may rest on the object when it is lifted: the volume of the object raised by
        // 1 cm is a one-sample sweep, and every other object must be CollisionFree of it (an object
        // stacked on top intersects it and has to be moved first, as in the paper's P4).
        if (w().objectCount() > 1) {
            const geometry::Pose tool = w().toolPose(q);
            geometry::Pose up = geometry::Pose::Identity();
            up.translation().z() = 0.01;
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

// --- relocation: Place, Push, Stack --------------------------------------------------------------

// Where a relocation must put its object.
struct Target {
    enum class Kind { Region, FixtureTop, ExactPose, OutOfSweep, PutDown, OnObject };
    Kind kind = Kind::Region;
    int region = -1;
    int fixture = -1;
    ValueId pose = kNoId;
    int motion = -1;  // OutOfSweep: clear of this motion's sweeps
    int base = -1;
};

// Places (prehensile robots) or pushes (the pusher) one object to poses that satisfy a target:
// InRegion / On a fixture (uniform in the area), p_o = v (exactly v), CollisionFree (near the
// object, outside the sweep), hand empty (near the hand), On another object (Stack on its current
// pose). Existing pose values that satisfy the target are offered before new ones are drawn.
class RelocateSampler final : public DomainSampler {
  public:
    RelocateSampler(std::shared_ptr<ManipulationDomain> domain, int object, Target target)
        : DomainSampler(std::move(domain)), object_(object), target_(target) {}
    std::string name() const override {
        if (target_.kind == Target::Kind::OnObject) return "stack";
        return pushes() ? "push" : "place";
    }

    SampleBatch draw(SamplerContext& ctx) override {
        SampleBatch batch;
        others_.clear();
        if (target_.kind == Target::Kind::OutOfSweep) {
            std::vector<int>& asked = ctx.stateData<StateNotes>().clearRequests[object_];
            if (std::find(asked.begin(), asked.end(), target_.motion) == asked.end())
                asked.push_back(target_.motion);
            for (auto it = asked.rbegin(); it != asked.rend() && others_.size() < 8; ++it)
                if (*it != target_.motion) others_.push_back(*it);
        }
        if (!freshCall(ctx)) return batch;
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const planner::State& s = ctx.state;
        const ValueId current = s[l.pose[static_cast<size_t>(object_)]];
        const auto currentPose = dom.pose(object_, current);
        if (pushes() && !currentPose) return batch;
        if (pushes() && target_.kind == Target::Kind::OnObject)
            return batch;  // no stacking by push
        if (!w().isPusher() && target_.kind == Target::Kind::PutDown &&
            dom.heldObject(s) != object_)
            return batch;
        std::optional<geometry::Pose> basePose;
        ValueId baseValue = kNoId;
        if (target_.kind == Target::Kind::OnObject) {
            baseValue = s[l.pose[static_cast<size_t>(target_.base)]];
            basePose = dom.pose(target_.base, baseValue);
            if (!basePose) return batch;
        }
        // Existing values first (reuse, §3): the target pose itself, or known poses of the object.
        std::vector<ValueId> candidates;
        if (target_.kind == Target::Kind::ExactPose) {
            // A pose resting on another object is a Stack's (the OnObject sampler's, with its
            // condition on the object below), never a Place's (see satisfies()).
            const auto exact = dom.pose(object_, target_.pose);
            if (exact && w().supportUnder(object_, *exact) >= 0) candidates.push_back(target_.pose);
        } else if (target_.kind != Target::Kind::OnObject &&
                   target_.kind != Target::Kind::PutDown) {
            const planner::ValueTable& t =
                dom.problem().variable(l.pose[static_cast<size_t>(object_)]).values;
            // Those clear of the other sweeps the object must clear first (see clearRequests).
            std::vector<ValueId> rest;
            for (ValueId v = 0; v < t.size() && static_cast<int>(candidates.size()) < 3; ++v) {
                if (v == current || t.data(v).empty() || offered_.count({current, v})) continue;
                if (!satisfies(v)) continue;
                if (clearOfOthers(v))
                    candidates.push_back(v);
                else
                    rest.push_back(v);
            }
            for (size_t i = 0; i < rest.size() && candidates.size() < 3; ++i)
                candidates.push_back(rest[i]);
        }
        int accepted = 0;
        for (ValueId v : candidates) {
            offered_.insert({current, v});
            const int made =
                relocate(ctx, currentPose, current, *dom.pose(object_, v), v, baseValue, batch);
            // One in another sweep the object must clear does not end the draws below.
            if (clearOfOthers(v)) accepted += made;
        }
        if (target_.kind == Target::Kind::ExactPose) return batch;
        const int wanted = w().settings().samplesPerBatch;
        const int tries = wanted * w().settings().triesPerSample;
        for (int k = 0; k < tries && accepted < wanted && !ctx.control.shouldStop(); ++k) {
            const auto p = propose(ctx, currentPose, basePose);
            if (!p) {
                batch.stats.reject("no support surface near the object");
                break;
            }
            if (!checkPose(*p, basePose, batch.stats)) continue;
            // The first half of the draws must also clear the other sweeps (see clearRequests).
            if (k < tries / 2 && !clearOfOthers(*p)) {
                batch.stats.reject("inside another swept volume it must clear");
                continue;
            }
            const ValueId v = dom.addPose(object_, *p);
            offered_.insert({current, v});
            accepted += relocate(ctx, currentPose, current, *p, v, baseValue, batch);
        }
        return batch;
    }

  private:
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

    bool satisfies(ValueId v) {
        const auto p = d().pose(object_, v);
        if (!p) return false;
        // A known pose resting on another object (a Stack's, drawn while that object stood where
        // it stood then) is no Place target: a Place has no condition on the object below, which
        // may have moved by the time the Place is done (random scene 259: F put down on B's first
        // pose after B had been moved, in mid-air).
        if (w().supportUnder(object_, *p) < 0) return false;
        switch (target_.kind) {
            case Target::Kind::Region:
                return w().inRegion(object_, *p, target_.region);
            case Target::Kind::FixtureTop:
                return w().supportUnder(object_, *p) == target_.fixture;
            case Target::Kind::OutOfSweep:
                return d().poseClearOf(target_.motion, object_, v);
            default:
                return false;
        }
    }

    // A stable pose drawn from the target's area, upright, at a random yaw (pushes keep the yaw).
    std::optional<geometry::Pose> propose(SamplerContext& ctx,
                                          const std::optional<geometry::Pose>& current,
                                          const std::optional<geometry::Pose>& basePose) {
        const ManipulationWorld& wo = w();
        double yaw = current && pushes() ? geometry::yawOf(*current)
                                         : ctx.rng.uniform(-std::numbers::pi, std::numbers::pi);
        if (pushes() && !current) yaw = 0.0;
        // Half the placements are axis-aligned: a box turned by an arbitrary yaw often does not fit
        // a narrow region (a 5 cm cube needs 7 cm at 45 degrees).
        if (!pushes() && ctx.rng.uniform01() < 0.5)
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
                const Eigen::Vector2d half = 0.25 * (box.max() - box.min()).head<2>();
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
                    const Eigen::VectorXd q = d().config(ctx.state[d().layout().config]);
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
                const double r = wo.settings().relocationRadius;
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

    bool checkPose(const geometry::Pose& p, const std::optional<geometry::Pose>& basePose,
                   planner::SamplerStats& stats) {
        const ManipulationWorld& wo = w();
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
        if (target_.kind == Target::Kind::OutOfSweep &&
            !d().poseClearOf(target_.motion, object_, p)) {
            stats.reject("inside the swept volume");
            return false;
        }
        return true;
    }

    // Yields the actions that put the object at p (value v); returns 1 when at least one was made.
    int relocate(SamplerContext& ctx, const std::optional<geometry::Pose>& from, ValueId fromValue,
                 const geometry::Pose& p, ValueId v, ValueId baseValue, SampleBatch& batch) {
        if (w().isPusher()) return push(ctx, *from, fromValue, p, batch) ? 1 : 0;
        if (pushes()) return handPush(ctx, *from, fromValue, p, batch) ? 1 : 0;
        // One grasp per pose, the first that works in an order rotated from pose to pose: every
        // place configuration costs a motion, and different poses still offer different grasps
        // (what a regrasp needs).
        const auto& grasps = d().graspsOf(object_);
        const size_t n = grasps.size();
        if (target_.kind == Target::Kind::ExactPose) {
            // One pose, asked for by name: every grasp that can put the object there.
            int made = 0;
            for (size_t k = 0; k < n && !ctx.control.shouldStop(); ++k) {
                if (place(ctx, p, v, grasps[k], baseValue, batch)) made = 1;
            }
            return made;
        }
        std::vector<ValueId> order;
        for (size_t k = 0; k < n; ++k) order.push_back(grasps[(rotation_ + k) % n]);
        // Out of a sweep, the object is moved from where it stands: only with the grasps that
        // pick it there, when there are any. A placement with another grasp is reachable only
        // through another placement and a regrasp (p3 seed 19: blue's one pose clear of all three
        // of green's sweeps had a Place with the grasp blue's home pose does not take, so every
        // relaxed plan moved blue twice and the first move brought no progress).
        if (target_.kind == Target::Kind::OutOfSweep && from) {
            std::vector<ValueId> here;
            for (ValueId g : order)
                if (pickConfiguration(d(), ctx, object_, *from, fromValue, g, nullptr) != kNoId)
                    here.push_back(g);
            if (!here.empty()) order = std::move(here);
        }
        for (ValueId g : order) {
            if (ctx.control.shouldStop()) break;
            if (place(ctx, p, v, g, baseValue, batch)) {
                ++rotation_;
                return 1;
            }
        }
        ++rotation_;
        return 0;
    }

    bool place(SamplerContext& ctx, const geometry::Pose& p, ValueId v, ValueId g,
               ValueId baseValue, SampleBatch& batch) {
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const GraspInfo& gi = dom.grasp(g);
        // Fewer IK restarts for a drawn placement: another draw replaces one that fails, and
        // these failures were most of p5's IK (2399 of 6262 placements, each costing every
        // restart). An exact pose (a regrasp's, a pick's elsewhere) has no replacement: all of them.
        const int attempts = target_.kind == Target::Kind::ExactPose ? 0 : kPlaceIkAttempts;
        const auto q = dom.solveIk(p * gi.toolInObject, ctx.rng, ctx.control, attempts);
        if (!q) {
            batch.stats.reject("no IK solution");
            return false;
        }
        const collision::Attachment att = gi.attachment();
        if (w().collision().robotCollidesWithFixtures(*q, att)) {
            batch.stats.reject("in collision with " + blockerAt(w(), *q, att, {}));
            return false;
        }
        if (!handCanLeave(dom, *q, object_, p, att, ctx.control)) {
            batch.stats.reject("no retreat from the grasp");
            return false;
        }
        batch.stats.accept();
        const ValueId qv = dom.addConfig(*q, ConfigTag{object_, g});
        const bool stack = target_.kind == Target::Kind::OnObject;
        Action a;
        a.actionTemplate = stack ? l.stack : l.place;
        const auto& qt = dom.problem().variable(l.config).values;
        const auto& gt = dom.problem().variable(l.grasp).values;
        a.name = stack ? callName("Stack", {qt.label(qv), w().object(object_).id, gt.label(g),
                                            w().object(target_.base).id})
                       : callName("Place", {qt.label(qv), w().object(object_).id, gt.label(g)});
        a.args = {qv, object_, g, v};
        a.preconditions = {dom.atConfig(qv), dom.holding(object_), dom.graspIs(g)};
        if (stack) {
            a.args.push_back(target_.base);
            a.preconditions.push_back(dom.poseIs(target_.base, baseValue));
        }
        a.effects = {{l.holding, l.holdingNone},
                     {l.grasp, l.graspNone},
                     {l.pose[static_cast<size_t>(object_)], v}};
        auto payload = std::make_shared<ManipulationPayload>();
        payload->kind = stack ? ManipulationActionKind::Stack : ManipulationActionKind::Place;
        payload->path = {*q};
        payload->held = att;
        payload->object = object_;
        payload->objectAfter = p;
        payload->base = stack ? target_.base : -1;
        a.payload = std::move(payload);
        batch.actions.push_back(std::move(a));
        return true;
    }

    // Push(q1, q2, o, p1, p2): the disk approaches from behind o, closes the gap, and pushes o in a
    // straight line; o keeps its orientation. The path is checked against the fixtures with o
    // carried rigidly (the contact offset is constant along a straight push).
    bool push(SamplerContext& ctx, const geometry::Pose& p1, ValueId p1v, const geometry::Pose& p2,
              SampleBatch& batch) {
        ManipulationDomain& dom = d();
        const ManipulationWorld& wo = w();
        Eigen::Vector3d delta = p2.translation() - p1.translation();
        delta.z() = 0;
        const double dist = delta.norm();
        if (dist < 1e-4) return false;
        const Eigen::Vector3d dir = delta / dist;
        const double reach = objectReach(p1, dir);
        const double contact = pusherRadius() + reach + kPushContactGap;
        const double toolZ = wo.toolPose(wo.homeConfiguration()).translation().z();
        auto toolAt = [&](const Eigen::Vector3d& c) {
            geometry::Pose t = geometry::Pose::Identity();
            t.translation() = Eigen::Vector3d(c.x(), c.y(), toolZ);
            return t;
        };
        const auto q1 =
            dom.solveIk(toolAt(p1.translation() - dir * (contact + wo.settings().pushStandoff)),
                        ctx.rng, ctx.control);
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
    bool pushAction(const planner::State& s, planner::SampleBatch& batch,
                    const std::vector<Eigen::VectorXd>& path, const collision::Attachment& att,
                    ValueId p1v, const geometry::Pose& p2, std::vector<geometry::Pose> objectPath) {
        ManipulationDomain& dom = d();
        const ManipulationWorld& wo = w();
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
        const ValueId endValue =
            target_.kind == Target::Kind::ExactPose && geometry::approxEqual(end, p2, 1e-9, 1e-9)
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
        a.name = callName("Push", {qt.label(q1v), qt.label(q2v), wo.object(object_).id,
                                   pt.label(p1v), pt.label(endValue)});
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

    bool pushes() const { return w().pushesObject(object_); }

    // How far the object reaches from its centre along -dir (its support in the local frame).
    double objectReach(const geometry::Pose& p1, const Eigen::Vector3d& dir) const {
        const ManipulationWorld& wo = w();
        const Eigen::Vector3d local = p1.linear().transpose() * dir;
        const Eigen::AlignedBox3d b = wo.objectShape(object_).localBounds();
        const geometry::ShapeKind kind = wo.objectShape(object_).kind;
        return kind == geometry::ShapeKind::Cylinder || kind == geometry::ShapeKind::Sphere
                   ? wo.objectShape(object_).radius
                   : std::abs(local.x()) * b.max().x() + std::abs(local.y()) * b.max().y();
    }

    // Push(q1, q2, o, p1, p2) with the hand of a prehensile robot, for an object no grasp fits:
    // the tool points down with its x axis along the push, the lowest point of the hand
    // kHandPushClearance above the object's bottom; the hand shapes at the object's height lead by
    // their extent along x. The hand comes down at a standoff behind the object (the Move to q1),
    // closes the gap, then pushes along a straight line in the workspace: a chain of IK
    // solutions every kHandPushStep, each seeded from the one before (an arm's joint-space
    // interpolation between far-apart solutions is no straight line), the object carried rigidly.
    // Every segment is collision-checked against the fixtures (the object included), and the
    // other objects enter as CollisionFree on the approach's and the push's sweeps.
    bool handPush(SamplerContext& ctx, const geometry::Pose& p1, ValueId p1v,
                  const geometry::Pose& p2, SampleBatch& batch) {
        ManipulationDomain& dom = d();
        const ManipulationWorld& wo = w();
        Eigen::Vector3d delta = p2.translation() - p1.translation();
        delta.z() = 0;
        const double dist = delta.norm();
        if (dist < 1e-4) return false;
        const Eigen::Vector3d dir = delta / dist;
        const Eigen::AlignedBox3d ob = wo.objectShape(object_).worldBounds(p1);
        const double bottom = ob.min().z(), top = ob.max().z();
        double tip = -1e9;
        for (const Eigen::AlignedBox3d& b : wo.handBoxes()) tip = std::max(tip, b.max().z());
        // Tool z points down: a hand point at tool depth z is at world height toolZ - z.
        const double toolZ = bottom + kHandPushClearance + tip;
        double front = -1e9;
        for (const Eigen::AlignedBox3d& b : wo.handBoxes()) {
            if (toolZ - b.min().z() < bottom || toolZ - b.max().z() > top) continue;
            front = std::max(front, b.max().x());
        }
        if (front < -1e8) {
            batch.stats.reject("the hand cannot reach the object's height");
            return false;
        }
        const double contact = objectReach(p1, dir) + front + kPushContactGap;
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
            if (!r.solved() || (r.q - seed).cwiseAbs().maxCoeff() > kHandPushMaxJointStep)
                return std::nullopt;
            return r.q;
        };
        const Eigen::Vector3d c0 = p1.translation() - dir * contact;
        const auto q1 =
            dom.solveIk(toolAt(c0 - dir * wo.settings().pushStandoff), ctx.rng, ctx.control);
        if (!q1) {
            batch.stats.reject("no IK solution");
            return false;
        }
        std::vector<Eigen::VectorXd> path{*q1};
        const int steps = std::max(1, static_cast<int>(std::ceil(dist / kHandPushStep)));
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
        for (size_t k = 2; k < path.size(); ++k)
            objectPath.push_back(wo.toolPose(path[k]) * att.grasp);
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

    double pusherRadius() const {
        double r = 0.0;
        for (const robot::Link& link : w().robot().links()) {
            for (const robot::CollisionShape& c : link.collision) {
                const geometry::Shape& s = c.shape;
                if (s.kind == geometry::ShapeKind::Cylinder ||
                    s.kind == geometry::ShapeKind::Sphere ||
                    s.kind == geometry::ShapeKind::Capsule) {
                    r = std::max(r, s.radius);
                } else {
                    r = std::max(r, 0.5 * s.localBounds().sizes().head<2>().norm());
                }
            }
        }
        return r;
    }

    int object_;
    Target target_;
    std::set<std::pair<ValueId, ValueId>> offered_;
    std::vector<int> others_;  // the other motions this call must prefer to clear (clearRequests)
    size_t rotation_ = 0;
};

// SweepClear(τ): moves the covered objects that stand in τ's sweep in the state out of it (each as
// CollisionFree(o, τ)'s sampler would). In the relaxation one such relocation achieves the
// condition (the samplers' achievers are linked to what they serve), like the per-object
// conditions of the others.
class SweepClearSampler final : public DomainSampler {
  public:
    SweepClearSampler(std::shared_ptr<ManipulationDomain> domain, int motion,
                      std::vector<int> objects)
        : DomainSampler(std::move(domain)), motion_(motion), objects_(std::move(objects)) {}
    std::string name() const override { return "sweep-clear"; }
    SampleBatch draw(SamplerContext& ctx) override {
        SampleBatch batch;
        const ManipulationDomain& dom = d();
        for (int o : objects_) {
            if (ctx.control.shouldStop()) break;
            if (dom.poseClearOf(motion_, o, ctx.state[dom.layout().pose[static_cast<size_t>(o)]]))
                continue;
            auto& sampler = perObject_[o];
            if (!sampler) {
                Target t;
                t.kind = Target::Kind::OutOfSweep;
                t.motion = motion_;
                sampler = std::make_unique<RelocateSampler>(domain_, o, t);
            }
            SampleBatch b = sampler->next(ctx);
            batch.stats.merge(b.stats);
            for (Action& a : b.actions) batch.actions.push_back(std::move(a));
        }
        return batch;
    }

  private:
    int motion_;
    std::vector<int> objects_;
    std::map<int, std::unique_ptr<RelocateSampler>> perObject_;
};

// holding = none: put down whatever the state holds, near the hand.
class PutDownSampler final : public DomainSampler {
  public:
    explicit PutDownSampler(std::shared_ptr<ManipulationDomain> domain) : DomainSampler(domain) {
        for (int o = 0; o < w().objectCount(); ++o) {
            Target t;
            t.kind = Target::Kind::PutDown;
            perObject_.push_back(std::make_unique<RelocateSampler>(domain, o, t));
        }
    }
    std::string name() const override { return "put-down"; }
    SampleBatch draw(SamplerContext& ctx) override {
        const int held = d().heldObject(ctx.state);
        if (held < 0) return {};
        return perObject_[static_cast<size_t>(held)]->next(ctx);
    }

  private:
    std::vector<std::unique_ptr<RelocateSampler>> perObject_;
};

// cleaned(o) = yes / cooked(o) = yes: Clean(o) in a sink region, Cook(o) in a stove region (of a
// clean object). Discrete: one batch with every such action, then exhausted.
class AttributeSampler final : public DomainSampler {
  public:
    AttributeSampler(std::shared_ptr<ManipulationDomain> domain, int object, bool cook)
        : DomainSampler(std::move(domain)), object_(object), cook_(cook) {}
    std::string name() const override { return cook_ ? "cook" : "clean"; }
    SampleBatch draw(SamplerContext&) override {
        SampleBatch batch;
        batch.status = planner::SampleStatus::Exhausted;
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const auto role = cook_ ? scene::RegionRole::Stove : scene::RegionRole::Sink;
        for (size_t r = 0; r < w().scene().regions.size(); ++r) {
            if (w().scene().regions[r].role != role) continue;
            Action a;
            a.actionTemplate = cook_ ? l.cook : l.clean;
            a.name = callName(cook_ ? "Cook" : "Clean",
                              {w().object(object_).id, w().scene().regions[r].id});
            a.args = {object_, static_cast<std::int64_t>(r)};
            a.preconditions = {dom.inRegion(object_, static_cast<int>(r))};
            if (cook_) a.preconditions.push_back(dom.attribute(l.cleaned, object_));
            a.effects = {{(cook_ ? l.cooked : l.cleaned)[static_cast<size_t>(object_)], l.yes}};
            auto payload = std::make_shared<ManipulationPayload>();
            payload->kind = cook_ ? ManipulationActionKind::Cook : ManipulationActionKind::Clean;
            payload->object = object_;
            payload->region = static_cast<int>(r);
            a.payload = std::move(payload);
            batch.actions.push_back(std::move(a));
        }
        batch.stats.accept(static_cast<std::int64_t>(batch.actions.size()));
        return batch;
    }

  private:
    int object_;
    bool cook_;
};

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
            if (eq.var() == l.config) return std::make_unique<MotionSampler>(dom, eq.value());
            if (eq.var() == l.holding) {
                if (eq.value() == l.holdingNone)
                    return w.isPusher() ? nullptr : std::make_unique<PutDownSampler>(dom);
                const int o = indexOf(l.holdingObject, eq.value());
                return w.isPusher() ? nullptr : std::make_unique<PickSampler>(dom, o, kNoId);
            }
            if (eq.var() == l.grasp) {
                if (eq.value() == l.graspNone || w.isPusher()) return nullptr;
                return std::make_unique<PickSampler>(dom, dom->grasp(eq.value()).object,
                                                     eq.value());
            }
            if (const int o = indexOf(l.pose, eq.var()); o >= 0) {
                if (eq.value() == l.poseHeld[static_cast<size_t>(o)]) {
                    return w.isPusher() ? nullptr : std::make_unique<PickSampler>(dom, o, kNoId);
                }
                Target t;
                t.kind = Target::Kind::ExactPose;
                t.pose = eq.value();
                return std::make_unique<RelocateSampler>(dom, o, t);
            }
            if (eq.value() != l.yes) return nullptr;
            if (const int o = indexOf(l.cleaned, eq.var()); o >= 0)
                return std::make_unique<AttributeSampler>(dom, o, false);
            if (const int o = indexOf(l.cooked, eq.var()); o >= 0)
                return std::make_unique<AttributeSampler>(dom, o, true);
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
                               return std::make_unique<RelocateSampler>(dom, k.object(), t);
                           });
    problem.samplers().add("On",
                           [owner](ConstraintId, const planner::Constraint& c,
                                   const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
                               const std::shared_ptr<ManipulationDomain>& dom = owner;
                               const auto& k = static_cast<const OnConstraint&>(c);
                               Target t;
                               if (k.baseObject() >= 0) {
                                   if (dom->world().isPusher()) return nullptr;
                                   t.kind = Target::Kind::OnObject;
                                   t.base = k.baseObject();
                               } else {
                                   t.kind = Target::Kind::FixtureTop;
                                   t.fixture = k.fixture();
                               }
                               return std::make_unique<RelocateSampler>(dom, k.object(), t);
                           });
    problem.samplers().add("CollisionFree",
                           [owner](ConstraintId, const planner::Constraint& c,
                                   const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
                               const std::shared_ptr<ManipulationDomain>& dom = owner;
                               const auto& k = static_cast<const CollisionFreeConstraint&>(c);
                               Target t;
                               t.kind = Target::Kind::OutOfSweep;
                               t.motion = k.motion();
                               return std::make_unique<RelocateSampler>(dom, k.object(), t);
                           });
    problem.samplers().add("SweepClear",
                           [owner](ConstraintId, const planner::Constraint& c,
                                   const planner::Problem&) -> std::unique_ptr<planner::Sampler> {
                               const auto& k = static_cast<const SweepClearConstraint&>(c);
                               return std::make_unique<SweepClearSampler>(owner, k.motion(),
                                                                          k.objects());
                           });
}

}  // namespace hbf::manipulation
