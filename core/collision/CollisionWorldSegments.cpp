// CollisionWorld's segment checks with a clearance bound (checkSegment, checkSegmentSamples).
//
// Every pair of bodies that could collide along the segment (robot shape or held object against a
// fixture, an object, or another robot shape) keeps the segment parameter up to which it is proven
// apart: at a tested sample t with clearance c (a lower bound on their distance) and a bound v on
// how fast they approach, they cannot meet before t + c / v. A pair is only looked at again once a
// tested sample reaches that time, and the next sample tested is the earliest such time over all
// pairs. Pairs are grouped by the body they test against, so a group whose pairs are all asleep
// costs one comparison per tested sample. Shapes are placed only when a pair needs them.

#include "collision/CollisionWorld.h"

#include "collision/BulletShape.h"
#include "collision/CollisionWorldParts.h"
#include "collision/PairTest.h"
#include "collision/Tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hbf::collision {

struct CollisionWorld::SegmentScratch {
    // A side of a pair: robot element index, or -1 for the held object.
    struct Pair {
        int robot;  // element index, or -1: the held object
        int other;  // Fixture/Object: index into bodies; Self: element index (-1: the held object)
        double speed = 0.0;
        double awake = 0.0;  // proven apart for t < awake
        bool seen = false;   // looked at on this segment already
    };
    struct Group {
        bool self = false;
        const PlacedShape* body = nullptr;  // fixture or object (not for the self group)
        btVector3 lo, hi;
        int begin = 0, end = 0;  // its pairs
        double awake = 0.0;      // min over its pairs
        int object = -1;         // the object's index (objects only)
    };
    std::vector<PlacedShape> objectShapes;
    std::vector<Group> groups;
    std::vector<Pair> pairs;
    std::vector<char> placed;                     // per element at the current sample
    std::vector<geometry::Pose> between;          // link poses at a point between samples
    Eigen::VectorXd qm;                           // that point
    std::vector<std::pair<double, double>> gaps;  // stretches still to bisect
    std::vector<double> rates;                    // per joint, for the held object
};

namespace {

// Box distances are of float boxes: take off a micrometre for their round-off.
constexpr double kRound = 1e-6;
constexpr double kNever = std::numeric_limits<double>::infinity();

// Squared distance between two boxes (0 when they overlap).
double boxDistance2(const btVector3& lo1, const btVector3& hi1, const btVector3& lo2,
                    const btVector3& hi2) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double gap = std::max(double(lo1[k] - hi2[k]), double(lo2[k] - hi1[k]));
        if (gap > 0.0) d2 += gap * gap;
    }
    return d2;
}

// A point or segment core's ends in the world, when it is one.
bool segmentCore(const ConvexCore& c, const Eigen::Isometry3d& pose, Eigen::Vector3d& p,
                 Eigen::Vector3d& q) {
    if (c.kind == ConvexCore::Kind::Point) {
        p = q = pose.translation();
        return true;
    }
    if (c.kind != ConvexCore::Kind::Segment) return false;
    const Eigen::Vector3d axis = pose.linear().col(2) * c.half.z();
    p = pose.translation() - axis;
    q = pose.translation() + axis;
    return true;
}

// A lower bound on the distance between two shapes known not to penetrate: their convex cores'
// distance less the rounding, less a safety for the rounded box corners (the box–box verdict is
// Bullet's, on the exact boxes) and round-off; 0 for a triangle mesh.
double coreClearance(const PlacedShape& a, const PlacedShape& b, double safety) {
    if (a.shape->kind() == BulletShapeKind::Concave || b.shape->kind() == BulletShapeKind::Concave)
        return 0.0;
    const ConvexCore& ca = a.shape->core();
    const ConvexCore& cb = b.shape->core();
    // Spheres and capsules (most robot shapes): their cores' distance in closed form.
    Eigen::Vector3d p1, q1, p2, q2;
    const double cores = segmentCore(ca, a.pose, p1, q1) && segmentCore(cb, b.pose, p2, q2)
                             ? segmentDistance(p1, q1, p2, q2)
                             : coreDistance({&ca, &a.pose}, {&cb, &b.pose});
    return std::max(0.0, cores - ca.rounding - cb.rounding - safety);
}

}  // namespace

// One checkSegmentSamples call on the straight segment a-b of `steps` steps: the pairs that may
// meet along it, their speed bounds, and the tests that advance them sample by sample.
class CollisionWorld::SegmentRun {
  public:
    SegmentRun(const CollisionWorld& world, SegmentScratch& g, const Eigen::VectorXd& a,
               const Eigen::VectorXd& b, const std::optional<Attachment>& held, int steps)
        : w_(world),
          robot_(*world.robot_),
          g_(g),
          s_(threadScratch()),
          a_(a),
          b_(b),
          held_(held),
          steps_(steps),
          n_(world.robotElements_.size()),
          dof_(std::size_t(robot_.dof())),
          bounded_(!world.elementMovedBy_.empty()),
          dq_((b - a).cwiseAbs()),
          safety_(2.0 * world.options_.margin + kRound),
          floor_(1.0 / (double(tuning::kGrazeSubdivisions) * steps)) {
        opt_.tolerance = world.options_.tolerance;
        if (held_ && bounded_) prepareHeldRates();
    }

    // The pairs, grouped by the body on the other side; false when there is nothing to test.
    bool addPairs(std::span<const ObjectPlacement> objects, bool withFixtures) {
        g_.groups.clear();
        g_.pairs.clear();
        g_.objectShapes.clear();
        g_.objectShapes.reserve(objects.size());
        if (withFixtures) {
            for (const Fixture& fx : w_.fixtures_) addBodyGroup(&fx.placed, fx.lo, fx.hi, true, -1);
            addSelfGroup();
        }
        const int heldObject = held_ ? held_->object : -1;
        for (const ObjectPlacement& p : objects) {
            if (p.object == heldObject) continue;
            g_.objectShapes.emplace_back(*w_.objects_[std::size_t(p.object)].shape, p.pose);
            const PlacedShape& placed = g_.objectShapes.back();
            btVector3 lo, hi;
            placed.shape->aabb(placed.transform, lo, hi);
            addBodyGroup(&placed, lo, hi, false, p.object);
        }
        return !g_.groups.empty();
    }

    // Samples first..last in order, each tested or proven free; stops at the first hit.
    void run(int first, int last, SegmentCheck& out) {
        g_.placed.assign(n_, 0);
        s_.elements.resize(n_);
        s_.elementLo.resize(n_);
        s_.elementHi.resize(n_);
        s_.heldShape = held_ ? w_.objects_[std::size_t(held_->object)].shape.get() : nullptr;
        s_.heldObject = held_ ? held_->object : -1;
        const double horizon = double(tuning::kSegmentRecheckHorizon) / steps_;
        Eigen::VectorXd q(a_.size());
        for (int k = first; k <= last;) {
            const double t = double(k) / steps_;
            if (k == 0)
                q = a_;
            else if (k == steps_)
                q = b_;
            else
                q = a_ + (b_ - a_) * t;
            w_.queries_->fetch_add(1, std::memory_order_relaxed);
            ++out.tested;
            robot_.linkPoses(q, s_.linkPoses);
            std::fill(g_.placed.begin(), g_.placed.end(), 0);
            heldPlaced_ = false;
            double next = kNever;
            if (testDuePairs(t, t + horizon, next)) {
                out.free = false;
                out.hitSample = k;
                return;
            }
            // Samples before `next` are proven free: test the first one at or after it.
            const double after = std::ceil(next * steps_ * (1.0 - 1e-12));
            if (!(after <= double(last))) break;
            k = std::max(k + 1, int(after));
        }
    }

  private:
    using Pair = SegmentScratch::Pair;
    using Group = SegmentScratch::Group;

    // The held object's speed bound per unit of each joint, from its farthest point from the tool
    // link's origin.
    void prepareHeldRates() {
        btVector3 lo, hi;
        btTransform identity;
        identity.setIdentity();
        w_.objects_[std::size_t(held_->object)].shape->aabb(identity, lo, hi);
        double extent = 0.0;
        for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3d c((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                                    (k & 4) ? hi.z() : lo.z());
            extent = std::max(extent, (held_->grasp * c).norm());
        }
        extent += 1e-6;
        const auto tool = std::size_t(robot_.toolLink);
        heldMask_ = robot_.movedBy[tool];
        g_.rates.resize(dof_);
        for (std::size_t j = 0; j < dof_; ++j)
            g_.rates[j] = robot_.pointRate(int(tool), int(j), extent);
    }

    // Speed bounds along this segment, per unit of its parameter t in [0, 1].
    double speedOver(const double* rates, std::uint64_t mask) const {
        double v = 0.0;
        for (std::size_t j = 0; j < dof_; ++j)
            if ((mask >> j) & 1) v += rates[j] * dq_[Eigen::Index(j)];
        return v;
    }
    const double* rateOf(int robot) const {
        return robot >= 0 ? &w_.elementRates_[std::size_t(robot) * dof_] : g_.rates.data();
    }
    std::uint64_t maskOf(int robot) const {
        return robot >= 0 ? w_.elementMovedBy_[std::size_t(robot)] : heldMask_;
    }
    // Against a fixed body: every joint that moves the robot side counts.
    double absoluteSpeed(int robot) const {
        return bounded_ ? speedOver(rateOf(robot), maskOf(robot)) : 0.0;
    }
    // Two robot sides: joints that move both move them rigidly together.
    double relativeSpeed(int r1, int r2) const {
        if (!bounded_) return 0.0;
        const std::uint64_t own = maskOf(r1) ^ maskOf(r2);
        return speedOver(rateOf(r1), own & maskOf(r1)) + speedOver(rateOf(r2), own & maskOf(r2));
    }

    // Every robot shape (but static links against fixtures) and the held object against one body.
    void addBodyGroup(const PlacedShape* body, const btVector3& lo, const btVector3& hi,
                      bool fixture, int object) {
        Group grp;
        grp.body = body;
        grp.lo = lo;
        grp.hi = hi;
        grp.object = object;
        grp.begin = int(g_.pairs.size());
        for (std::size_t i = 0; i < n_; ++i)
            if (!fixture || !w_.elementIsStatic_[i])
                g_.pairs.push_back({int(i), -1, absoluteSpeed(int(i)), 0.0});
        if (held_) g_.pairs.push_back({-1, -1, absoluteSpeed(-1), 0.0});
        grp.end = int(g_.pairs.size());
        g_.groups.push_back(grp);
    }

    // The self-collision pairs, and the held object against the links that are not the hand.
    void addSelfGroup() {
        Group self;
        self.self = true;
        self.begin = int(g_.pairs.size());
        for (const auto& [i, k] : w_.selfPairs_)
            g_.pairs.push_back({i, k, relativeSpeed(i, k), 0.0});
        if (held_)
            for (std::size_t i = 0; i < n_; ++i)
                if (!w_.elementTouchesHeld_[i])
                    g_.pairs.push_back({-1, int(i), relativeSpeed(-1, int(i)), 0.0});
        self.end = int(g_.pairs.size());
        g_.groups.push_back(self);
    }

    // A robot side placed at the current sample, placed on first use.
    const PlacedShape& element(int robot) {
        if (robot < 0) {
            if (!heldPlaced_) {
                geometry::compose(s_.linkPoses[std::size_t(robot_.toolLink)], held_->grasp,
                                  s_.held.pose);
                s_.held.shape = s_.heldShape;
                s_.held.transform = toBullet(s_.held.pose);
                s_.heldShape->aabb(s_.held.transform, s_.heldLo, s_.heldHi);
                heldPlaced_ = true;
            }
            return s_.held;
        }
        const auto i = std::size_t(robot);
        if (!g_.placed[i]) {
            const RobotElement& e = w_.robotElements_[i];
            PlacedShape& placed = s_.elements[i];
            placed.shape = e.shape.get();
            geometry::compose(s_.linkPoses[std::size_t(e.link)], e.origin, placed.pose);
            placed.transform = toBullet(placed.pose);
            e.shape->aabb(placed.transform, s_.elementLo[i], s_.elementHi[i]);
            g_.placed[i] = 1;
        }
        return s_.elements[i];
    }
    const btVector3& lo(int robot) const {
        return robot < 0 ? s_.heldLo : s_.elementLo[std::size_t(robot)];
    }
    const btVector3& hi(int robot) const {
        return robot < 0 ? s_.heldHi : s_.elementHi[std::size_t(robot)];
    }

    // The clearance of two placed shapes, or -1 when they penetrate.
    double clearanceOf(const PlacedShape& r, const btVector3& rlo, const btVector3& rhi,
                       const PlacedShape& o, const btVector3& olo, const btVector3& ohi,
                       double speed) const {
        const double d2 = boxDistance2(rlo, rhi, olo, ohi);
        if (d2 > 0.0) return std::max(0.0, std::sqrt(d2) - kRound);
        if (shapesPenetrate(r, o, opt_)) return -1.0;
        return bounded_ && speed > 0.0 ? coreClearance(r, o, safety_) : 0.0;
    }

    // A robot side placed at the link poses of the point between samples (g_.between).
    void placeBetween(int robot, PlacedShape& out, btVector3& olo, btVector3& ohi) const {
        const BulletShape* shape =
            robot < 0 ? s_.heldShape : w_.robotElements_[std::size_t(robot)].shape.get();
        const geometry::Pose& link = g_.between[std::size_t(
            robot < 0 ? robot_.toolLink : w_.robotElements_[std::size_t(robot)].link)];
        out.shape = shape;
        geometry::compose(link,
                          robot < 0 ? held_->grasp : w_.robotElements_[std::size_t(robot)].origin,
                          out.pose);
        out.transform = toBullet(out.pose);
        shape->aabb(out.transform, olo, ohi);
    }

    // Between two samples where a pair is apart, the gap its clearances do not cover (it came
    // within a step of touching) is looked at by bisection down to floor_, so a graze between two
    // samples is found (the plan validator samples denser than the segment). True when the pair
    // collides somewhere in (from, to), both ends free: depth first, the earlier half first, on a
    // reused stack (this runs inside every segment check).
    bool grazes(const Pair& p, const Group& grp, double from, double to) {
        g_.gaps.clear();
        g_.gaps.emplace_back(from, to);
        while (!g_.gaps.empty()) {
            const auto [lo1, hi1] = g_.gaps.back();
            g_.gaps.pop_back();
            if (hi1 - lo1 < floor_) continue;
            const double tm = 0.5 * (lo1 + hi1);
            g_.qm = a_ + (b_ - a_) * tm;
            w_.queries_->fetch_add(1, std::memory_order_relaxed);
            robot_.linkPoses(g_.qm, g_.between);
            placeBetween(p.robot, sideA_, aLo_, aHi_);
            double c;
            if (grp.self) {
                placeBetween(p.other, sideB_, bLo_, bHi_);
                c = clearanceOf(sideA_, aLo_, aHi_, sideB_, bLo_, bHi_, p.speed);
            } else {
                c = clearanceOf(sideA_, aLo_, aHi_, *grp.body, grp.lo, grp.hi, p.speed);
            }
            if (c < 0.0) return true;
            const double reach = c / p.speed;
            g_.gaps.emplace_back(tm + reach, hi1);  // looked at after the earlier half
            g_.gaps.emplace_back(lo1, tm - reach);
        }
        return false;
    }

    // Tests one pair at t: true when it penetrates here or in the gap since it was last proven
    // apart; otherwise sets when it next needs a look.
    bool testPair(Pair& p, const Group& grp, const PlacedShape& other, const btVector3& olo,
                  const btVector3& ohi, double t) {
        const PlacedShape& r = element(p.robot);
        const double clearance = clearanceOf(r, lo(p.robot), hi(p.robot), other, olo, ohi, p.speed);
        if (clearance < 0.0) return true;
        if (bounded_ && p.speed > 0.0 && p.seen && p.awake < t - clearance / p.speed &&
            grazes(p, grp, p.awake, t - clearance / p.speed))
            return true;
        p.seen = true;
        if (!bounded_)
            p.awake = t;  // look again at the next sample
        else if (p.speed <= 0.0)
            p.awake = kNever;
        else
            p.awake = t + clearance / p.speed;
        return false;
    }

    // Tests, at sample t, every pair due before `due`: pairs due soon are looked at again now,
    // while the robot is placed here, since a fresh clearance usually lets them sleep longer than
    // the one they were given earlier. True on a hit; otherwise `next` is the earliest wake-up of
    // all pairs.
    bool testDuePairs(double t, double due, double& next) {
        for (Group& grp : g_.groups) {
            if (due < grp.awake) {
                next = std::min(next, grp.awake);
                continue;
            }
            double awake = kNever;
            for (int pi = grp.begin; pi < grp.end; ++pi) {
                Pair& p = g_.pairs[std::size_t(pi)];
                if (due < p.awake) {
                    awake = std::min(awake, p.awake);
                    continue;
                }
                bool hit;
                if (grp.self) {
                    const PlacedShape& other = element(p.other);
                    hit = testPair(p, grp, other, lo(p.other), hi(p.other), t);
                } else {
                    hit = testPair(p, grp, *grp.body, grp.lo, grp.hi, t);
                }
                if (hit) return true;
                awake = std::min(awake, p.awake);
            }
            grp.awake = awake;
            next = std::min(next, awake);
        }
        return false;
    }

    const CollisionWorld& w_;
    const RobotGeometry& robot_;
    SegmentScratch& g_;
    Scratch& s_;
    const Eigen::VectorXd& a_;
    const Eigen::VectorXd& b_;
    const std::optional<Attachment>& held_;
    const int steps_;
    const std::size_t n_;
    const std::size_t dof_;
    const bool bounded_;
    const Eigen::VectorXd dq_;
    const double safety_;
    const double floor_;
    PairTestOptions opt_;
    std::uint64_t heldMask_ = 0;
    bool heldPlaced_ = false;
    PlacedShape sideA_, sideB_;
    btVector3 aLo_, aHi_, bLo_, bHi_;
};

SegmentCheck CollisionWorld::checkSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                          const std::optional<Attachment>& held,
                                          std::span<const ObjectPlacement> objects,
                                          double resolution, bool withFixtures,
                                          bool interiorOnly) const {
    if (!interiorOnly)
        return checkSegmentSamples(a, b, held, objects, resolution, withFixtures, 0,
                                   std::numeric_limits<int>::max());
    return checkSegmentSamples(a, b, held, objects, resolution, withFixtures, 1, -1);
}

void CollisionWorld::requireSegmentQuery(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                         const std::optional<Attachment>& held,
                                         std::span<const ObjectPlacement> objects,
                                         double resolution) const {
    requireRobot("checkSegment");
    if (!(resolution > 0.0))
        throw std::invalid_argument(
            "CollisionWorld::checkSegment: resolution must be positive, got " +
            std::to_string(resolution));
    if (a.size() != robot_->dof() || b.size() != robot_->dof())
        throw std::invalid_argument("CollisionWorld::checkSegment: configurations have " +
                                    std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                                    " entries, robot '" + robot_->name + "' has " +
                                    std::to_string(robot_->dof()) + " joints");
    if (held) {
        requireObject(held->object, "held object");
        if (robot_->toolLink < 0)
            throw std::logic_error("robot '" + robot_->name +
                                   "' has no tool link to hold an object");
    }
    for (const ObjectPlacement& p : objects) requireObject(p.object, "checkSegment");
}

SegmentCheck CollisionWorld::checkSegmentSamples(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                                 const std::optional<Attachment>& held,
                                                 std::span<const ObjectPlacement> objects,
                                                 double resolution, bool withFixtures,
                                                 int firstSample, int lastSample) const {
    requireSegmentQuery(a, b, held, objects, resolution);
    const int steps = std::max(1, int(std::ceil((b - a).norm() / resolution)));
    SegmentCheck out;
    // lastSample -1: up to the last interior sample.
    const int first = std::max(0, firstSample);
    const int last = lastSample < 0 ? steps - 1 : std::min(steps, lastSample);
    out.samples = std::max(0, last - first + 1);
    if (out.samples == 0) return out;

    thread_local SegmentScratch scratch;
    SegmentRun run(*this, scratch, a, b, held, steps);
    if (!run.addPairs(objects, withFixtures)) return out;  // nothing to test against
    run.run(first, last, out);
    return out;
}

}  // namespace hbf::collision
