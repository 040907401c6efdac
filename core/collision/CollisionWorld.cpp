#include "collision/CollisionWorld.h"

#include "collision/BulletShape.h"
#include "collision/CollisionWorldParts.h"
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
