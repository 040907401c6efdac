// CollisionWorld::checkSegment (conservative advancement along a joint-space segment) and the
// motion bounds of RobotGeometry::fromModel it rests on.
#include "collision/CollisionWorld.h"
#include "collision/RobotGeometry.h"
#include "geometry/Shape.h"
#include "robot/RobotModel.h"
#include "util/Random.h"

#include <gtest/gtest.h>

#include <string>

using namespace hbf;
using namespace hbf::collision;
using geometry::makePose;
using geometry::Shape;

namespace {

std::shared_ptr<const robot::RobotModel> model(const std::string& name) {
    return std::make_shared<const robot::RobotModel>(robot::RobotModel::builtin(name));
}

Eigen::VectorXd randomConfig(const RobotGeometry& g, Rng& rng) {
    Eigen::VectorXd q(g.dof());
    for (int i = 0; i < g.dof(); ++i) q[i] = rng.uniform(g.lower[i], g.upper[i]);
    return q;
}

// A table with a few boxes and cylinders on it, in reach of a robot at the origin.
struct Cluttered {
    CollisionWorld world;
    std::vector<ObjectPlacement> placed;
    int cup = -1;

    explicit Cluttered(const std::string& robot) {
        world.setRobot(RobotGeometry::fromModel(model(robot), makePose(0, 0, 0)));
        world.addFixture("table", Shape::box(1.6, 1.6, 0.04), makePose(0.3, 0, -0.021));
        world.addFixture("shelf", Shape::box(0.3, 0.6, 0.02), makePose(0.55, 0.1, 0.45));
        Rng rng(11);
        for (int i = 0; i < 8; ++i) {
            const int o = i % 2 == 0 ? world.addObject("box" + std::to_string(i), Shape::box(0.05, 0.07, 0.12))
                                     : world.addObject("cyl" + std::to_string(i), Shape::cylinder(0.03, 0.15));
            placed.push_back({o, makePose(rng.uniform(0.2, 0.7), rng.uniform(-0.4, 0.4), 0.07,
                                          rng.uniform(-3.0, 3.0))});
        }
        cup = world.addObject("cup", Shape::cylinder(0.03, 0.08));
    }
};

// The first sample of the segment (densify's order) in collision, testing each one.
int firstHit(const CollisionWorld& w, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
             const std::optional<Attachment>& held, std::span<const ObjectPlacement> objects,
             double resolution, bool withFixtures, bool interiorOnly) {
    const int steps = std::max(1, int(std::ceil((b - a).norm() / resolution)));
    for (int k = interiorOnly ? 1 : 0; k <= (interiorOnly ? steps - 1 : steps); ++k) {
        const Eigen::VectorXd q = k == steps ? b : k == 0 ? a : Eigen::VectorXd(a + (b - a) * (double(k) / steps));
        const bool hit = withFixtures ? w.robotCollides(q, held, objects) : w.robotCollidesWithObjects(q, held, objects);
        if (hit) return k;
    }
    return -1;
}

// Whether a configuration between sample k - 1 and sample k collides (tested 64 times denser).
bool grazedBefore(const CollisionWorld& w, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                  const std::optional<Attachment>& held, std::span<const ObjectPlacement> objects,
                  double resolution, bool withFixtures, int k) {
    const int steps = std::max(1, int(std::ceil((b - a).norm() / resolution)));
    for (int j = 1; j < 64; ++j) {
        const double t = (k - 1 + j / 64.0) / steps;
        const Eigen::VectorXd q = a + (b - a) * t;
        if (withFixtures ? w.robotCollides(q, held, objects) : w.robotCollidesWithObjects(q, held, objects))
            return true;
    }
    return false;
}

}  // namespace

TEST(SegmentCheck, FindsAGrazeBetweenTwoSamples) {
    // A 2 cm ball passes between two samples 5 cm apart of the gripper's straight slide: every
    // sample is free, the segment is not.
    CollisionWorld w;
    w.setRobot(RobotGeometry::fromModel(model("gripper"), makePose(0, 0, 0)));
    const RobotGeometry& g = w.robot();
    Eigen::VectorXd a = 0.5 * (g.lower + g.upper), b = a;
    b[0] += 0.2;
    // Where the hand is halfway between samples 1 and 2 (of 4), put a small ball under its
    // fingertips, touching it by 1 mm only there.
    const std::vector<geometry::Pose> at = w.linkPoses(a + (b - a) * 0.375);
    const int ball = w.addObject("ball", Shape::sphere(0.005));
    std::optional<int> found;
    // Find a height where the mid-point collides and samples 1 and 2 do not.
    for (double z = -0.3; z < 0.3 && !found; z += 0.0005) {
        const geometry::Pose pose = makePose(at[std::size_t(g.toolLink)].translation().x(),
                                             at[std::size_t(g.toolLink)].translation().y(), at[std::size_t(g.toolLink)].translation().z() + z);
        const std::vector<ObjectPlacement> one{{ball, pose}};
        if (!w.robotCollidesWithObjects(a + (b - a) * 0.375, {}, one)) continue;
        if (firstHit(w, a, b, {}, one, 0.05, false, false) >= 0) continue;
        const SegmentCheck r = w.checkSegment(a, b, {}, one, 0.05, false);
        EXPECT_FALSE(r.free);
        EXPECT_EQ(r.hitSample, 2);
        found = 1;
    }
    EXPECT_TRUE(found.has_value()) << "no grazing placement found";
}

TEST(MotionBounds, NoLinkOriginMovesFasterThanItsBound) {
    for (const std::string name : {"panda", "gripper", "pusher"}) {
        const auto m = model(name);
        const RobotGeometry g = RobotGeometry::fromModel(m, makePose(0.1, -0.2, 0.3, 0.7));
        ASSERT_TRUE(g.hasMotionBounds()) << name;
        Rng rng(9);
        double tightest = 0.0;
        for (int i = 0; i < 2000; ++i) {
            const Eigen::VectorXd a = randomConfig(g, rng);
            Eigen::VectorXd b = a;
            for (int j = 0; j < g.dof(); ++j) b[j] += rng.uniform(-0.4, 0.4);
            std::vector<geometry::Pose> pa, pb;
            g.linkPoses(a, pa);
            g.linkPoses(b, pb);
            for (int l = 0; l < g.linkCount(); ++l) {
                double bound = 0.0;
                for (int j = 0; j < g.dof(); ++j)
                    if ((g.movedBy[std::size_t(l)] >> j) & 1)
                        bound += (g.prismatic[std::size_t(j)] ? 1.0 : g.axisReach[std::size_t(l)][std::size_t(j)]) *
                                 std::abs(b[j] - a[j]);
                // A point 0.1 m from the link's origin, and the origin itself.
                for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0)}) {
                    double rotating = 0.0;
                    for (int j = 0; j < g.dof(); ++j)
                        if (((g.movedBy[std::size_t(l)] >> j) & 1) && !g.prismatic[std::size_t(j)])
                            rotating += p.norm() * std::abs(b[j] - a[j]);
                    const double moved = (pb[std::size_t(l)] * p - pa[std::size_t(l)] * p).norm();
                    ASSERT_LE(moved, bound + rotating + 1e-9) << name << " link " << g.linkNames[std::size_t(l)];
                    if (bound + rotating > 1e-6) tightest = std::max(tightest, moved / (bound + rotating));
                }
            }
        }
        // The bound is not vacuous: some motions come within a factor 2 of it.
        EXPECT_GT(tightest, 0.5) << name;
    }
}

TEST(SegmentCheck, AgreesWithTestingEverySampleAndSkipsFreeOnes) {
    for (const std::string name : {"panda", "gripper", "pusher"}) {
        Cluttered c(name);
        const CollisionWorld& w = c.world;
        Rng rng(21);
        long samples = 0, tested = 0;
        int free = 0, blocked = 0, grazes = 0;
        for (int i = 0; i < 240; ++i) {
            const Eigen::VectorXd a = randomConfig(w.robot(), rng);
            Eigen::VectorXd b = randomConfig(w.robot(), rng);
            if (i % 3 == 0) b = a + 0.2 * (b - a);  // short segments too
            std::optional<Attachment> held;
            if (i % 4 == 1 && w.robot().toolLink >= 0) held = Attachment{c.cup, makePose(0, 0, 0.06)};
            const bool withFixtures = i % 5 != 4;
            const bool interior = i % 7 == 3;
            const double res = i % 2 == 0 ? 0.005 : 0.02;
            const SegmentCheck r = w.checkSegment(a, b, held, c.placed, res, withFixtures, interior);
            const int expected = firstHit(w, a, b, held, c.placed, res, withFixtures, interior);
            // Never misses a colliding sample; may find a graze between two samples earlier.
            if (expected >= 0) {
                ASSERT_FALSE(r.free) << name << " segment " << i;
            }
            if (r.hitSample != expected) {
                ASSERT_FALSE(r.free);
                ASSERT_TRUE(expected < 0 || r.hitSample < expected) << name << " segment " << i;
                ASSERT_TRUE(grazedBefore(w, a, b, held, c.placed, res, withFixtures, r.hitSample))
                    << name << " segment " << i;
                ++grazes;
            }
            ASSERT_LE(r.tested, r.samples);
            samples += r.samples;
            tested += r.tested;
            (r.free ? free : blocked)++;
        }
        EXPECT_GT(free, 20) << name;
        EXPECT_GT(blocked, 5) << name;
        EXPECT_LT(grazes, 10) << name;
        // The clearance bound proves some samples free without testing them.
        EXPECT_LT(tested, samples * 9 / 10) << name << ": " << tested << " of " << samples;
    }
}

TEST(SegmentCheck, FreeSpaceSegmentsTestFewSamples) {
    // The Panda swinging high above an empty table: far from everything, most samples are skipped.
    auto m = model("panda");
    CollisionWorld w;
    w.setRobot(RobotGeometry::fromModel(m, makePose(0, 0, 0)));
    w.addFixture("table", Shape::box(1.6, 1.6, 0.04), makePose(0.3, 0, -0.021));
    Eigen::VectorXd a(7), b(7);
    a << -1.0, -0.3, 0, -1.5, 0, 1.2, 0.785;
    b << 1.0, -0.3, 0, -1.5, 0, 1.2, 0.785;
    const SegmentCheck r = w.checkSegment(a, b, {}, {}, 0.005, true);
    EXPECT_TRUE(r.free);
    EXPECT_EQ(r.samples, 401);
    EXPECT_LT(r.tested, r.samples / 3) << r.tested;
    const std::int64_t before = w.queryCount();
    w.checkSegment(a, b, {}, {}, 0.005, true);
    EXPECT_EQ(w.queryCount() - before, r.tested);
}

TEST(SegmentCheck, WithoutMotionBoundsEverySampleIsTested) {
    RobotGeometry g = RobotGeometry::fromModel(model("panda"), makePose(0, 0, 0));
    g.movedBy.clear();
    g.axisReach.clear();
    g.prismatic.clear();
    CollisionWorld w;
    w.setRobot(std::move(g));
    Eigen::VectorXd a(7), b(7);
    a << -1.0, -0.3, 0, -1.5, 0, 1.2, 0.785;
    b << 1.0, -0.3, 0, -1.5, 0, 1.2, 0.785;
    const SegmentCheck r = w.checkSegment(a, b, {}, {}, 0.005, true, true);
    EXPECT_TRUE(r.free);
    EXPECT_EQ(r.samples, 399);
    EXPECT_EQ(r.tested, 399);
    EXPECT_THROW(w.checkSegment(a, b, {}, {}, 0.0, true), std::invalid_argument);
    EXPECT_THROW(w.checkSegment(a, Eigen::VectorXd(3), {}, {}, 0.01, true), std::invalid_argument);
}
