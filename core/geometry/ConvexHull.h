#pragma once

#include "geometry/Shape.h"

#include <Eigen/Core>

#include <vector>

namespace hbf::geometry {

// A convex hull as a closed triangle mesh with outward (counter-clockwise) faces. Movable objects
// collide as their hull (fast, exact for convex shapes); fixtures keep their triangle mesh.
struct ConvexHull {
    TriangleMesh mesh;
    // 3: a proper solid. 2: all points coplanar (mesh is the polygon, both sides). 1: collinear
    // (mesh has the two end points, no triangle). 0: one distinct point. -1: no input.
    int dimension = -1;

    // Signed distance of p to the hull's boundary planes (> 0 outside); only for dimension 3.
    bool contains(const Eigen::Vector3d& p, double tolerance = 1e-9) const;
};

// Bullet's btConvexHullComputer: exact integer arithmetic on a grid of 1/10216 of the points'
// extent along each axis, so duplicate, coplanar and collinear points give no slivers or flipped
// faces. The hull's vertices are Bullet's (on that grid), so every input point lies within about
// 1/10000 of the extent of the hull, which is exactly convex up to float round-off. Non-finite
// points are ignored; flatness (dimension < 3) is judged at 1e-9 of the extent.
ConvexHull computeConvexHull(const std::vector<Eigen::Vector3d>& points);
ConvexHull computeConvexHull(const TriangleMesh& mesh);

}  // namespace hbf::geometry
