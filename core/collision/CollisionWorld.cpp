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
            for (std::size_t j = 0; j < dof; ++j) {
                const bool moves = (robot.movedBy[link] >> j) & 1;
                rates.push_back(!moves ? 0.0 : robot.prismatic[j] ? 1.0 : robot.axisReach[link][j] + extent);
            }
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

struct CollisionWorld::SegmentScratch {
    struct Placed {
        int object;
        PlacedShape placed;
        btVector3 lo, hi;
    };
    std::vector<Placed> objects;
    std::vector<double> elementSpeed;    // per element: bound on its points' speed along the segment (per unit t)
    std::vector<double> pairSpeed;       // per self pair: bound on the speed of one relative to the other
    std::vector<double> heldPairSpeed;   // per element: relative to the held object
    std::vector<double> heldRates;       // per joint, for the held object
    double heldSpeed = 0.0;
    double useful = 0.0;         // a span below this (one sample) skips nothing
    double fastestMoving = 0.0;  // of the elements tested against fixtures, and the held object
    double fastest = 0.0;        // of all elements and the held object
    bool bounded = false;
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
double coreClearance(const PlacedShape& a, const PlacedShape& b, double safety) {
    if (a.shape->kind() == BulletShapeKind::Concave || b.shape->kind() == BulletShapeKind::Concave) return 0.0;
    const ConvexCore& ca = a.shape->core();
    const ConvexCore& cb = b.shape->core();
    const double d = coreDistance({&ca, &a.pose}, {&cb, &b.pose}) - ca.rounding - cb.rounding - safety;
    return std::max(0.0, d);
}

}  // namespace

bool CollisionWorld::collidesWithin(Scratch& s, SegmentScratch& g, bool withFixtures, double& span) const {
    PairTestOptions opt;
    opt.tolerance = options_.tolerance;
    // Box distances are of float boxes: take off a micrometre for their round-off.
    constexpr double kRound = 1e-6;
    const double safety = 2.0 * options_.margin + kRound;
    span = std::numeric_limits<double>::infinity();
    const bool bounded = g.bounded;
    // Tightens the span to what `clearance` allows at `speed`.
    auto limit = [&](double clearance, double speed) {
        if (speed > 0.0) span = std::min(span, std::max(0.0, clearance - kRound) / speed);
    };
    // The same from a squared box distance, taking the root only when it tightens the span.
    auto limit2 = [&](double d2, double speed) {
        if (speed <= 0.0) return;
        const double enough = span * speed + kRound;
        if (d2 < enough * enough) limit(std::sqrt(d2), speed);
    };
    const std::size_t n = robotElements_.size();
    // One pair: true when it penetrates; otherwise tightens the span.
    auto pair = [&](const PlacedShape& a, const btVector3& alo, const btVector3& ahi, const PlacedShape& b,
                    const btVector3& blo, const btVector3& bhi, double speed) {
        const double d2 = boxDistance2(alo, ahi, blo, bhi);
        if (d2 > 0.0) {
            if (bounded) limit2(d2, speed);
            return false;
        }
        if (shapesPenetrate(a, b, opt)) return true;
        if (bounded && speed > 0.0 && span >= g.useful) limit(coreClearance(a, b, safety) + kRound, speed);
        return false;
    };
    auto versus = [&](const PlacedShape& other, const btVector3& lo, const btVector3& hi, bool fixture) {
        const double whole2 = boxDistance2(s.robotLo, s.robotHi, lo, hi);
        if (whole2 > 0.0) {
            if (bounded) limit2(whole2, fixture ? g.fastestMoving : g.fastest);
            return false;
        }
        for (std::size_t i = 0; i < n; ++i) {
            if (fixture && elementIsStatic_[i]) continue;
            if (pair(s.elements[i], s.elementLo[i], s.elementHi[i], other, lo, hi, bounded ? g.elementSpeed[i] : 0.0))
                return true;
        }
        return s.heldShape && pair(s.held, s.heldLo, s.heldHi, other, lo, hi, g.heldSpeed);
    };
    if (withFixtures) {
        for (const Fixture& fx : fixtures_)
            if (versus(fx.placed, fx.lo, fx.hi, true)) return true;
        for (std::size_t p = 0; p < selfPairs_.size(); ++p) {
            const auto a = std::size_t(selfPairs_[p].first), b = std::size_t(selfPairs_[p].second);
            if (pair(s.elements[a], s.elementLo[a], s.elementHi[a], s.elements[b], s.elementLo[b], s.elementHi[b],
                     bounded ? g.pairSpeed[p] : 0.0))
                return true;
        }
        if (s.heldShape)
            for (std::size_t i = 0; i < n; ++i) {
                if (elementTouchesHeld_[i]) continue;
                if (pair(s.elements[i], s.elementLo[i], s.elementHi[i], s.held, s.heldLo, s.heldHi,
                         bounded ? g.heldPairSpeed[i] : 0.0))
                    return true;
            }
    }
    for (const auto& o : g.objects)
        if (versus(o.placed, o.lo, o.hi, false)) return true;
    return false;
}

SegmentCheck CollisionWorld::checkSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                          const std::optional<Attachment>& held,
                                          std::span<const ObjectPlacement> objects, double resolution,
                                          bool withFixtures, bool interiorOnly) const {
    requireRobot("checkSegment");
    if (!(resolution > 0.0))
        throw std::invalid_argument("CollisionWorld::checkSegment: resolution must be positive, got " +
                                    std::to_string(resolution));
    if (a.size() != robot_->dof() || b.size() != robot_->dof())
        throw std::invalid_argument("CollisionWorld::checkSegment: configurations have " + std::to_string(a.size()) +
                                    " and " + std::to_string(b.size()) + " entries, robot '" + robot_->name +
                                    "' has " + std::to_string(robot_->dof()) + " joints");
    thread_local SegmentScratch g;
    Scratch& s = threadScratch();
    const int heldObject = held ? held->object : -1;
    g.objects.clear();
    for (const ObjectPlacement& p : objects) {
        requireObject(p.object, "checkSegment");
        if (p.object == heldObject) continue;
        SegmentScratch::Placed placed{p.object, PlacedShape(*objects_[std::size_t(p.object)].shape, p.pose), {}, {}};
        placed.placed.shape->aabb(placed.placed.transform, placed.lo, placed.hi);
        g.objects.push_back(placed);
    }
    const int steps = std::max(1, int(std::ceil((b - a).norm() / resolution)));
    SegmentCheck out;
    const int first = interiorOnly ? 1 : 0, last = interiorOnly ? steps - 1 : steps;
    out.samples = std::max(0, last - first + 1);
    if (out.samples == 0) return out;

    // Speed bounds along this segment (per unit of t in [0, 1]).
    const std::size_t n = robotElements_.size();
    const auto dof = std::size_t(robot_->dof());
    g.bounded = !elementMovedBy_.empty();
    g.useful = 1.0 / steps;
    if (g.bounded) {
        const Eigen::VectorXd dq = (b - a).cwiseAbs();
        auto speedOver = [&](const double* rates, std::uint64_t mask) {
            double v = 0.0;
            for (std::size_t j = 0; j < dof; ++j)
                if ((mask >> j) & 1) v += rates[j] * dq[Eigen::Index(j)];
            return v;
        };
        g.elementSpeed.resize(n);
        g.fastestMoving = g.fastest = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            g.elementSpeed[i] = speedOver(&elementRates_[i * dof], ~std::uint64_t(0));
            g.fastest = std::max(g.fastest, g.elementSpeed[i]);
            if (!elementIsStatic_[i]) g.fastestMoving = std::max(g.fastestMoving, g.elementSpeed[i]);
        }
        g.pairSpeed.resize(selfPairs_.size());
        for (std::size_t p = 0; p < selfPairs_.size(); ++p) {
            const auto i = std::size_t(selfPairs_[p].first), k = std::size_t(selfPairs_[p].second);
            // Joints that move both move them rigidly together.
            const std::uint64_t own = elementMovedBy_[i] ^ elementMovedBy_[k];
            g.pairSpeed[p] = speedOver(&elementRates_[i * dof], own & elementMovedBy_[i]) +
                             speedOver(&elementRates_[k * dof], own & elementMovedBy_[k]);
        }
        g.heldSpeed = 0.0;
        g.heldPairSpeed.assign(n, 0.0);
        if (held) {
            requireObject(held->object, "held object");
            if (robot_->toolLink < 0)
                throw std::logic_error("robot '" + robot_->name + "' has no tool link to hold an object");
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
            const std::uint64_t mask = robot_->movedBy[tool];
            std::vector<double>& rates = g.heldRates;
            rates.assign(dof, 0.0);
            for (std::size_t j = 0; j < dof; ++j)
                if ((mask >> j) & 1) rates[j] = robot_->prismatic[j] ? 1.0 : robot_->axisReach[tool][j] + extent;
            g.heldSpeed = speedOver(rates.data(), mask);
            g.fastestMoving = std::max(g.fastestMoving, g.heldSpeed);
            g.fastest = std::max(g.fastest, g.heldSpeed);
            for (std::size_t i = 0; i < n; ++i) {
                const std::uint64_t own = elementMovedBy_[i] ^ mask;
                g.heldPairSpeed[i] = speedOver(&elementRates_[i * dof], own & elementMovedBy_[i]) +
                                     speedOver(rates.data(), own & mask);
            }
        }
    }

    Eigen::VectorXd q(a.size());
    for (int k = first; k <= last;) {
        if (k == 0) q = a;
        else if (k == steps) q = b;
        else q = a + (b - a) * (double(k) / steps);
        queries_->fetch_add(1, std::memory_order_relaxed);
        ++out.tested;
        placeRobot(q, held, s);
        double span = 0.0;
        if (collidesWithin(s, g, withFixtures, span)) {
            out.free = false;
            out.hitSample = k;
            return out;
        }
        // The samples k + 1 .. k + m with m / steps < span are proven free.
        const double reach = g.bounded ? span * steps * (1.0 - 1e-9) : 0.0;
        const double next = double(k) + std::max(1.0, std::ceil(reach));
        if (!(next <= double(last))) break;
        k = int(next);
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
