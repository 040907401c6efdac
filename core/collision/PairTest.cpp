#include "collision/PairTest.h"

#include <BulletCollision/CollisionDispatch/btBoxBoxDetector.h>

#include <stdexcept>

namespace hbf::collision {

namespace {

struct DeepestResult : public btDiscreteCollisionDetectorInterface::Result {
    btScalar depth = BT_LARGE_FLOAT;
    void setShapeIdentifiersA(int, int) override {}
    void setShapeIdentifiersB(int, int) override {}
    void addContactPoint(const btVector3&, const btVector3&, btScalar d) override {
        if (d < depth) depth = d;
    }
};

// Bullet's box–box clipper works on the exact boxes (margins play no part) and reports
// penetrating pairs only, with the depth along the separating axis of least overlap.
bool boxesPenetrate(const PlacedShape& a, const PlacedShape& b, double tolerance) {
    btBoxBoxDetector detector(a.shape->box(), b.shape->box());
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_transformA = a.transform;
    input.m_transformB = b.transform;
    DeepestResult result;
    detector.getClosestPoints(input, result, nullptr);
    return result.depth < BT_LARGE_FLOAT && -double(result.depth) > tolerance;
}

class TriangleHit : public btTriangleCallback {
public:
    TriangleHit(const PlacedShape& convex, const Eigen::Isometry3d& meshPose, double tolerance)
        : convex_{&convex.shape->core(), &convex.pose}, meshPose_(meshPose), tolerance_(tolerance) {
        triangle_.kind = ConvexCore::Kind::Triangle;
    }

    void processTriangle(btVector3* t, int, int) override {
        if (hit) return;
        for (int i = 0; i < 3; ++i)
            triangle_.triangle[i] = meshPose_ * Eigen::Vector3d(double(t[i].x()), double(t[i].y()), double(t[i].z()));
        const PlacedCore tri{&triangle_, &identity_};
        hit = coresPenetrate(convex_, tri, tolerance_);
    }

    bool hit = false;

private:
    PlacedCore convex_;
    const Eigen::Isometry3d& meshPose_;
    double tolerance_;
    ConvexCore triangle_;
    Eigen::Isometry3d identity_ = Eigen::Isometry3d::Identity();
};

// A fixture mesh is a surface: the convex collides with it when it penetrates a triangle.
bool convexPenetratesMesh(const PlacedShape& convex, const PlacedShape& mesh, double tolerance) {
    btVector3 lo, hi;
    convex.shape->aabb(mesh.transform.inverseTimes(convex.transform), lo, hi);
    TriangleHit callback(convex, mesh.pose, tolerance);
    mesh.shape->concave()->processAllTriangles(&callback, lo, hi);
    return callback.hit;
}

}  // namespace

bool shapesPenetrate(const PlacedShape& a, const PlacedShape& b, const PairTestOptions& options) {
    const bool aConcave = a.shape->kind() == BulletShapeKind::Concave;
    const bool bConcave = b.shape->kind() == BulletShapeKind::Concave;
    if (aConcave && bConcave)
        throw std::invalid_argument("collision pair test: two triangle meshes (fixtures) cannot be tested");
    if (aConcave) return convexPenetratesMesh(b, a, options.tolerance);
    if (bConcave) return convexPenetratesMesh(a, b, options.tolerance);
    if (!options.forceCores && a.shape->kind() == BulletShapeKind::Box && b.shape->kind() == BulletShapeKind::Box)
        return boxesPenetrate(a, b, options.tolerance);
    return coresPenetrate({&a.shape->core(), &a.pose}, {&b.shape->core(), &b.pose}, options.tolerance);
}

}  // namespace hbf::collision
