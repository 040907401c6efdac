#include "geometry/Shape.h"

#include <utility>

namespace hbf::geometry {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
    Eigen::AlignedBox3d box;
    for (const auto& v : vertices) box.extend(v);
    return box;
}

const char* toString(ShapeKind kind) {
    switch (kind) {
        case ShapeKind::Box: return "box";
        case ShapeKind::Cylinder: return "cylinder";
        case ShapeKind::Sphere: return "sphere";
        case ShapeKind::Capsule: return "capsule";
        case ShapeKind::Mesh: return "mesh";
    }
    return "?";
}

Shape Shape::box(double sx, double sy, double sz) {
    Shape s;
    s.kind = ShapeKind::Box;
    s.size = {sx, sy, sz};
    return s;
}

Shape Shape::cylinder(double radius, double length) {
    Shape s;
    s.kind = ShapeKind::Cylinder;
    s.radius = radius;
    s.length = length;
    return s;
}

Shape Shape::sphere(double radius) {
    Shape s;
    s.kind = ShapeKind::Sphere;
    s.radius = radius;
    return s;
}

Shape Shape::capsule(double radius, double length) {
    Shape s;
    s.kind = ShapeKind::Capsule;
    s.radius = radius;
    s.length = length;
    return s;
}

Shape Shape::fromMesh(std::shared_ptr<const TriangleMesh> mesh, std::string path) {
    Shape s;
    s.kind = ShapeKind::Mesh;
    s.mesh = std::move(mesh);
    s.meshPath = std::move(path);
    return s;
}

Eigen::AlignedBox3d Shape::localBounds() const {
    switch (kind) {
        case ShapeKind::Box: return {-size / 2, size / 2};
        case ShapeKind::Cylinder: {
            const Eigen::Vector3d h(radius, radius, length / 2);
            return {-h, h};
        }
        case ShapeKind::Sphere: return {Eigen::Vector3d::Constant(-radius), Eigen::Vector3d::Constant(radius)};
        case ShapeKind::Capsule: {
            const Eigen::Vector3d h(radius, radius, length / 2 + radius);
            return {-h, h};
        }
        case ShapeKind::Mesh: return mesh ? mesh->bounds() : Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    }
    return {};
}

Eigen::AlignedBox3d Shape::worldBounds(const Eigen::Isometry3d& pose) const {
    const Eigen::AlignedBox3d local = localBounds();
    Eigen::AlignedBox3d world;
    for (int i = 0; i < 8; ++i) {
        world.extend(pose * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    }
    return world;
}

}  // namespace hbf::geometry
