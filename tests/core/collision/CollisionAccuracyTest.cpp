// Bullet-based pair tests against exact geometry on thousands of random samples. The documented
// tolerance (docs/collision-and-motion.md): bodies count as colliding when they interpenetrate by
// more than CollisionOptions::tolerance (0.1 mm); the answer agrees with the exact test whenever the
// exact signed distance is farther than a band from that threshold: 1 µm for spheres and capsules
// and for Bullet's box–box clipper, margin·(√3−1) ≈ 0.22 mm where boxes, cylinders and hulls are
// rounded at edges and corners.

#include "ExactGeometry.h"

#include "collision/BulletShape.h"
#include "collision/CollisionWorld.h"
#include "collision/ConvexCore.h"
#include "collision/PairTest.h"
#include "geometry/Shape.h"
#include "util/Random.h"

#include <gtest/gtest.h>

#include <memory>

using namespace hbf;
using namespace hbf::collision;
using namespace hbf::testsupport;

namespace {

constexpr double kMargin = 0.0003;
constexpr double kTolerance = 1e-4;
constexpr double kExact = 1e-6;
const double kRounded = kMargin * (std::sqrt(3.0) - 1.0) + 1e-6;

struct Tally {
    double band = kExact;
    int samples = 0, colliding = 0, free = 0, inBand = 0, wrong = 0;
    double worst = 0;  // exact signed distance of the worst disagreement, distance from the threshold

    void add(double exactSigned, bool said) {
        ++samples;
        const double fromThreshold = exactSigned + kTolerance;  // < 0: should collide
        if (std::abs(fromThreshold) <= band) {
            ++inBand;
            return;
        }
        const bool should = fromThreshold < 0;
        (should ? colliding : free)++;
        if (should != said) {
            ++wrong;
            worst = std::max(worst, std::abs(fromThreshold));
        }
    }
    void expectGood(const char* what) const {
        EXPECT_EQ(wrong, 0) << what << ": " << wrong << " of " << samples << " disagree, worst "
                            << worst * 1000 << " mm beyond the threshold";
        // The samples must exercise both answers, many near contact.
        EXPECT_GT(colliding, samples / 8) << what;
        EXPECT_GT(free, samples / 8) << what;
    }
};

Eigen::Vector3d randomHalfExtents(Rng& rng) {
    return {rng.uniform(0.01, 0.25), rng.uniform(0.01, 0.25), rng.uniform(0.01, 0.25)};
}

// Places b so that roughly half of the pairs overlap, with plenty near contact.
geometry::Pose nearPose(Rng& rng, double reach) {
    geometry::Pose p = geometry::Pose::Identity();
    p.linear() = randomRotation(rng).toRotationMatrix();
    Eigen::Vector3d dir(rng.normal(), rng.normal(), rng.normal());
    p.translation() = dir.normalized() * rng.uniform(0.0, reach);
    return p;
}

bool penetrate(const BulletShape& a, const geometry::Pose& pa, const BulletShape& b, const geometry::Pose& pb,
               bool forceCores = false) {
    PairTestOptions opt;
    opt.tolerance = kTolerance;
    opt.forceCores = forceCores;
    return shapesPenetrate(PlacedShape(a, pa), PlacedShape(b, pb), opt);
}

geometry::Pose at(const Eigen::Vector3d& c) {
    geometry::Pose p = geometry::Pose::Identity();
    p.translation() = c;
    return p;
}

void boxBoxSamples(int n, bool forceCores, const char* what) {
    Rng rng(forceCores ? 11 : 7);
    Tally tally;
    tally.band = forceCores ? kRounded : kExact;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d ha = randomHalfExtents(rng), hb = randomHalfExtents(rng);
        const geometry::Pose pa = randomPose(rng, Eigen::Vector3d::Zero(), 0.0);
        const geometry::Pose pb = nearPose(rng, 0.8 * (ha.norm() + hb.norm()));
        const BulletShape a(geometry::Shape::box(2 * ha.x(), 2 * ha.y(), 2 * ha.z()), kMargin, true);
        const BulletShape b(geometry::Shape::box(2 * hb.x(), 2 * hb.y(), 2 * hb.z()), kMargin, true);
        const double pen = boxBoxPenetration(ha, pa, hb, pb);
        tally.add(-pen, penetrate(a, pa, b, pb, forceCores));
    }
    tally.expectGood(what);
}

}  // namespace

TEST(CollisionAccuracy, BoxBoxAgreesWithSeparatingAxisTestOn20000Samples) {
    boxBoxSamples(20000, false, "box-box (Bullet's box-box clipper)");
}

TEST(CollisionAccuracy, BoxBoxThroughRoundedCoresAgreesWithSeparatingAxisTest) {
    // The margin inside the box rounds its edges and corners; the band covers that.
    boxBoxSamples(5000, true, "box-box (rounded cores)");
}

TEST(CollisionAccuracy, SphereSphereIsExact) {
    Rng rng(3);
    Tally tally;
    for (int i = 0; i < 5000; ++i) {
        const double ra = rng.uniform(0.01, 0.2), rb = rng.uniform(0.01, 0.2);
        const geometry::Pose pb = nearPose(rng, 1.3 * (ra + rb));
        const BulletShape a(geometry::Shape::sphere(ra), kMargin, true), b(geometry::Shape::sphere(rb), kMargin, true);
        tally.add(pb.translation().norm() - ra - rb, penetrate(a, geometry::Pose::Identity(), b, pb));
    }
    tally.expectGood("sphere-sphere");
}

TEST(CollisionAccuracy, SphereBoxAgreesWithClosestPoint) {
    Rng rng(4);
    Tally tally;
    tally.band = kRounded;
    for (int i = 0; i < 5000; ++i) {
        const Eigen::Vector3d h = randomHalfExtents(rng);
        const double r = rng.uniform(0.01, 0.2);
        const geometry::Pose pb = randomPose(rng, Eigen::Vector3d::Zero(), 0.0);
        const Eigen::Vector3d c = nearPose(rng, 1.0 * (h.norm() + r)).translation();
        const BulletShape box(geometry::Shape::box(2 * h.x(), 2 * h.y(), 2 * h.z()), kMargin, true);
        const BulletShape sphere(geometry::Shape::sphere(r), kMargin, true);
        tally.add(sphereBoxDistance(c, r, h, pb), penetrate(sphere, at(c), box, pb));
    }
    tally.expectGood("sphere-box");
}

TEST(CollisionAccuracy, SphereCylinderAgreesWithExactDistance) {
    Rng rng(5);
    Tally tally;
    tally.band = kRounded;
    for (int i = 0; i < 5000; ++i) {
        const double R = rng.uniform(0.01, 0.2), L = rng.uniform(0.02, 0.4), r = rng.uniform(0.01, 0.2);
        const geometry::Pose pc = randomPose(rng, Eigen::Vector3d::Zero(), 0.0);
        const Eigen::Vector3d c = nearPose(rng, 1.0 * (std::hypot(R, L / 2) + r)).translation();
        const BulletShape cyl(geometry::Shape::cylinder(R, L), kMargin, true);
        const BulletShape sphere(geometry::Shape::sphere(r), kMargin, true);
        tally.add(sphereCylinderDistance(c, r, R, L, pc), penetrate(sphere, at(c), cyl, pc));
    }
    tally.expectGood("sphere-cylinder");
}

TEST(CollisionAccuracy, CapsuleCapsuleAgreesWithSegmentDistance) {
    Rng rng(6);
    Tally tally;
    for (int i = 0; i < 5000; ++i) {
        const double ra = rng.uniform(0.01, 0.1), la = rng.uniform(0.0, 0.4);
        const double rb = rng.uniform(0.01, 0.1), lb = rng.uniform(0.0, 0.4);
        const geometry::Pose pa = randomPose(rng, Eigen::Vector3d::Zero(), 0.0);
        const geometry::Pose pb = nearPose(rng, 0.8 * (ra + rb + la / 2 + lb / 2));
        const BulletShape a(geometry::Shape::capsule(ra, la), kMargin, true);
        const BulletShape b(geometry::Shape::capsule(rb, lb), kMargin, true);
        tally.add(capsuleCapsuleDistance(ra, la, pa, rb, lb, pb), penetrate(a, pa, b, pb));
    }
    tally.expectGood("capsule-capsule");
}

TEST(CollisionAccuracy, ClosedFormSegmentDistanceAgreesWithGjk) {
    // checkSegment's clearance bound uses it for sphere and capsule pairs instead of coreDistance.
    Rng rng(17);
    ConvexCore seg;
    seg.kind = ConvexCore::Kind::Segment;
    ConvexCore seg2 = seg;
    for (int i = 0; i < 20000; ++i) {
        seg.half.z() = i % 5 == 0 ? 0.0 : rng.uniform(0.0, 0.3);
        seg2.half.z() = i % 7 == 0 ? 0.0 : rng.uniform(0.0, 0.3);
        const geometry::Pose pa = randomPose(rng, Eigen::Vector3d::Zero(), 0.0);
        geometry::Pose pb = nearPose(rng, 0.5);
        if (i % 11 == 0) pb.linear() = pa.linear();  // parallel segments
        auto ends = [](const ConvexCore& c, const geometry::Pose& p, Eigen::Vector3d& a, Eigen::Vector3d& b) {
            a = p * Eigen::Vector3d(0, 0, -c.half.z());
            b = p * Eigen::Vector3d(0, 0, c.half.z());
        };
        Eigen::Vector3d a1, b1, a2, b2;
        ends(seg, pa, a1, b1);
        ends(seg2, pb, a2, b2);
        const double closed = hbf::collision::segmentDistance(a1, b1, a2, b2);
        const double gjk = coreDistance({&seg, &pa}, {&seg2, &pb});
        ASSERT_NEAR(closed, gjk, 1e-6) << "pair " << i;
    }
}

namespace {

std::shared_ptr<geometry::TriangleMesh> boxMesh(const Eigen::Vector3d& h) {
    auto m = std::make_shared<geometry::TriangleMesh>();
    for (int i = 0; i < 8; ++i)
        m->vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    const std::uint32_t faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& f : faces) m->triangles.push_back({f[0], f[1], f[2]});
    return m;
}

bool inside(const Eigen::Vector3d& hOuter, const geometry::Pose& outer, const Eigen::Vector3d& hInner,
            const geometry::Pose& inner) {
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner((i & 1) ? hInner.x() : -hInner.x(), (i & 2) ? hInner.y() : -hInner.y(),
                                     (i & 4) ? hInner.z() : -hInner.z());
        const Eigen::Vector3d p = outer.inverse() * (inner * corner);
        if ((p.cwiseAbs() - hOuter).maxCoeff() > 0.001) return false;
    }
    return true;
}

}  // namespace

TEST(CollisionAccuracy, ConvexHullObjectAgainstBoxFixtureMatchesBoxes) {
    // A movable object given as a mesh collides as its hull; the hull's outer margin is compensated.
    Rng rng(8);
    Tally tally;
    tally.band = kRounded;
    for (int i = 0; i < 3000; ++i) {
        CollisionWorld world;
        const Eigen::Vector3d ha = randomHalfExtents(rng), hb = randomHalfExtents(rng);
        const geometry::Pose pa = randomPose(rng, Eigen::Vector3d::Zero(), 0.0);
        world.addFixture("box", geometry::Shape::box(2 * ha.x(), 2 * ha.y(), 2 * ha.z()), pa);
        const int o = world.addObject("hull", geometry::Shape::fromMesh(boxMesh(hb), "box.obj"));
        const geometry::Pose pb = nearPose(rng, 0.8 * (ha.norm() + hb.norm()));
        tally.add(-boxBoxPenetration(ha, pa, hb, pb), world.objectCollides(o, pb, {}));
    }
    tally.expectGood("hull-box");
}

TEST(CollisionAccuracy, BoxObjectAgainstTriangleMeshFixtureMatchesBoxes) {
    // Fixture meshes are surfaces: a body entirely inside a closed mesh touches no triangle, so
    // samples within 1 mm of being inside are left out (documented limitation).
    Rng rng(9);
    Tally tally;
    tally.band = kRounded;
    int skipped = 0;
    for (int i = 0; i < 3000; ++i) {
        CollisionWorld world;
        const Eigen::Vector3d ha = randomHalfExtents(rng), hb = randomHalfExtents(rng);
        const geometry::Pose pa = randomPose(rng, Eigen::Vector3d::Zero(), 0.0);
        world.addFixture("mesh", geometry::Shape::fromMesh(boxMesh(ha), "box.obj"), pa);
        const int o = world.addObject("box", geometry::Shape::box(2 * hb.x(), 2 * hb.y(), 2 * hb.z()));
        const geometry::Pose pb = nearPose(rng, 0.8 * (ha.norm() + hb.norm()));
        if (inside(ha, pa, hb, pb)) {
            ++skipped;
            continue;
        }
        tally.add(-boxBoxPenetration(ha, pa, hb, pb), world.objectCollides(o, pb, {}));
    }
    tally.expectGood("box-mesh");
    EXPECT_LT(skipped, 600);
}
