#include "manipulation/MotionStrategies.h"

#include "manipulation/ManipulationDomain.h"
#include "manipulation/PathChecks.h"
#include "planner/model/Control.h"
#include "planner/model/Sampler.h"
#include "util/Random.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <vector>

namespace hbf::manipulation {

using planner::SamplerContext;

namespace {

using Path = std::vector<Eigen::VectorXd>;

// A joint axis whose z component exceeds this is vertical (a unit vector within 8 degrees of z).
constexpr double kVerticalAxis = 0.99;
using Objects = std::span<const collision::ObjectPlacement>;

// One motion query, and what the earlier strategies leave for the later ones.
struct MotionQuery {
    ManipulationDomain& d;
    SamplerContext& ctx;
    const Eigen::VectorXd& from;
    const Eigen::VectorXd& to;
    const std::optional<collision::Attachment>& held;
    // The movable objects the object-aware strategies avoid.
    std::vector<collision::ObjectPlacement> objects;
    // The ends' retreats (from .. raised, raised .. to), clear of the fixtures, once the
    // fixtures-only retreat strategy has found them: RRT-Connect then joins the raised ends.
    Path head, tail;
    std::string blocker;  // what a failed straight segment hit
    std::string why;      // why the last strategy failed, when that is worth reporting

    const ManipulationWorld& w() const { return d.world(); }
};

// What a strategy's path is checked against.
enum class Obstacles {
    FixturesAndObjects,  // the objects where they stand in the state too: no blockers
    FixturesOnly,        // the paper's way: the objects in the sweep become the motion's blockers
};

// Which robots a strategy serves.
enum class Robots {
    All,
    HandMovesStraight,  // a straight joint-space line moves the hand on a straight line
    Grasping,           // robots with a hand, which leave a grasp through its retreat
    Articulated,        // arms: a straight joint line out of a grasp swings the fingers sideways
};

bool serves(Robots r, const ManipulationWorld& w) {
    switch (r) {
        case Robots::All:
            return true;
        case Robots::HandMovesStraight:
            return !w.articulated();
        case Robots::Grasping:
            return w.canGrasp();
        case Robots::Articulated:
            return w.articulated();
    }
    return false;
}

// A random via point about `centre`: each joint moved by up to a share of its (capped) range.
Eigen::VectorXd randomVia(MotionQuery& q, const Eigen::VectorXd& centre) {
    const robot::RobotModel& robot = q.w().robot();
    const ManipulationParams& pm = q.w().params();
    Eigen::VectorXd via = centre;
    const Eigen::VectorXd range = robot.upperLimits() - robot.lowerLimits();
    for (int i = 0; i < via.size(); ++i)
        via[i] +=
            q.ctx.rng.uniform(-pm.viaSpread, pm.viaSpread) * std::min(range[i], pm.viaRangeCap);
    return robot.clampToLimits(via);
}

std::optional<Path> straight(MotionQuery& q, Objects objects) {
    if (segmentFree(q.w(), q.from, q.to, q.held, objects, &q.blocker)) return Path{q.from, q.to};
    return std::nullopt;
}

// Raise every prismatic vertical joint to its limit-clamped height above both ends.
std::optional<Path> lift(MotionQuery& q, Objects objects) {
    const robot::RobotModel& robot = q.w().robot();
    Eigen::VectorXd up1 = q.from, up2 = q.to;
    bool lifted = false;
    for (int i = 0; i < robot.dof(); ++i) {
        const robot::Joint& j = robot.joints()[static_cast<size_t>(robot.movableJoint(i))];
        if (j.type == robot::JointType::Prismatic && std::abs(j.axis.z()) > kVerticalAxis) {
            const double z = std::min(robot.upperLimits()[i],
                                      std::max(q.from[i], q.to[i]) + q.w().params().liftHeight);
            up1[i] = z;
            up2[i] = z;
            lifted = true;
        }
    }
    if (!lifted) return std::nullopt;
    Path cand{q.from, up1, up2, q.to};
    if (pathFree(q.w(), cand, q.held, objects)) return cand;
    return std::nullopt;
}

// Back the tool out along its approach axis, then up, at both ends (the way a hand leaves and
// enters a grasp: a side grasp under a roof must slide out before it can rise), then connect the
// two raised configurations, directly or through random via points.
std::optional<Path> retreatAndApproach(MotionQuery& q, Objects objects) {
    const auto& r1 = q.d.retreat(q.from, q.ctx.control);
    const auto& r2 = q.d.retreat(q.to, q.ctx.control);
    if (r1.empty() || r2.empty()) return std::nullopt;
    const Path cand{q.from, r1[0], r1[1], r2[1], r2[0], q.to};
    if (pathFree(q.w(), cand, q.held, objects)) return cand;
    for (int k = 0; k < q.w().params().retreatViaTries && !q.ctx.control.shouldStop(); ++k) {
        const Eigen::VectorXd via = randomVia(q, 0.5 * (r1[1] + r2[1]));
        const Path c2{q.from, r1[0], r1[1], via, r2[1], r2[0], q.to};
        if (pathFree(q.w(), c2, q.held, objects)) return c2;
    }
    return std::nullopt;
}

// Random via points about the middle of the two ends.
std::optional<Path> viaPoints(MotionQuery& q, Objects objects) {
    for (int k = 0; k < q.w().params().viaTries && !q.ctx.control.shouldStop(); ++k) {
        const Eigen::VectorXd via = randomVia(q, 0.5 * (q.from + q.to));
        Path cand{q.from, via, q.to};
        if (pathFree(q.w(), cand, q.held, objects)) return cand;
    }
    return std::nullopt;
}

// Against the fixtures only, an arm still leaves and enters through the ends' retreats when they
// are clear of the fixtures: a path that reaches a grasp any other way can sweep through the very
// object the grasp is for (or the one just released), a blocker no relocation can clear. Joined
// here by the straight segment; otherwise RRT-Connect joins the raised ends.
std::optional<Path> retreatsAgainstFixtures(MotionQuery& q, Objects) {
    const auto& r1 = q.d.retreat(q.from, q.ctx.control);
    const auto& r2 = q.d.retreat(q.to, q.ctx.control);
    if (r1.empty() || r2.empty()) return std::nullopt;
    Path h{q.from, r1[0], r1[1]}, t{r2[1], r2[0], q.to};
    if (!pathFree(q.w(), h, q.held, {}) || !pathFree(q.w(), t, q.held, {})) return std::nullopt;
    q.head = std::move(h);
    q.tail = std::move(t);
    if (!segmentFree(q.w(), q.head.back(), q.tail.front(), q.held, {})) return std::nullopt;
    Path path = q.head;
    path.insert(path.end(), q.tail.begin(), q.tail.end());
    return path;
}

std::optional<Path> straightAgainstFixtures(MotionQuery& q, Objects) {
    if (q.w().motionPlanner().isSegmentValid(q.from, q.to, q.held)) return Path{q.from, q.to};
    return std::nullopt;
}

// OMPL's RRT-Connect (seeded, cancellable, a budget of collision checks), between the raised ends
// of the retreats when the fixtures-only retreat strategy found them; its path is re-checked at
// the certified resolution.
std::optional<Path> rrtConnect(MotionQuery& q, Objects) {
    if (q.ctx.control.shouldStop()) return std::nullopt;
    DomainCounters& c = q.d.counters();
    c.add(c.rrtQueries);
    const bool viaRetreats = !q.head.empty();
    motion::MotionRequest req{viaRetreats ? q.head.back() : q.from,
                              viaRetreats ? q.tail.front() : q.to, q.held};
    const motion::MotionResult r =
        q.w().motionPlanner().plan(req, q.ctx.rng, [&q] { return q.ctx.control.shouldStop(); });
    if (r.solved() && pathFree(q.w(), r.trajectory.waypoints(), q.held, {})) {
        // Through the retreats: head and tail were checked already; they share their raised ends
        // with the planned part.
        Path path;
        const auto& planned = r.trajectory.waypoints();
        if (viaRetreats) path.assign(q.head.begin(), q.head.end() - 1);
        path.insert(path.end(), planned.begin(), planned.end());
        if (viaRetreats) path.insert(path.end(), q.tail.begin() + 1, q.tail.end());
        return path;
    }
    if (r.solved()) {
        q.why = "no motion found (RRT-Connect's path fails the certified check)";
    } else if (r.status == motion::MotionStatus::InvalidGoal ||
               r.status == motion::MotionStatus::InvalidStart) {
        q.why = "no motion found (" + r.message + ")";
    }
    return std::nullopt;
}

struct MotionStrategy {
    const char* name;
    Robots robots;
    Obstacles obstacles;
    std::optional<Path> (*run)(MotionQuery&, Objects);
};

// The motion strategies, cheapest first, tried in this order until one finds a path. An arm tries
// the retreats before the straight segment: a straight joint line out of a grasp swings the
// fingers sideways past the object just released, which can graze it between the certified
// samples (the validator, 4x denser, would then refuse the plan).
constexpr MotionStrategy kMotionStrategies[] = {
    {"straight", Robots::HandMovesStraight, Obstacles::FixturesAndObjects, straight},
    {"lift", Robots::All, Obstacles::FixturesAndObjects, lift},
    {"retreat and approach", Robots::Grasping, Obstacles::FixturesAndObjects, retreatAndApproach},
    {"straight", Robots::Articulated, Obstacles::FixturesAndObjects, straight},
    {"via points", Robots::All, Obstacles::FixturesAndObjects, viaPoints},
    {"retreats, fixtures only", Robots::Articulated, Obstacles::FixturesOnly,
     retreatsAgainstFixtures},
    {"straight, fixtures only", Robots::All, Obstacles::FixturesOnly, straightAgainstFixtures},
    {"RRT-Connect, fixtures only", Robots::All, Obstacles::FixturesOnly, rrtConnect},
};

int searchMotion(ManipulationDomain& d, SamplerContext& ctx, const Eigen::VectorXd& from,
                 const Eigen::VectorXd& to, const std::optional<collision::Attachment>& held,
                 std::string& why) {
    const ManipulationWorld& w = d.world();
    MotionQuery q{d, ctx, from, to, held, {}, {}, {}, {}, {}};
    // Objects the robot touches at either end must move anyway (their CollisionFree cannot hold):
    // avoid only the others, so the motion does not also sweep through an object that could stay.
    for (const auto& o : objectsIn(d, ctx.state, held ? held->object : -1)) {
        const auto one = std::span(&o, 1);
        if (!w.collision().robotCollidesWithObjects(from, held, one) &&
            !w.collision().robotCollidesWithObjects(to, held, one)) {
            q.objects.push_back(o);
        }
    }
    std::optional<Path> path;
    bool avoided = false;  // the path is free of q.objects too
    for (const MotionStrategy& s : kMotionStrategies) {
        if (!serves(s.robots, w)) continue;
        const bool withObjects = s.obstacles == Obstacles::FixturesAndObjects;
        path = s.run(q, withObjects ? Objects(q.objects) : Objects());
        if (path) {
            avoided = withObjects;
            break;
        }
    }
    if (!path) {
        why = q.why.empty() ? "no motion found" : q.why;
        return -1;
    }
    MotionRecord rec;
    rec.path = *path;
    rec.held = held;
    rec.moved = held ? held->object : -1;
    rec.sweeps.push_back(sweepOf(d, *path, held));
    std::vector<int> clear;
    if (avoided)
        for (const auto& o : q.objects) clear.push_back(o.object);
    return d.addMotion(std::move(rec), ctx.state, clear);
}

}  // namespace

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

}  // namespace hbf::manipulation
