#include "geometry/ConvexHull.h"

#include "util/Random.h"

#include <gtest/gtest.h>

#include <set>

namespace hbf::geometry {
namespace {

std::vector<Eigen::Vector3d> cubeCorners(double s = 1.0) {
    std::vector<Eigen::Vector3d> c;
    for (int i = 0; i < 8; ++i) c.emplace_back(s * (i & 1), s * ((i >> 1) & 1), s * ((i >> 2) & 1));
    return c;
}

// Bullet computes the hull on a grid of 1/10216 of the points' extent along each axis: how far an
// input point may lie outside the hull along direction d.
double gridTolerance(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& d) {
    Eigen::AlignedBox3d box;
    for (const auto& p : pts) box.extend(p);
    return d.cwiseAbs().dot(box.sizes()) / 10216.0;
}
double gridTolerance(const std::vector<Eigen::Vector3d>& pts) {
    return gridTolerance(pts, Eigen::Vector3d::Ones());
}

// Closed, consistently wound, convex: every edge shared by exactly two faces in opposite
// directions, and every hull vertex on or below every face plane (within float round-off).
void expectValidHull(const ConvexHull& h, double tol = 1e-6) {
    ASSERT_EQ(h.dimension, 3);
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& t : h.mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            const auto e = std::make_pair(t[static_cast<std::size_t>(k)],
                                          t[static_cast<std::size_t>((k + 1) % 3)]);
            EXPECT_TRUE(edges.insert(e).second) << "edge used twice in one direction";
        }
    }
    for (const auto& [a, b] : edges) EXPECT_TRUE(edges.count({b, a})) << "open edge";
    const std::size_t v = h.mesh.vertices.size(), f = h.mesh.triangles.size();
    EXPECT_EQ(v + f - edges.size() / 2, 2u) << "Euler characteristic of a sphere";
    for (const auto& p : h.mesh.vertices) EXPECT_TRUE(h.contains(p, tol));
}

TEST(ConvexHullTest, CubeHasEightVertices) {
    auto pts = cubeCorners();
    // Interior points, face centres and edge midpoints are not hull vertices.
    pts.emplace_back(0.5, 0.5, 0.5);
    pts.emplace_back(0.5, 0.5, 0.0);
    pts.emplace_back(1.0, 0.5, 1.0);
    pts.emplace_back(0.2, 0.7, 0.4);
    pts.push_back(pts[3]);  // duplicate
    const ConvexHull h = computeConvexHull(pts);
    expectValidHull(h);
    EXPECT_EQ(h.mesh.vertices.size(), 8u);
    EXPECT_EQ(h.mesh.triangles.size(), 12u);
    EXPECT_TRUE(h.contains({0.5, 0.5, 0.5}));
    EXPECT_FALSE(h.contains({1.01, 0.5, 0.5}));
}

TEST(ConvexHullTest, RandomCloudsContainEveryInputPoint) {
    Rng rng(42);
    for (int trial = 0; trial < 10; ++trial) {
        std::vector<Eigen::Vector3d> pts;
        const int n = 50 + static_cast<int>(rng.below(1000));
        for (int i = 0; i < n; ++i) {
            // Points on and in a sphere: many hull vertices, many near-coplanar faces.
            Eigen::Vector3d p(rng.normal(), rng.normal(), rng.normal());
            p = p.normalized() * (i % 3 == 0 ? rng.uniform01() : 1.0);
            pts.push_back(p * 0.2 + Eigen::Vector3d(1.0, -2.0, 0.5));
        }
        const ConvexHull h = computeConvexHull(pts);
        expectValidHull(h);
        const double tol = gridTolerance(pts);
        for (const auto& p : pts) EXPECT_TRUE(h.contains(p, tol));
    }
}

TEST(ConvexHullTest, GridOfCoplanarFacePointsStaysConvex) {
    // Many exactly coplanar points on each face of a box: faces must merge, not split into slivers.
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j)
            for (int k = 0; k <= 10; ++k)
                if (i == 0 || i == 10 || j == 0 || j == 10 || k == 0 || k == 10)
                    pts.emplace_back(0.03 * i, 0.02 * j, 0.01 * k);
    const ConvexHull h = computeConvexHull(pts);
    expectValidHull(h);
    EXPECT_EQ(h.mesh.vertices.size(), 8u);
}

TEST(ConvexHullTest, DegenerateInputs) {
    EXPECT_EQ(computeConvexHull(std::vector<Eigen::Vector3d>{}).dimension, -1);

    const ConvexHull point = computeConvexHull({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
    EXPECT_EQ(point.dimension, 0);
    EXPECT_EQ(point.mesh.vertices.size(), 1u);

    const ConvexHull line = computeConvexHull({{0, 0, 0}, {1, 1, 1}, {0.5, 0.5, 0.5}, {2, 2, 2}});
    EXPECT_EQ(line.dimension, 1);
    ASSERT_EQ(line.mesh.vertices.size(), 2u);
    EXPECT_TRUE(line.mesh.triangles.empty());

    // A square with its centre and an edge midpoint, tilted out of any axis plane.
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    std::vector<Eigen::Vector3d> flat{{0, 0, 0}, {1, 0, 0},     {1, 1, 0},
                                      {0, 1, 0}, {0.5, 0.5, 0}, {0.5, 0, 0}};
    for (auto& p : flat) p = r * p;
    const ConvexHull plane = computeConvexHull(flat);
    EXPECT_EQ(plane.dimension, 2);
    // The polygon once each way; its corners are the square's (within Bullet's grid).
    EXPECT_EQ(plane.mesh.triangles.size(), 2 * (plane.mesh.vertices.size() - 2));
    for (int corner = 0; corner < 4; ++corner) {
        double nearest = 1e300;
        for (const auto& v : plane.mesh.vertices)
            nearest = std::min(nearest, (v - flat[corner]).norm());
        EXPECT_LE(nearest, gridTolerance(flat)) << "corner " << corner;
    }

    // Non-finite points are ignored rather than poisoning the hull.
    auto withNan = cubeCorners();
    withNan.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    EXPECT_EQ(computeConvexHull(withNan).mesh.vertices.size(), 8u);
}

TEST(ConvexHullTest, NearlyFlatBoxIsStillSolid) {
    const auto pts = cubeCorners();
    std::vector<Eigen::Vector3d> thin;
    for (auto p : pts)
        thin.emplace_back(p.x(), p.y(), p.z() * 1e-6);  // a 1 micrometre sheet of 1 m
    const ConvexHull h = computeConvexHull(thin);
    expectValidHull(h, 1e-12);
    EXPECT_EQ(h.mesh.vertices.size(), 8u);
}

TEST(ConvexHullTest, ThinSlabsKeepEveryExtremePoint) {
    // Random points in a 6 m x 6 m x 30 um slab: sliver side faces. Whatever the triangulation,
    // the hull's vertices must span the input (what collision uses) to Bullet's grid on each axis:
    // compare support functions.
    Rng rng(8);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<Eigen::Vector3d> pts;
        for (int i = 0; i < 200; ++i) {
            pts.emplace_back(10 + rng.uniform(-3, 3), rng.uniform(-3, 3), 3e-5 * rng.uniform01());
        }
        const ConvexHull h = computeConvexHull(pts);
        ASSERT_EQ(h.dimension, 3);
        for (int k = 0; k < 500; ++k) {
            const Eigen::Vector3d d =
                Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
            double in = -1e300, hull = -1e300;
            for (const auto& p : pts) in = std::max(in, d.dot(p));
            for (const auto& v : h.mesh.vertices) hull = std::max(hull, d.dot(v));
            EXPECT_LE(in - hull, gridTolerance(pts, d));
        }
    }
}

}  // namespace
}  // namespace hbf::geometry
