#include "geometry/ConvexHull.h"

#include <LinearMath/btConvexHullComputer.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdint>

namespace hbf::geometry {

namespace {

// Points closer than this fraction of the input's extent to a line or a plane through it count as
// on it (round-off of double coordinates). A thicker set that Bullet's grid flattens (a tilted flat
// mesh read as floats) is flat too: Bullet then gives it two faces.
constexpr double kFlatness = 1e-9;

// The directions of least spread of a point set, from its scatter matrix: col(2) the normal of the
// best plane, col(1) the second; and the widths of the set along them.
struct Spread {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns by decreasing spread
    Eigen::Vector3d widths = Eigen::Vector3d::Zero();
};

Spread spreadOf(const std::vector<Eigen::Vector3d>& points) {
    Spread s;
    for (const Eigen::Vector3d& p : points) s.centroid += p;
    s.centroid /= double(points.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points)
        scatter += (p - s.centroid) * (p - s.centroid).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    for (int k = 0; k < 3; ++k) s.axes.col(k) = eigen.eigenvectors().col(2 - k);  // ascending
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d local = s.axes.transpose() * (p - s.centroid);
        lo = lo.cwiseMin(local);
        hi = hi.cwiseMax(local);
    }
    s.widths = hi - lo;
    return s;
}

// Bullet's hull of the points as a closed triangle mesh: each face (a cycle of edges, wound
// counter-clockwise seen from outside) as a triangle fan. `toWorld` maps Bullet's coordinates back
// when the points were given in another frame.
void hullMesh(const std::vector<Eigen::Vector3d>& points, const Eigen::Isometry3d& toWorld,
              ConvexHull& out, int& faces) {
    std::vector<double> coords;
    coords.reserve(3 * points.size());
    for (const Eigen::Vector3d& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    btConvexHullComputer hull;
    hull.compute(coords.data(), int(3 * sizeof(double)), int(points.size()), 0, 0);
    for (int v = 0; v < hull.vertices.size(); ++v) {
        const btVector3& b = hull.vertices[v];
        out.mesh.vertices.push_back(toWorld * Eigen::Vector3d(b.x(), b.y(), b.z()));
    }
    faces = hull.faces.size();
    std::vector<std::uint32_t> cycle;
    for (int f = 0; f < faces; ++f) {
        cycle.clear();
        const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
        const btConvexHullComputer::Edge* edge = first;
        do {
            cycle.push_back(std::uint32_t(edge->getTargetVertex()));
            edge = edge->getNextEdgeOfFace();
        } while (edge != first);
        for (std::size_t k = 1; k + 1 < cycle.size(); ++k)
            out.mesh.triangles.push_back({cycle[0], cycle[k], cycle[k + 1]});
    }
}

}  // namespace

bool ConvexHull::contains(const Eigen::Vector3d& p, double tolerance) const {
    if (dimension != 3) return false;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices[t[0]];
        const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
        const double len = n.norm();
        if (len == 0) continue;
        if ((n / len).dot(p - a) > tolerance) return false;
    }
    return true;
}

ConvexHull computeConvexHull(const TriangleMesh& mesh) {
    return computeConvexHull(mesh.vertices);
}

ConvexHull computeConvexHull(const std::vector<Eigen::Vector3d>& input) {
    ConvexHull out;
    std::vector<Eigen::Vector3d> points;
    points.reserve(input.size());
    std::copy_if(input.begin(), input.end(), std::back_inserter(points),
                 [](const Eigen::Vector3d& p) { return p.allFinite(); });
    if (points.empty()) return out;
    const Spread spread = spreadOf(points);
    const double tolerance = kFlatness * spread.widths.maxCoeff();
    if (spread.widths.x() <= tolerance) {  // one distinct point
        out.dimension = 0;
        out.mesh.vertices.push_back(points.front());
        return out;
    }
    if (spread.widths.y() <= tolerance) {  // collinear: the two end points
        out.dimension = 1;
        const Eigen::Vector3d d = spread.axes.col(0);
        const auto [lo, hi] = std::minmax_element(
            points.begin(), points.end(), [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                return d.dot(a) < d.dot(b);
            });
        out.mesh.vertices = {*lo, *hi};
        return out;
    }
    int faces = 0;
    if (spread.widths.z() <= tolerance) {
        // Coplanar: Bullet's hull of the points in the plane's frame (exactly flat there), the
        // polygon once each way.
        Eigen::Isometry3d toWorld = Eigen::Isometry3d::Identity();
        toWorld.linear() = spread.axes;
        toWorld.translation() = spread.centroid;
        std::vector<Eigen::Vector3d> flat;
        for (const Eigen::Vector3d& p : points) {
            Eigen::Vector3d local = spread.axes.transpose() * (p - spread.centroid);
            local.z() = 0.0;
            flat.push_back(local);
        }
        hullMesh(flat, toWorld, out, faces);
        out.dimension = 2;
        return out;
    }
    hullMesh(points, Eigen::Isometry3d::Identity(), out, faces);
    // A set thinner than Bullet's grid across is flat to it: two faces, one each way.
    out.dimension = faces >= 4 ? 3 : 2;
    return out;
}

}  // namespace hbf::geometry
