#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hbf::geometry {

// A triangle soup in the body frame, metres. Shared read-only between shapes, scenes and threads.
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    Eigen::AlignedBox3d bounds() const;
};

enum class ShapeKind { Box, Cylinder, Sphere, Capsule, Mesh };

const char* toString(ShapeKind kind);

// A collision/visual primitive in its own frame. Box: centred, full extents `size`. Cylinder and
// capsule: centred, axis along local z, `radius` and `length` (capsule length excludes the caps).
// Sphere: centred, `radius`. Mesh: vertices as loaded and scaled, frame as in the file.
struct Shape {
    ShapeKind kind = ShapeKind::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    double radius = 0.0;
    double length = 0.0;
    std::shared_ptr<const TriangleMesh> mesh;
    std::string meshPath;  // as written in the scene / URDF (informational, for saving and errors)

    static Shape box(double sx, double sy, double sz);
    static Shape cylinder(double radius, double length);
    static Shape sphere(double radius);
    static Shape capsule(double radius, double length);
    static Shape fromMesh(std::shared_ptr<const TriangleMesh> mesh, std::string path = {});

    // Axis-aligned bounds in the shape's own frame.
    Eigen::AlignedBox3d localBounds() const;
    // Axis-aligned bounds of the shape placed at `pose`.
    Eigen::AlignedBox3d worldBounds(const Eigen::Isometry3d& pose) const;
};

}  // namespace hbf::geometry
