#include "collision/BulletShape.h"

#include <LinearMath/btConvexHullComputer.h>

#include <stdexcept>
#include <string>

namespace hbf::collision {

namespace {

void requirePositive(double value, const char* what, const geometry::Shape& shape) {
    if (!(value > 0.0))
        throw std::invalid_argument(std::string("collision shape ") + geometry::toString(shape.kind) +
                                    ": " + what + " must be positive, got " + std::to_string(value));
}

const geometry::TriangleMesh& requireMesh(const geometry::Shape& shape) {
    if (!shape.mesh || shape.mesh->vertices.empty())
        throw std::invalid_argument("collision shape mesh '" + shape.meshPath + "' has no vertices");
    return *shape.mesh;
}

}  // namespace

btTransform toBullet(const Eigen::Isometry3d& pose) {
    const Eigen::Matrix3d& r = pose.linear();
    const Eigen::Vector3d& t = pose.translation();
    return btTransform(btMatrix3x3(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)),
                                   btScalar(r(1, 0)), btScalar(r(1, 1)), btScalar(r(1, 2)),
                                   btScalar(r(2, 0)), btScalar(r(2, 1)), btScalar(r(2, 2))),
                       btVector3(btScalar(t.x()), btScalar(t.y()), btScalar(t.z())));
}

BulletShape::BulletShape(const geometry::Shape& shape, double margin, bool asConvex) {
    if (!(margin > 0.0) || margin > 0.001)
        throw std::invalid_argument("collision margin must be in (0, 1 mm], got " + std::to_string(margin));
    switch (shape.kind) {
        case geometry::ShapeKind::Box: makeBox(shape, margin); break;
        case geometry::ShapeKind::Cylinder: makeCylinder(shape, margin); break;
        case geometry::ShapeKind::Sphere: makeSphere(shape); break;
        case geometry::ShapeKind::Capsule: makeCapsule(shape); break;
        case geometry::ShapeKind::Mesh:
            if (asConvex) makeConvexMesh(shape, margin);
            else makeTriangleMesh(shape, margin);
            break;
    }
}

void BulletShape::makeBox(const geometry::Shape& shape, double margin) {
    requirePositive(shape.size.minCoeff(), "every box size", shape);
    // A box thinner than twice the margin cannot keep the margin inside.
    const btScalar m = std::min(btScalar(margin), btScalar(shape.size.minCoeff() / 4));
    auto box = std::make_unique<btBoxShape>(
        btVector3(btScalar(shape.size.x() / 2), btScalar(shape.size.y() / 2), btScalar(shape.size.z() / 2)));
    box->setMargin(m);
    shape_ = std::move(box);
    kind_ = BulletShapeKind::Box;
    core_.kind = ConvexCore::Kind::Box;
    core_.half = shape.size / 2 - Eigen::Vector3d::Constant(double(m));
    core_.rounding = double(m);
}

void BulletShape::makeCylinder(const geometry::Shape& shape, double margin) {
    requirePositive(shape.radius, "radius", shape);
    requirePositive(shape.length, "length", shape);
    const btScalar m = std::min(btScalar(margin), btScalar(std::min(shape.radius, shape.length / 2) / 2));
    auto cyl = std::make_unique<btCylinderShapeZ>(
        btVector3(btScalar(shape.radius), btScalar(shape.radius), btScalar(shape.length / 2)));
    cyl->setMargin(m);
    shape_ = std::move(cyl);
    kind_ = BulletShapeKind::Convex;
    core_.kind = ConvexCore::Kind::Cylinder;
    core_.radius = shape.radius - double(m);
    core_.half = {0, 0, shape.length / 2 - double(m)};
    core_.rounding = double(m);
}

void BulletShape::makeSphere(const geometry::Shape& shape) {
    requirePositive(shape.radius, "radius", shape);
    // A sphere's margin is its radius (the core is a point): exact, nothing to set.
    shape_ = std::make_unique<btSphereShape>(btScalar(shape.radius));
    kind_ = BulletShapeKind::Convex;
    core_.kind = ConvexCore::Kind::Point;
    core_.rounding = shape.radius;
}

void BulletShape::makeCapsule(const geometry::Shape& shape) {
    requirePositive(shape.radius, "radius", shape);
    if (shape.length < 0.0)
        throw std::invalid_argument("collision shape capsule: length must not be negative, got " +
                                    std::to_string(shape.length));
    // Likewise exact: the core is the axis segment, the margin is the radius.
    shape_ = std::make_unique<btCapsuleShapeZ>(btScalar(shape.radius), btScalar(shape.length));
    kind_ = BulletShapeKind::Convex;
    core_.kind = shape.length > 0 ? ConvexCore::Kind::Segment : ConvexCore::Kind::Point;
    core_.half = {0, 0, shape.length / 2};
    core_.rounding = shape.radius;
}

void BulletShape::makeConvexMesh(const geometry::Shape& shape, double margin) {
    const geometry::TriangleMesh& mesh = requireMesh(shape);
    std::vector<double> coords;
    coords.reserve(mesh.vertices.size() * 3);
    for (const auto& v : mesh.vertices)
        for (int i = 0; i < 3; ++i) coords.push_back(v[i]);
    // Bullet's shape gives the bounds, and the points' bounds are their hull's: the points go in as
    // they are (a robot link's mesh is its hull already). The core is the hull shrunk by the margin
    // (faces moved inwards), rounded by the shrink actually applied; a hull too thin to shrink
    // keeps its full size and is rounded by the margin instead (then it is margin-inflated).
    auto convex = std::make_unique<btConvexHullShape>();
    for (const auto& v : mesh.vertices)
        convex->addPoint(btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())), false);
    convex->recalcLocalAabb();
    convex->setMargin(btScalar(margin));
    btConvexHullComputer hull;
    const btScalar applied = hull.compute(coords.data(), int(3 * sizeof(double)), int(mesh.vertices.size()),
                                          btScalar(margin), btScalar(0.3));
    const bool useShrunk = applied > btScalar(0.5 * margin) && hull.vertices.size() > 0;
    if (!useShrunk) hull.compute(coords.data(), int(3 * sizeof(double)), int(mesh.vertices.size()), 0, 0);
    if (hull.vertices.size() == 0)
        throw std::invalid_argument("collision shape mesh '" + shape.meshPath + "': no convex hull");
    core_.kind = ConvexCore::Kind::Polytope;
    for (int i = 0; i < hull.vertices.size(); ++i)
        core_.points.emplace_back(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
    core_.rounding = useShrunk ? double(applied) : margin;
    shape_ = std::move(convex);
    kind_ = BulletShapeKind::Convex;
}

void BulletShape::makeTriangleMesh(const geometry::Shape& shape, double margin) {
    const geometry::TriangleMesh& mesh = requireMesh(shape);
    if (mesh.triangles.empty())
        throw std::invalid_argument("collision shape mesh '" + shape.meshPath +
                                    "' has no triangles (a fixture mesh needs faces)");
    vertices_.reserve(mesh.vertices.size() * 3);
    for (const auto& v : mesh.vertices)
        for (int i = 0; i < 3; ++i) vertices_.push_back(btScalar(v[i]));
    indices_.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) {
            if (t[std::size_t(i)] >= mesh.vertices.size())
                throw std::invalid_argument("collision shape mesh '" + shape.meshPath +
                                            "': triangle index out of range");
            indices_.push_back(int(t[std::size_t(i)]));
        }
    meshInterface_ = std::make_unique<btTriangleIndexVertexArray>(
        int(mesh.triangles.size()), indices_.data(), int(3 * sizeof(int)), int(mesh.vertices.size()),
        vertices_.data(), int(3 * sizeof(btScalar)));
    auto bvh = std::make_unique<btBvhTriangleMeshShape>(meshInterface_.get(), true, true);
    bvh->setMargin(btScalar(margin));
    shape_ = std::move(bvh);
    kind_ = BulletShapeKind::Concave;
}

const btBoxShape* BulletShape::box() const {
    return kind_ == BulletShapeKind::Box ? static_cast<const btBoxShape*>(shape_.get()) : nullptr;
}

const btBvhTriangleMeshShape* BulletShape::concave() const {
    return kind_ == BulletShapeKind::Concave ? static_cast<const btBvhTriangleMeshShape*>(shape_.get())
                                             : nullptr;
}

}  // namespace hbf::collision
