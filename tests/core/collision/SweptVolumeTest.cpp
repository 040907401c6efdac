#include "TestRobots.h"

#include "collision/CollisionWorld.h"
#include "collision/SweptVolume.h"
#include "geometry/Shape.h"
#include "util/Random.h"

#include <gtest/gtest.h>

using namespace hbf;
using namespace hbf::collision;
using geometry::makePose;
using geometry::Shape;

namespace {

struct Scene {
    CollisionWorld world;
    int block = 0, ball = 0, cup = 0;
    Scene() {
        world.setRobot(testsupport::planarArm(3, 0.25));
        block = world.addObject("block", Shape::box(0.06, 0.08, 0.2));
        ball = world.addObject("ball", Shape::sphere(0.04));
        cup = world.addObject("cup", Shape::cylinder(0.03, 0.08));
    }
};

// Two straight joint-space segments sampled every 0.02 rad at most.
std::vector<Eigen::VectorXd> sweepConfigurations() {
    const std::vector<Eigen::VectorXd> corners{Eigen::Vector3d(-1.2, 0.4, 0.3), Eigen::Vector3d(0.2, -0.8, 1.1),
                                               Eigen::Vector3d(1.5, 0.2, -0.4)};
    std::vector<Eigen::VectorXd> out{corners[0]};
    for (std::size_t i = 1; i < corners.size(); ++i) {
        const int steps = int(std::ceil((corners[i] - corners[i - 1]).norm() / 0.02));
        for (int k = 1; k <= steps; ++k) out.push_back(corners[i - 1] + (corners[i] - corners[i - 1]) * (double(k) / steps));
    }
    return out;
}

}  // namespace

TEST(SweptVolume, AgreesWithCheckingEverySampleOneByOne) {
    Scene s;
    const auto qs = sweepConfigurations();
    const std::optional<Attachment> held = Attachment{s.cup, makePose(0.25, 0, 0)};
    for (const auto& h : {std::optional<Attachment>{}, held}) {
        const SweptVolume sweep(s.world, qs, h);
        EXPECT_EQ(sweep.sampleCount(), int(qs.size()));
        Rng rng(5);
        int hits = 0;
        for (int i = 0; i < 600; ++i) {
            const int object = i % 2 == 0 ? s.block : s.ball;
            const geometry::Pose pose = makePose(rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(0.0, 0.2),
                                                 rng.uniform(-M_PI, M_PI));
            const std::vector<ObjectPlacement> one{{object, pose}};
            std::optional<int> first;
            for (std::size_t k = 0; k < qs.size() && !first; ++k)
                if (s.world.robotCollidesWithObjects(qs[k], h, one)) first = int(k);
            EXPECT_EQ(sweep.firstCollision(object, pose), first) << "sample " << i;
            EXPECT_EQ(sweep.collides(object, pose), first.has_value());
            hits += first.has_value();
        }
        EXPECT_GT(hits, 60);
        EXPECT_LT(hits, 540);
    }
}

TEST(SweptVolume, HeldObjectSweepsTooButNeverHitsItself) {
    Scene s;
    const auto qs = sweepConfigurations();
    const Attachment held{s.cup, makePose(0.35, 0, 0)};  // 10 cm beyond the last link
    const SweptVolume empty(s.world, qs), holding(s.world, qs, held);
    // A ball just where the held cup passes at the end, beyond the bare arm's reach.
    const geometry::Pose end = s.world.heldPose(qs.back(), held);
    EXPECT_FALSE(empty.collides(s.ball, end));
    EXPECT_TRUE(holding.collides(s.ball, end));
    EXPECT_FALSE(holding.collides(s.cup, end));
    EXPECT_TRUE(holding.collides(Shape::sphere(0.01), end));
    EXPECT_TRUE(holding.bounds().contains(end.translation()));
}

TEST(SweptVolume, EmptySweepCollidesWithNothing) {
    Scene s;
    const SweptVolume none(s.world, {});
    EXPECT_TRUE(none.empty());
    EXPECT_FALSE(none.collides(s.block, makePose(0, 0, 0)));
    const SweptVolume defaulted;
    EXPECT_FALSE(defaulted.collides(s.block, makePose(0, 0, 0)));
}
