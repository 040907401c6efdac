#pragma once

#include "collision/RobotGeometry.h"
#include "collision/Tuning.h"
#include "geometry/Pose.h"
#include "geometry/Shape.h"

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hbf::collision {

class BulletShape;

enum class BodyKind { Fixture, Object, Link, Held };

const char* toString(BodyKind kind);

// A body of the world: fixture index, movable-object index, robot link index, or the held object
// (index = its object index).
struct BodyRef {
    BodyKind kind = BodyKind::Fixture;
    int index = 0;
    auto operator<=>(const BodyRef&) const = default;
};

// Two bodies found interpenetrating; `a` is the robot side (a link or the held object) or the
// queried object, `b` what it hit.
struct Contact {
    BodyRef a, b;
    auto operator<=>(const Contact&) const = default;
};

// A movable object at a pose, for one query (object poses belong to search states, not the world).
struct ObjectPlacement {
    int object = 0;
    geometry::Pose pose = geometry::Pose::Identity();
};

// The object in the hand: its pose is the tool link's pose composed with `grasp`
// (Pose(q, o, g) of docs/manipulation.md).
struct Attachment {
    int object = 0;
    geometry::Pose grasp = geometry::Pose::Identity();
};

// What CollisionWorld::checkSegment found on one straight joint-space segment.
struct SegmentCheck {
    bool free = true;
    int hitSample = -1;  // the first colliding sample (index in Trajectory::densify's order), or the
                         // sample after the first graze between samples, if any
    int samples = 0;     // samples of the segment in the range asked for
    int tested = 0;      // samples tested exactly; the others were proven free by the clearance bound
};

struct CollisionOptions {
    // Collision margin of every shape, metres (at most 1 mm; more than twice the tolerance). Boxes,
    // cylinders and hulls are rounded by it at their edges and corners (inside their true
    // surface), so answers there can err by at most margin·(√3−1) ≈ 0.22 mm; faces are exact.
    // Spheres and capsules are exact.
    double margin = tuning::kMargin;
    // Bodies collide when they interpenetrate by more than this (metres): touching is free, so an
    // object resting on the table or on another object is not in collision.
    double tolerance = tuning::kPenetrationTolerance;
};

// One collision world: static fixtures (any shape, triangle meshes kept as BVH meshes), movable
// objects (convex: primitives or the hull of their mesh), and a robot whose links and held object
// are placed per query. Set up once (add*, setRobot: not thread-safe), then query from any number
// of threads at once: every query is const and keeps its scratch state per thread, and Bullet's
// shapes are only read. No persistent contact manifolds exist, so no query sees another's contacts.
class CollisionWorld {
public:
    explicit CollisionWorld(CollisionOptions options = {});
    ~CollisionWorld();
    CollisionWorld(CollisionWorld&&) noexcept;
    CollisionWorld& operator=(CollisionWorld&&) noexcept;

    int addFixture(std::string name, const geometry::Shape& shape, const geometry::Pose& pose);
    int addObject(std::string name, const geometry::Shape& shape);
    void setRobot(RobotGeometry robot);

    const CollisionOptions& options() const { return options_; }
    int fixtureCount() const;
    int objectCount() const { return static_cast<int>(objects_.size()); }
    const std::string& fixtureName(int fixture) const;
    const std::string& objectName(int object) const;
    std::string bodyName(const BodyRef& body) const;
    bool hasRobot() const { return robot_.has_value(); }
    const RobotGeometry& robot() const;

    // --- robot queries (q has robot().dof() entries; held is the object in the hand, if any) ---

    // Self-collision (filtered pairs excluded) or contact with a fixture: the validity test of
    // motion planning, which plans against the fixed obstacles only (docs/collision-and-motion.md).
    bool robotCollidesWithFixtures(const Eigen::VectorXd& q, const std::optional<Attachment>& held = {}) const;
    // The robot and held object against the given movable objects only (the held one is skipped).
    bool robotCollidesWithObjects(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                                  std::span<const ObjectPlacement> objects) const;
    // The robot's shapes on the links in `linkMask` (bit l: link l; links 64 and up are always
    // tested) and, when `withHeld`, the held object, against one object: robotCollidesWithObjects
    // for a caller that knows the other links are too far to touch it (LazySweep's ball filter).
    bool robotPartCollidesWithObject(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                                     const ObjectPlacement& object, std::uint64_t linkMask, bool withHeld) const;
    // Both of the above.
    bool robotCollides(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                       std::span<const ObjectPlacement> objects) const;
    // Every interpenetrating pair (self, fixtures, the given objects), sorted: rejection reasons.
    std::vector<Contact> robotContacts(const Eigen::VectorXd& q, const std::optional<Attachment>& held,
                                       std::span<const ObjectPlacement> objects) const;

    // The straight segment a-b at the samples Trajectory({a, b}).densify(resolution) gives
    // (a + (b - a) * k / n, k = 0..n; with interiorOnly, k = 1..n-1), against the fixtures and
    // the robot itself (withFixtures) and the given objects; the first colliding sample in order
    // is reported. Never passes a segment that testing every sample with robotCollides (or
    // robotCollidesWithFixtures) refuses, and also refuses one that grazes a body between two
    // samples (a pair that came within a step of touching is bisected down to 1/8 step; the hit
    // is then reported at the sample after the graze). A sample is skipped when a clearance
    // bound proves it free:
    // at a tested sample, every pair of bodies is at least d apart (their bounding boxes', or for
    // boxes that overlap their exact convex cores' distance, less the rounding), and along the
    // segment no point of a link moves faster than the robot's motion bounds allow
    // (RobotGeometry::movedBy / axisReach: the distance to each joint's axis times that joint's
    // change), so the samples within d / speed of it cannot collide. Pairs moved by the same
    // joints move rigidly together and only count the joints they do not share. Without motion
    // bounds every sample is tested. Each tested sample counts as one query.
    SegmentCheck checkSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              const std::optional<Attachment>& held,
                              std::span<const ObjectPlacement> objects, double resolution,
                              bool withFixtures, bool interiorOnly = false) const;
    // The same for the samples first..last only (clamped to 0..n).
    SegmentCheck checkSegmentSamples(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                     const std::optional<Attachment>& held,
                                     std::span<const ObjectPlacement> objects, double resolution,
                                     bool withFixtures, int first, int last) const;

    // --- object queries (placement sampling) ---

    // Object `object` at `pose` against the fixtures (when withFixtures) and the other objects
    // given (its own entry, if present, is skipped).
    bool objectCollides(int object, const geometry::Pose& pose, std::span<const ObjectPlacement> others,
                        bool withFixtures = true) const;
    // The bodies it hits, sorted: the fixtures and objects in its way.
    std::vector<BodyRef> objectContacts(int object, const geometry::Pose& pose,
                                        std::span<const ObjectPlacement> others, bool withFixtures = true) const;

    // Robot and object queries answered so far, from all threads (one per call of the queries
    // above): the `collision_checks` counter of `hbf bench`. Relaxed atomic, so counting costs a
    // few nanoseconds per query.
    std::int64_t queryCount() const { return queries_->load(std::memory_order_relaxed); }

    // World pose of every link at q, and of the held object (tool pose * grasp).
    std::vector<geometry::Pose> linkPoses(const Eigen::VectorXd& q) const;
    geometry::Pose heldPose(const Eigen::VectorXd& q, const Attachment& held) const;

    // Internal to core/collision (SweptVolume shares the shapes).
    struct Body {
        std::string name;
        std::shared_ptr<const BulletShape> shape;
    };
    struct RobotElement {
        int link = 0;
        std::shared_ptr<const BulletShape> shape;
        geometry::Pose origin;
    };
    const std::vector<RobotElement>& robotElements() const { return robotElements_; }
    const Body& objectBody(int object) const;

private:
    struct Fixture;
    struct Scratch;
    static Scratch& threadScratch();

    void requireRobot(const char* query) const;
    void requireObject(int object, const char* query) const;
    void placeRobot(const Eigen::VectorXd& q, const std::optional<Attachment>& held, Scratch& s) const;
    bool robotVsFixtures(Scratch& s, std::vector<Contact>* contacts) const;
    bool robotVsSelf(Scratch& s, std::vector<Contact>* contacts) const;
    bool robotVsObjects(Scratch& s, std::span<const ObjectPlacement> objects, int heldObject,
                        std::vector<Contact>* contacts) const;
    // checkSegmentSamples' state: per-thread buffers, and one run over a segment
    // (CollisionWorldSegments.cpp).
    struct SegmentScratch;
    class SegmentRun;
    void requireSegmentQuery(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                             const std::optional<Attachment>& held,
                             std::span<const ObjectPlacement> objects, double resolution) const;

    CollisionOptions options_;
    std::vector<Fixture> fixtures_;
    std::vector<Body> objects_;
    std::optional<RobotGeometry> robot_;
    std::vector<RobotElement> robotElements_;
    std::vector<std::pair<int, int>> selfPairs_;  // element index pairs checked for self-collision
    std::vector<char> elementTouchesHeld_;        // per element: 1 = a hand link, may touch the held object
    std::vector<char> elementIsStatic_;           // per element: 1 = on a static link, skips fixtures
    // Motion bounds per element (empty without RobotGeometry motion bounds): the joints that move
    // it, and per joint the speed bound of its points per unit of that joint (dof entries each).
    std::vector<std::uint64_t> elementMovedBy_;
    std::vector<double> elementRates_;
    std::unique_ptr<std::atomic<std::int64_t>> queries_ =
        std::make_unique<std::atomic<std::int64_t>>(0);
};

}  // namespace hbf::collision
