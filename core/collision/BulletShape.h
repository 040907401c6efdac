#pragma once

// Internal to core/collision: a geometry::Shape prepared for collision checking — its Bullet
// shape (bounds, box–box clipping, triangle-mesh BVH) and its exact convex core (ConvexCore.h).
// Not part of the public API.

#include "collision/ConvexCore.h"
#include "geometry/Shape.h"

#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

namespace hbf::collision {

enum class BulletShapeKind { Box, Convex, Concave };

// Immutable, shared read-only between the world, swept volumes and threads: queries only call
// Bullet's const functions on it.
class BulletShape {
public:
    // `margin` (at most 1 mm) is set explicitly on every Bullet shape — Bullet's default 4 cm would
    // round box corners by 4 cm — and is the rounding radius of box, cylinder and hull cores.
    // `asConvex` turns a mesh into its convex hull (movable objects, robot links); otherwise a mesh
    // becomes a static BVH triangle mesh (fixtures).
    BulletShape(const geometry::Shape& shape, double margin, bool asConvex);
    BulletShape(const BulletShape&) = delete;
    BulletShape& operator=(const BulletShape&) = delete;

    BulletShapeKind kind() const { return kind_; }
    const btCollisionShape* shape() const { return shape_.get(); }
    const btBoxShape* box() const;
    const btBvhTriangleMeshShape* concave() const;
    const ConvexCore& core() const { return core_; }

    void aabb(const btTransform& t, btVector3& lo, btVector3& hi) const { shape_->getAabb(t, lo, hi); }

private:
    void makeBox(const geometry::Shape& shape, double margin);
    void makeCylinder(const geometry::Shape& shape, double margin);
    void makeSphere(const geometry::Shape& shape);
    void makeCapsule(const geometry::Shape& shape);
    void makeConvexMesh(const geometry::Shape& shape, double margin);
    void makeTriangleMesh(const geometry::Shape& shape, double margin);

    BulletShapeKind kind_ = BulletShapeKind::Convex;
    std::unique_ptr<btCollisionShape> shape_;
    std::unique_ptr<btTriangleIndexVertexArray> meshInterface_;
    std::vector<btScalar> vertices_;
    std::vector<int> indices_;
    ConvexCore core_;
};

btTransform toBullet(const Eigen::Isometry3d& pose);

}  // namespace hbf::collision
