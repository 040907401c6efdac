#pragma once

// Internal to core/collision: the exact narrow phase for convex shapes, in double precision.
//
// Every convex shape is a *core* (a point, segment, box, cylinder, convex polytope or triangle)
// swept by a ball of radius `rounding`: a sphere is a point with its radius, a capsule a segment
// with its radius, and boxes, cylinders and hulls are shrunk by the collision margin and rounded
// by it (so they are exact except within margin·(√3−1) of an edge or corner). Two shapes
// interpenetrate by more than t exactly when their cores are closer than
// roundingA + roundingB − t, and that core distance is what GJK computes reliably: the cores of
// two shapes in shallow contact are apart, where GJK converges, and cores that meet mean a
// penetration of at least the summed rounding (> t). Bullet's own float GJK/EPA misjudged
// shallow sphere–cylinder contacts by millimetres in our accuracy tests, which is why this
// exists; Bullet remains in charge of bounds, box–box clipping and triangle-mesh BVHs.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace hbf::collision {

struct ConvexCore {
    enum class Kind { Point, Segment, Box, Cylinder, Polytope, Triangle };
    Kind kind = Kind::Point;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();  // Box: half extents. Segment: (0, 0, half length).
    double radius = 0;                               // Cylinder: core radius (half.z: half length)
    std::vector<Eigen::Vector3d> points;             // Polytope vertices
    Eigen::Vector3d triangle[3];                     // Triangle vertices (no allocation per triangle)
    double rounding = 0;

    // Support point in the core's own frame: the farthest point along d.
    Eigen::Vector3d support(const Eigen::Vector3d& d) const;
};

// A core at a world pose.
struct PlacedCore {
    const ConvexCore* core;
    const Eigen::Isometry3d* pose;
    Eigen::Vector3d support(const Eigen::Vector3d& dWorld) const {
        return *pose * core->support(pose->linear().transpose() * dWorld);
    }
    Eigen::Vector3d centre() const { return pose->translation(); }
};

// Exact (to 1e-7 m) distance between two placed cores; 0 when they intersect. With `threshold`
// >= 0 the iteration stops as soon as the distance is known to be above or below it, and the
// returned value is only meaningful relative to the threshold.
double coreDistance(const PlacedCore& a, const PlacedCore& b, double threshold = -1.0);

// Distance between the segments p1-q1 and p2-q2 (a point when its ends coincide), in closed form:
// what coreDistance computes for two point or segment cores, without iterating.
double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                       const Eigen::Vector3d& q2);

// True when the shapes (cores plus rounding) interpenetrate by more than `tolerance`.
bool coresPenetrate(const PlacedCore& a, const PlacedCore& b, double tolerance);

}  // namespace hbf::collision
