#include "collision/CollisionWorld.h"

#include "collision/BulletShape.h"
#include "collision/PairTest.h"

#include <LinearMath/btAabbUtil2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hbf::collision {

const char* toString(BodyKind kind) {
    switch (kind) {
        case BodyKind::Fixture: return "fixture";
        case BodyKind::Object: return "object";
        case BodyKind::Link: return "link";
        case BodyKind::Held: return "held object";
    }
    return "?";
}

struct CollisionWorld::Fixture {
    Body body;
    PlacedShape placed;
    btVector3 lo, hi;
};

// Per-thread scratch: const queries write only here, so concurrent queries never share state.
struct CollisionWorld::Scratch {
    std::vector<geometry::Pose> linkPoses;
    std::vector<PlacedShape> elements;
    std::vector<btVector3> elementLo, elementHi;
    btVector3 robotLo, robotHi;
    const BulletShape* heldShape = nullptr;
    int heldObject = -1;
    PlacedShape held;
    btVector3 heldLo, heldHi;
};

namespace {

bool overlaps(const btVector3& lo1, const btVector3& hi1, const btVector3& lo2, const btVector3& hi2) {
    return TestAabbAgainstAabb2(lo1, hi1, lo2, hi2);
}

void sortUnique(std::vector<Contact>& contacts) {
    std::sort(contacts.begin(), contacts.end());
    contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
}

}  // namespace

CollisionWorld::Scratch& CollisionWorld::threadScratch() {
    thread_local Scratch scratch;
    return scratch;
}

CollisionWorld::CollisionWorld(CollisionOptions options) : options_(options) {
    if (!(options_.margin > 0.0) || options_.margin > 0.001)
        throw std::invalid_argument("CollisionOptions.margin must be in (0, 0.001] m, got " +
                                    std::to_string(options_.margin));
    if (!(options_.tolerance >= 0.0) || options_.tolerance >= options_.margin / 2)
        throw std::invalid_argument("CollisionOptions.tolerance must be in [0, margin / 2) = [0, " +
                                    std::to_string(options_.margin / 2) + ") m, got " +
                                    std::to_string(options_.tolerance));
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

int CollisionWorld::addFixture(std::string name, const geometry::Shape& shape, const geometry::Pose& pose) {
    Fixture f;
    f.body.name = std::move(name);
    try {
        f.body.shape = std::make_shared<const BulletShape>(shape, options_.margin, false);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("fixture '" + f.body.name + "': " + e.what());
    }
    f.placed = PlacedShape(*f.body.shape, pose);
    f.body.shape->aabb(f.placed.transform, f.lo, f.hi);
    fixtures_.push_back(std::move(f));
    return fixtureCount() - 1;
}

int CollisionWorld::addObject(std::string name, const geometry::Shape& shape) {
    Body b;
    b.name = std::move(name);
    try {
        b.shape = std::make_shared<const BulletShape>(shape, options_.margin, true);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("object '" + b.name + "': " + e.what());
    }
    objects_.push_back(std::move(b));
    return objectCount() - 1;
}

void CollisionWorld::setRobot(RobotGeometry robot) {
    robot.validate();
    std::vector<RobotElement> elements;
    for (const auto& ls : robot.shapes) {
        RobotElement e;
        e.link = ls.link;
        e.origin = ls.origin;
        try {
            e.shape = std::make_shared<const BulletShape>(ls.shape, options_.margin, true);
        } catch (const std::invalid_argument& ex) {
            throw std::invalid_argument("robot '" + robot.name + "' link '" +
                                        robot.linkNames[std::size_t(ls.link)] + "': " + ex.what());
        }
        elements.push_back(std::move(e));
    }
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < int(elements.size()); ++i)
        for (int j = i + 1; j < int(elements.size()); ++j) {
            const int a = elements[std::size_t(i)].link, b = elements[std::size_t(j)].link;
            if (a != b && !robot.isFiltered(a, b)) pairs.emplace_back(i, j);
        }
    std::vector<char> touches(elements.size(), 0);
    for (std::size_t i = 0; i < elements.size(); ++i)
        touches[i] = std::find(robot.handLinks.begin(), robot.handLinks.end(), elements[i].link) !=
                     robot.handLinks.end();
    std::vector<char> isStatic(elements.size(), 0);
    for (std::size_t i = 0; i < elements.size(); ++i)
        isStatic[i] = std::find(robot.staticLinks.begin(), robot.staticLinks.end(), elements[i].link) !=
                      robot.staticLinks.end();
    std::vector<std::uint64_t> movedBy;
    std::vector<double> rates;
    if (robot.hasMotionBounds()) {
        const auto dof = std::size_t(robot.dof());
        for (std::size_t i = 0; i < elements.size(); ++i) {
            const auto& ls = robot.shapes[i];
            // The farthest point of the shape (its local box) from the link's origin.
            const Eigen::AlignedBox3d box = ls.shape.localBounds();
            double extent = 0.0;
            for (int k = 0; k < 8; ++k)
                extent = std::max(extent,
                                  (ls.origin * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k))).norm());
            extent += options_.margin;
            const auto link = std::size_t(ls.link);
            movedBy.push_back(robot.movedBy[link]);
            for (std::size_t j = 0; j < dof; ++j) rates.push_back(robot.pointRate(ls.link, int(j), extent));
        }
    }
    elementMovedBy_ = std::move(movedBy);
    elementRates_ = std::move(rates);
    elementIsStatic_ = std::move(isStatic);
    robotElements_ = std::move(elements);
    selfPairs_ = std::move(pairs);
    elementTouchesHeld_ = std::move(touches);
    robot_ = std::move(robot);
}

int CollisionWorld::fixtureCount() const { return static_cast<int>(fixtures_.size()); }

const std::string& CollisionWorld::fixtureName(int fixture) const {
    if (fixture < 0 || fixture >= fixtureCount())
        throw std::out_of_range("no fixture with index " + std::to_string(fixture));
    return fixtures_[std::size_t(fixture)].body.name;
}

const std::string& CollisionWorld::objectName(int object) const { return objectBody(object).name; }

const CollisionWorld::Body& CollisionWorld::objectBody(int object) const {
    requireObject(object, "objectBody");
    return objects_[std::size_t(object)];
}

std::string CollisionWorld::bodyName(const BodyRef& body) const {
    switch (body.kind) {
        case BodyKind::Fixture: return fixtureName(body.index);
        case BodyKind::Object:
        case BodyKind::Held: return objectName(body.index);
        case BodyKind::Link:
            if (robot_ && body.index >= 0 && body.index < robot_->linkCount())
                return robot_->linkNames[std::size_t(body.index)];
            throw std::out_of_range("no robot link with index " + std::to_string(body.index));
    }
    return {};
}

const RobotGeometry& CollisionWorld::robot() const {
    requireRobot("robot");
    return *robot_;
}

void CollisionWorld::requireRobot(const char* query) const {
    if (!robot_) throw std::logic_error(std::string("CollisionWorld::") + query + ": no robot set");
}

void CollisionWorld::requireObject(int object, const char* query) const {
    if (object < 0 || object >= objectCount())
        throw std::out_of_range(std::string("CollisionWorld::") + query + ": no object with index " +
                                std::to_string(object) + " (the world has " + std::to_string(objectCount()) + ")");
}

void CollisionWorld::placeRobot(const Eigen::VectorXd& q, const std::optional<Attachment>& held, Scratch& s) const {
    if (q.size() != robot_->dof())
        throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " entries, robot '" +
                                    robot_->name + "' has " + std::to_string(robot_->dof()) + " joints");
    robot_->linkPoses(q, s.linkPoses);
    const std::size_t n = robotElements_.size();
    s.elements.resize(n);
    s.elementLo.resize(n);
    s.elementHi.resize(n);
    s.robotLo.setValue(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
    s.robotHi.setValue(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, -BT_LARGE_FLOAT);
    for (std::size_t i = 0; i < n; ++i) {
        const RobotElement& e = robotElements_[i];
        PlacedShape& placed = s.elements[i];
        placed.shape = e.shape.get();
        geometry::compose(s.linkPoses[std::size_t(e.link)], e.origin, placed.pose);
        placed.transform = toBullet(placed.pose);
        e.shape->aabb(s.elements[i].transform, s.elementLo[i], s.elementHi[i]);
        s.robotLo.setMin(s.elementLo[i]);
        s.robotHi.setMax(s.elementHi[i]);
    }
    s.heldShape = nullptr;
    s.heldObject = -1;
    if (held) {
        requireObject(held->object, "held object");
        if (robot_->toolLink < 0)
            throw std::logic_error("robot '" + robot_->name + "' has no tool link to hold an object");
        s.heldObject = held->object;
        s.heldShape = objects_[std::size_t(held->object)].shape.get();
        s.held = PlacedShape(*s.heldShape, s.linkPoses[std::size_t(robot_->toolLink)] * held->grasp);
        s.heldShape->aabb(s.held.transform, s.heldLo, s.heldHi);
        s.robotLo.setMin(s.heldLo);
        s.robotHi.setMax(s.heldHi);
    }
}

bool CollisionWorld::robotVsFixtures(Scratch& s, std::vector<Contact>* contacts) const {
    PairTestOptions opt;
    opt.tolerance = options_.tolerance;
    bool any = false;
    for (std::size_t f = 0; f < fixtures_.size(); ++f) {
        const Fixture& fx = fixtures_[f];
        if (!overlaps(s.robotLo, s.robotHi, fx.lo, fx.hi)) continue;
        for (std::size_t i = 0; i < robotElements_.size(); ++i) {
            if (elementIsStatic_[i] || !overlaps(s.elementLo[i], s.elementHi[i], fx.lo, fx.hi)) continue;
            if (shapesPenetrate(s.elements[i], fx.placed, opt)) {
                if (!contacts) return true;
                any = true;
                contacts->push_back({{BodyKind::Link, robotElements_[i].link}, {BodyKind::Fixture, int(f)}});
            }
        }
        if (s.heldShape && overlaps(s.heldLo, s.heldHi, fx.lo, fx.hi) &&
            shapesPenetrate(s.held, fx.placed, opt)) {
            if (!contacts) return true;
            any = true;
            contacts->push_back({{BodyKind::Held, s.heldObject}, {BodyKind::Fixture, int(f)}});
        }
    }
    return any;
}

bool CollisionWorld::robotVsSelf(Scratch& s, std::vector<Contact>* contacts) const {
    PairTestOptions opt;
    opt.tolerance = options_.tolerance;
    bool any = false;
    for (const auto& [i, j] : selfPairs_) {
        const auto a = std::size_t(i), b = std::size_t(j);
        if (!overlaps(s.elementLo[a], s.elementHi[a], s.elementLo[b], s.elementHi[b])) continue;
        if (shapesPenetrate(s.elements[a], s.elements[b], opt)) {
            if (!contacts) return true;
            any = true;
            int la = robotElements_[a].link, lb = robotElements_[b].link;
            if (la > lb) std::swap(la, lb);
            contacts->push_back({{BodyKind::Link, la}, {BodyKind::Link, lb}});
        }
    }
    if (s.heldShape) {
        for (std::size_t i = 0; i < robotElements_.size(); ++i) {
            if (elementTouchesHeld_[i]) continue;
            if (!overlaps(s.elementLo[i], s.elementHi[i], s.heldLo, s.heldHi)) continue;
            if (shapesPenetrate(s.elements[i], s.held, opt)) {
                if (!contacts) return true;
                any = true;
                contacts->push_back({{BodyKind::Held, s.heldObject}, {BodyKind::Link, robotElements_[i].link}});
            }
        }
    }
    return any;
}

bool CollisionWorld::robotVsObjects(Scratch& s, std::span<const ObjectPlacement> objects, int heldObject,
                                    std::vector<Contact>* contacts) const {
    PairTestOptions opt;
    opt.tolerance = options_.tolerance;
    bool any = false;
    for (const ObjectPlacement& p : objects) {
        requireObject(p.object, "robot query");
        if (p.object == heldObject) continue;
        const PlacedShape placed(*objects_[std::size_t(p.object)].shape, p.pose);
        btVector3 lo, hi;
        placed.shape->aabb(placed.transform, lo, hi);
        if (!overlaps(s.robotLo, s.robotHi, lo, hi)) continue;
        for (std::size_t i = 0; i < robotElements_.size(); ++i) {
            if (!overlaps(s.elementLo[i], s.elementHi[i], lo, hi)) continue;
            if (shapesPenetrate(s.elements[i], placed, opt)) {
                if (!contacts) return true;
                any = true;
                contacts->push_back({{BodyKind::Link, robotElements_[i].link}, {BodyKind::Object, p.object}});
            }
        }
        if (s.heldShape && overlaps(s.heldLo, s.heldHi, lo, hi) &&
            shapesPenetrate(s.held, placed, opt)) {
            if (!contacts) return true;
            any = true;
            contacts->push_back({{BodyKind::Held, s.heldObject}, {BodyKind::Object, p.object}});
        }
    }
    return any;
}

bool CollisionWorld::robotCollidesWithFixtures(const Eigen::VectorXd& q, const std::optional<Attachment>& held) const {
    requireRobot("robotCollidesWithFixtures");
    queries_->fetch_add(1, std::memory_order_relaxed);
    Scratch& s = threadScratch();
    placeRobot(q, held, s);
    return robotVsFixtures(s, nullptr) || robotVsSelf(s, nullptr);
}

bool CollisionWorld::robotCollidesWithObjects(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                                              std::span<const ObjectPlacement> objects) const {
    requireRobot("robotCollidesWithObjects");
    queries_->fetch_add(1, std::memory_order_relaxed);
    Scratch& s = threadScratch();
    placeRobot(q, held, s);
    return robotVsObjects(s, objects, s.heldObject, nullptr);
}

bool CollisionWorld::robotPartCollidesWithObject(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                                                 const ObjectPlacement& object, std::uint64_t linkMask,
                                                 bool withHeld) const {
    requireRobot("robotPartCollidesWithObject");
    requireObject(object.object, "robotPartCollidesWithObject");
    if (q.size() != robot_->dof())
        throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " entries, robot '" +
                                    robot_->name + "' has " + std::to_string(robot_->dof()) + " joints");
    queries_->fetch_add(1, std::memory_order_relaxed);
    if (held && held->object == object.object) return false;
    Scratch& s = threadScratch();
    robot_->linkPoses(q, s.linkPoses);
    PairTestOptions opt;
    opt.tolerance = options_.tolerance;
    const PlacedShape other(*objects_[std::size_t(object.object)].shape, object.pose);
    btVector3 lo, hi, elo, ehi;
    other.shape->aabb(other.transform, lo, hi);
    PlacedShape placed;
    for (const RobotElement& e : robotElements_) {
        if (e.link < 64 && !((linkMask >> e.link) & 1)) continue;
        placed.shape = e.shape.get();
        geometry::compose(s.linkPoses[std::size_t(e.link)], e.origin, placed.pose);
        placed.transform = toBullet(placed.pose);
        e.shape->aabb(placed.transform, elo, ehi);
        if (overlaps(elo, ehi, lo, hi) && shapesPenetrate(placed, other, opt)) return true;
    }
    if (held && withHeld) {
        requireObject(held->object, "held object");
        if (robot_->toolLink < 0)
            throw std::logic_error("robot '" + robot_->name + "' has no tool link to hold an object");
        const BulletShape& shape = *objects_[std::size_t(held->object)].shape;
        placed.shape = &shape;
        geometry::compose(s.linkPoses[std::size_t(robot_->toolLink)], held->grasp, placed.pose);
        placed.transform = toBullet(placed.pose);
        shape.aabb(placed.transform, elo, ehi);
        if (overlaps(elo, ehi, lo, hi) && shapesPenetrate(placed, other, opt)) return true;
    }
    return false;
}

bool CollisionWorld::robotCollides(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                                   std::span<const ObjectPlacement> objects) const {
    requireRobot("robotCollides");
    queries_->fetch_add(1, std::memory_order_relaxed);
    Scratch& s = threadScratch();
    placeRobot(q, held, s);
    return robotVsFixtures(s, nullptr) || robotVsSelf(s, nullptr) || robotVsObjects(s, objects, s.heldObject, nullptr);
}

std::vector<Contact> CollisionWorld::robotContacts(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                                                   std::span<const ObjectPlacement> objects) const {
    requireRobot("robotContacts");
    queries_->fetch_add(1, std::memory_order_relaxed);
    Scratch& s = threadScratch();
    placeRobot(q, held, s);
    std::vector<Contact> contacts;
    robotVsFixtures(s, &contacts);
    robotVsSelf(s, &contacts);
    robotVsObjects(s, objects, s.heldObject, &contacts);
    sortUnique(contacts);
    return contacts;
}

namespace {

template <typename OnHit>
void objectQuery(const PlacedShape& placed, double tolerance, bool withFixtures, OnHit&& onHit,
                 int self, std::span<const ObjectPlacement> others, const auto& fixtures, const auto& objects,
                 const auto& requireObject) {
    PairTestOptions opt;
    opt.tolerance = tolerance;
    btVector3 lo, hi;
    placed.shape->aabb(placed.transform, lo, hi);
    if (withFixtures)
        for (std::size_t f = 0; f < fixtures.size(); ++f) {
            const auto& fx = fixtures[f];
            if (overlaps(lo, hi, fx.lo, fx.hi) && shapesPenetrate(placed, fx.placed, opt))
                if (onHit(BodyRef{BodyKind::Fixture, int(f)})) return;
        }
    for (const ObjectPlacement& p : others) {
        requireObject(p.object);
        if (p.object == self) continue;
        const PlacedShape other(*objects[std::size_t(p.object)].shape, p.pose);
        btVector3 olo, ohi;
        other.shape->aabb(other.transform, olo, ohi);
        if (overlaps(lo, hi, olo, ohi) && shapesPenetrate(placed, other, opt))
            if (onHit(BodyRef{BodyKind::Object, p.object})) return;
    }
}

}  // namespace

bool CollisionWorld::objectCollides(int object, const geometry::Pose& pose, std::span<const ObjectPlacement> others,
                                    bool withFixtures) const {
    requireObject(object, "objectCollides");
    queries_->fetch_add(1, std::memory_order_relaxed);
    bool hit = false;
    objectQuery(PlacedShape(*objects_[std::size_t(object)].shape, pose), options_.tolerance, withFixtures,
                [&](BodyRef) { return hit = true; }, object, others, fixtures_, objects_,
                [&](int o) { requireObject(o, "objectCollides"); });
    return hit;
}

std::vector<BodyRef> CollisionWorld::objectContacts(int object, const geometry::Pose& pose,
                                                    std::span<const ObjectPlacement> others, bool withFixtures) const {
    requireObject(object, "objectContacts");
    queries_->fetch_add(1, std::memory_order_relaxed);
    std::vector<BodyRef> hits;
    objectQuery(PlacedShape(*objects_[std::size_t(object)].shape, pose), options_.tolerance, withFixtures,
                [&](BodyRef b) {
                    hits.push_back(b);
                    return false;
                },
                object, others, fixtures_, objects_, [&](int o) { requireObject(o, "objectContacts"); });
    std::sort(hits.begin(), hits.end());
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
    return hits;
}

// --- segment checks with a clearance bound ---------------------------------------------------------
//
// Every pair of bodies that could collide along the segment (robot shape or held object against a
// fixture, an object, or another robot shape) keeps the segment parameter up to which it is proven
// apart: at a tested sample t with clearance c (a lower bound on their distance) and a bound v on
// how fast they approach, they cannot meet before t + c / v. A pair is only looked at again once a
// tested sample reaches that time, and the next sample tested is the earliest such time over all
// pairs. Pairs are grouped by the body they test against, so a group whose pairs are all asleep
// costs one comparison per tested sample. Shapes are placed only when a pair needs them.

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
    std::vector<char> placed;    // per element at the current sample
    std::vector<geometry::Pose> between;  // link poses at a point between samples
    Eigen::VectorXd qm;                   // that point
    std::vector<std::pair<double, double>> gaps;  // stretches still to bisect
    std::vector<double> rates;   // per joint, for the held object
};

namespace {

// Squared distance between two boxes (0 when they overlap).
double boxDistance2(const btVector3& lo1, const btVector3& hi1, const btVector3& lo2, const btVector3& hi2) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double gap = std::max(double(lo1[k] - hi2[k]), double(lo2[k] - hi1[k]));
        if (gap > 0.0) d2 += gap * gap;
    }
    return d2;
}

// A lower bound on the distance between two shapes known not to penetrate: their convex cores'
// distance less the rounding, less a safety for the rounded box corners (the box–box verdict is
// Bullet's, on the exact boxes) and round-off; 0 for a triangle mesh.
// A point or segment core's ends in the world, when it is one.
bool segmentCore(const ConvexCore& c, const Eigen::Isometry3d& pose, Eigen::Vector3d& p, Eigen::Vector3d& q) {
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

double coreClearance(const PlacedShape& a, const PlacedShape& b, double safety) {
    if (a.shape->kind() == BulletShapeKind::Concave || b.shape->kind() == BulletShapeKind::Concave) return 0.0;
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

SegmentCheck CollisionWorld::checkSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                          const std::optional<Attachment>& held,
                                          std::span<const ObjectPlacement> objects, double resolution,
                                          bool withFixtures, bool interiorOnly) const {
    if (!interiorOnly)
        return checkSegmentSamples(a, b, held, objects, resolution, withFixtures, 0,
                                   std::numeric_limits<int>::max());
    return checkSegmentSamples(a, b, held, objects, resolution, withFixtures, 1, -1);
}

SegmentCheck CollisionWorld::checkSegmentSamples(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                                 const std::optional<Attachment>& held,
                                                 std::span<const ObjectPlacement> objects,
                                                 double resolution, bool withFixtures, int firstSample,
                                                 int lastSample) const {
    requireRobot("checkSegment");
    if (!(resolution > 0.0))
        throw std::invalid_argument("CollisionWorld::checkSegment: resolution must be positive, got " +
                                    std::to_string(resolution));
    if (a.size() != robot_->dof() || b.size() != robot_->dof())
        throw std::invalid_argument("CollisionWorld::checkSegment: configurations have " + std::to_string(a.size()) +
                                    " and " + std::to_string(b.size()) + " entries, robot '" + robot_->name +
                                    "' has " + std::to_string(robot_->dof()) + " joints");
    if (held) {
        requireObject(held->object, "held object");
        if (robot_->toolLink < 0)
            throw std::logic_error("robot '" + robot_->name + "' has no tool link to hold an object");
    }
    for (const ObjectPlacement& p : objects) requireObject(p.object, "checkSegment");
    const int steps = std::max(1, int(std::ceil((b - a).norm() / resolution)));
    SegmentCheck out;
    // lastSample -1: up to the last interior sample.
    const int first = std::max(0, firstSample);
    const int last = lastSample < 0 ? steps - 1 : std::min(steps, lastSample);
    out.samples = std::max(0, last - first + 1);
    if (out.samples == 0) return out;

    thread_local SegmentScratch g;
    Scratch& s = threadScratch();
    const std::size_t n = robotElements_.size();
    const auto dof = std::size_t(robot_->dof());
    const bool bounded = !elementMovedBy_.empty();
    const int heldObject = held ? held->object : -1;

    // Speed bounds along this segment, per unit of its parameter t in [0, 1].
    const Eigen::VectorXd dq = (b - a).cwiseAbs();
    auto speedOver = [&](const double* rates, std::uint64_t mask) {
        double v = 0.0;
        for (std::size_t j = 0; j < dof; ++j)
            if ((mask >> j) & 1) v += rates[j] * dq[Eigen::Index(j)];
        return v;
    };
    std::uint64_t heldMask = 0;
    if (held && bounded) {
        // The held object's farthest point from the tool link's origin.
        btVector3 lo, hi;
        btTransform identity;
        identity.setIdentity();
        objects_[std::size_t(held->object)].shape->aabb(identity, lo, hi);
        double extent = 0.0;
        for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3d c((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
            extent = std::max(extent, (held->grasp * c).norm());
        }
        extent += 1e-6;
        const auto tool = std::size_t(robot_->toolLink);
        heldMask = robot_->movedBy[tool];
        g.rates.resize(dof);
        for (std::size_t j = 0; j < dof; ++j) g.rates[j] = robot_->pointRate(int(tool), int(j), extent);
    }
    auto rateOf = [&](int robot) { return robot >= 0 ? &elementRates_[std::size_t(robot) * dof] : g.rates.data(); };
    auto maskOf = [&](int robot) { return robot >= 0 ? elementMovedBy_[std::size_t(robot)] : heldMask; };
    // Against a fixed body: every joint that moves the robot side counts.
    auto absoluteSpeed = [&](int robot) { return bounded ? speedOver(rateOf(robot), maskOf(robot)) : 0.0; };
    // Two robot sides: joints that move both move them rigidly together.
    auto relativeSpeed = [&](int r1, int r2) {
        if (!bounded) return 0.0;
        const std::uint64_t own = maskOf(r1) ^ maskOf(r2);
        return speedOver(rateOf(r1), own & maskOf(r1)) + speedOver(rateOf(r2), own & maskOf(r2));
    };

    // The pairs, grouped by the body on the other side.
    g.groups.clear();
    g.pairs.clear();
    g.objectShapes.clear();
    g.objectShapes.reserve(objects.size());
    auto addBodyGroup = [&](const PlacedShape* body, const btVector3& lo, const btVector3& hi, bool fixture,
                            int object) {
        SegmentScratch::Group grp;
        grp.body = body;
        grp.lo = lo;
        grp.hi = hi;
        grp.object = object;
        grp.begin = int(g.pairs.size());
        for (std::size_t i = 0; i < n; ++i)
            if (!fixture || !elementIsStatic_[i]) g.pairs.push_back({int(i), -1, absoluteSpeed(int(i)), 0.0});
        if (held) g.pairs.push_back({-1, -1, absoluteSpeed(-1), 0.0});
        grp.end = int(g.pairs.size());
        g.groups.push_back(grp);
    };
    if (withFixtures) {
        for (const Fixture& fx : fixtures_) addBodyGroup(&fx.placed, fx.lo, fx.hi, true, -1);
        SegmentScratch::Group self;
        self.self = true;
        self.begin = int(g.pairs.size());
        for (const auto& [i, k] : selfPairs_) g.pairs.push_back({i, k, relativeSpeed(i, k), 0.0});
        if (held)
            for (std::size_t i = 0; i < n; ++i)
                if (!elementTouchesHeld_[i]) g.pairs.push_back({-1, int(i), relativeSpeed(-1, int(i)), 0.0});
        self.end = int(g.pairs.size());
        g.groups.push_back(self);
    }
    for (const ObjectPlacement& p : objects) {
        if (p.object == heldObject) continue;
        g.objectShapes.emplace_back(*objects_[std::size_t(p.object)].shape, p.pose);
        const PlacedShape& placed = g.objectShapes.back();
        btVector3 lo, hi;
        placed.shape->aabb(placed.transform, lo, hi);
        addBodyGroup(&placed, lo, hi, false, p.object);
    }
    if (g.groups.empty()) {
        // Nothing to test against.
        return out;
    }

    PairTestOptions opt;
    opt.tolerance = options_.tolerance;
    // Box distances are of float boxes: take off a micrometre for their round-off.
    constexpr double kRound = 1e-6;
    const double safety = 2.0 * options_.margin + kRound;
    constexpr double kNever = std::numeric_limits<double>::infinity();
    // How far ahead (in samples) a pair's wake-up counts as due at a tested sample; 8 tested the
    // fewest samples on p5 (0: 1.78 M robot queries, 4: 1.12 M, 8: 1.07 M, 16 and 32: the same).
    constexpr int kHorizon = 8;

    g.placed.assign(n, 0);
    bool heldPlaced = false;
    auto element = [&](int robot) -> const PlacedShape& {
        if (robot < 0) {
            if (!heldPlaced) {
                geometry::compose(s.linkPoses[std::size_t(robot_->toolLink)], held->grasp, s.held.pose);
                s.held.shape = s.heldShape;
                s.held.transform = toBullet(s.held.pose);
                s.heldShape->aabb(s.held.transform, s.heldLo, s.heldHi);
                heldPlaced = true;
            }
            return s.held;
        }
        const auto i = std::size_t(robot);
        if (!g.placed[i]) {
            const RobotElement& e = robotElements_[i];
            PlacedShape& placed = s.elements[i];
            placed.shape = e.shape.get();
            geometry::compose(s.linkPoses[std::size_t(e.link)], e.origin, placed.pose);
            placed.transform = toBullet(placed.pose);
            e.shape->aabb(placed.transform, s.elementLo[i], s.elementHi[i]);
            g.placed[i] = 1;
        }
        return s.elements[i];
    };
    auto lo = [&](int robot) -> const btVector3& { return robot < 0 ? s.heldLo : s.elementLo[std::size_t(robot)]; };
    auto hi = [&](int robot) -> const btVector3& { return robot < 0 ? s.heldHi : s.elementHi[std::size_t(robot)]; };
    s.elements.resize(n);
    s.elementLo.resize(n);
    s.elementHi.resize(n);
    s.heldShape = held ? objects_[std::size_t(held->object)].shape.get() : nullptr;
    s.heldObject = heldObject;

    // The clearance of two placed shapes, or -1 when they penetrate.
    auto clearanceOf = [&](const PlacedShape& r, const btVector3& rlo, const btVector3& rhi, const PlacedShape& o,
                           const btVector3& olo, const btVector3& ohi, double speed) {
        const double d2 = boxDistance2(rlo, rhi, olo, ohi);
        if (d2 > 0.0) return std::max(0.0, std::sqrt(d2) - kRound);
        if (shapesPenetrate(r, o, opt)) return -1.0;
        return bounded && speed > 0.0 ? coreClearance(r, o, safety) : 0.0;
    };
    // Between two samples where a pair is apart, the gap its clearances do not cover (it came
    // within a step of touching): looked at by bisection down to 1/8 of a step, so a graze
    // between two samples is found (the plan validator samples 4x denser than the segment).
    const double floor = 1.0 / (8.0 * steps);
    PlacedShape sideA, sideB;
    btVector3 aLo, aHi, bLo, bHi;
    auto placeAt = [&](int robot, PlacedShape& out, btVector3& olo, btVector3& ohi) {
        const BulletShape* shape = robot < 0 ? s.heldShape : robotElements_[std::size_t(robot)].shape.get();
        const geometry::Pose& link =
            g.between[std::size_t(robot < 0 ? robot_->toolLink : robotElements_[std::size_t(robot)].link)];
        out.shape = shape;
        geometry::compose(link, robot < 0 ? held->grasp : robotElements_[std::size_t(robot)].origin, out.pose);
        out.transform = toBullet(out.pose);
        shape->aabb(out.transform, olo, ohi);
    };
    // True when the pair collides somewhere in (from, to), both ends free: depth first, the
    // earlier half first, on a reused stack (this runs inside every segment check).
    auto gap = [&](const SegmentScratch::Pair& p, const SegmentScratch::Group& grp, double from, double to) {
        g.gaps.clear();
        g.gaps.emplace_back(from, to);
        while (!g.gaps.empty()) {
            const auto [lo1, hi1] = g.gaps.back();
            g.gaps.pop_back();
            if (hi1 - lo1 < floor) continue;
            const double tm = 0.5 * (lo1 + hi1);
            g.qm = a + (b - a) * tm;
            queries_->fetch_add(1, std::memory_order_relaxed);
            robot_->linkPoses(g.qm, g.between);
            placeAt(p.robot, sideA, aLo, aHi);
            double c;
            if (grp.self) {
                placeAt(p.other, sideB, bLo, bHi);
                c = clearanceOf(sideA, aLo, aHi, sideB, bLo, bHi, p.speed);
            } else {
                c = clearanceOf(sideA, aLo, aHi, *grp.body, grp.lo, grp.hi, p.speed);
            }
            if (c < 0.0) return true;
            const double reach = c / p.speed;
            g.gaps.emplace_back(tm + reach, hi1);  // looked at after the earlier half
            g.gaps.emplace_back(lo1, tm - reach);
        }
        return false;
    };

    // Tests one pair at t: true when it penetrates here or in the gap since it was last proven
    // apart; otherwise sets when it next needs a look.
    auto test = [&](SegmentScratch::Pair& p, const SegmentScratch::Group& grp, const PlacedShape& a2,
                    const btVector3& alo, const btVector3& ahi, double t) {
        const PlacedShape& r = element(p.robot);
        const double clearance = clearanceOf(r, lo(p.robot), hi(p.robot), a2, alo, ahi, p.speed);
        if (clearance < 0.0) return true;
        if (bounded && p.speed > 0.0 && p.seen && p.awake < t - clearance / p.speed &&
            gap(p, grp, p.awake, t - clearance / p.speed))
            return true;
        p.seen = true;
        if (!bounded) p.awake = t;  // look again at the next sample
        else if (p.speed <= 0.0) p.awake = kNever;
        else p.awake = t + clearance / p.speed;
        return false;
    };

    const double horizon = double(kHorizon) / steps;
    Eigen::VectorXd q(a.size());
    for (int k = first; k <= last;) {
        const double t = double(k) / steps;
        if (k == 0) q = a;
        else if (k == steps) q = b;
        else q = a + (b - a) * t;
        queries_->fetch_add(1, std::memory_order_relaxed);
        ++out.tested;
        robot_->linkPoses(q, s.linkPoses);
        std::fill(g.placed.begin(), g.placed.end(), 0);
        heldPlaced = false;
        // Pairs due within the horizon are looked at again now, while the robot is placed here:
        // a fresh clearance usually lets them sleep longer than the one they were given earlier.
        const double due = t + horizon;
        double next = kNever;
        for (SegmentScratch::Group& grp : g.groups) {
            if (due < grp.awake) {
                next = std::min(next, grp.awake);
                continue;
            }
            double awake = kNever;
            for (int pi = grp.begin; pi < grp.end; ++pi) {
                SegmentScratch::Pair& p = g.pairs[std::size_t(pi)];
                if (due < p.awake) {
                    awake = std::min(awake, p.awake);
                    continue;
                }
                bool hit;
                if (grp.self) {
                    const PlacedShape& other = element(p.other);
                    hit = test(p, grp, other, lo(p.other), hi(p.other), t);
                } else {
                    hit = test(p, grp, *grp.body, grp.lo, grp.hi, t);
                }
                if (hit) {
                    out.free = false;
                    out.hitSample = k;
                    return out;
                }
                awake = std::min(awake, p.awake);
            }
            grp.awake = awake;
            next = std::min(next, awake);
        }
        // Samples before `next` are proven free: test the first one at or after it.
        const double after = std::ceil(next * steps * (1.0 - 1e-12));
        if (!(after <= double(last))) break;
        k = std::max(k + 1, int(after));
    }
    return out;
}

std::vector<geometry::Pose> CollisionWorld::linkPoses(const Eigen::VectorXd& q) const {
    requireRobot("linkPoses");
    std::vector<geometry::Pose> out;
    robot_->linkPoses(q, out);
    return out;
}

geometry::Pose CollisionWorld::heldPose(const Eigen::VectorXd& q, const Attachment& held) const {
    requireRobot("heldPose");
    if (robot_->toolLink < 0) throw std::logic_error("robot '" + robot_->name + "' has no tool link to hold an object");
    return linkPoses(q)[std::size_t(robot_->toolLink)] * held.grasp;
}

}  // namespace hbf::collision
