#include "robot/RobotModel.h"

#include "util/Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hbf::robot {
namespace {

using geometry::Pose;
constexpr double kPi = std::numbers::pi;

// Craig's modified DH link transform: RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
Eigen::Matrix4d craig(double a, double d, double alpha, double theta) {
    Eigen::Matrix4d rx = Eigen::Matrix4d::Identity(), tx = Eigen::Matrix4d::Identity();
    Eigen::Matrix4d rz = Eigen::Matrix4d::Identity(), tz = Eigen::Matrix4d::Identity();
    rx.block<3, 3>(0, 0) = Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
    tx(0, 3) = a;
    rz.block<3, 3>(0, 0) = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tz(2, 3) = d;
    return rx * tx * rz * tz;
}

// The Panda's tcp from Franka's published table, independent of the URDF.
Eigen::Matrix4d pandaTcpFromDh(const Eigen::VectorXd& q) {
    const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
    const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
    const double al[7] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 7; ++i) t = t * craig(a[i], d[i], al[i], q[i]);
    t = t * craig(0, 0.107, 0, 0);                              // flange
    t = t * craig(0, 0, 0, -kPi / 4) * craig(0, 0.1034, 0, 0);  // hand, fingertip centre
    return t;
}

TEST(RobotModelTest, LoadsTheThreeBuiltinRobots) {
    const RobotModel pusher = RobotModel::builtin("pusher");
    EXPECT_EQ(pusher.dof(), 2);
    EXPECT_EQ(pusher.jointNames(), (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(pusher.toolLinkName(), "tcp");

    const RobotModel gripper = RobotModel::builtin("gripper");
    EXPECT_EQ(gripper.dof(), 4);
    EXPECT_EQ(gripper.jointNames(), (std::vector<std::string>{"x", "y", "z", "yaw"}));

    const RobotModel panda = RobotModel::builtin("panda");
    ASSERT_EQ(panda.dof(), 7);
    Eigen::VectorXd lo(7), hi(7);
    lo << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973;
    hi << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973;
    EXPECT_TRUE(panda.lowerLimits().isApprox(lo));
    EXPECT_TRUE(panda.upperLimits().isApprox(hi));
    EXPECT_EQ(panda.jointNames().front(), "panda_joint1");
    EXPECT_EQ(panda.jointNames().back(), "panda_joint7");
    EXPECT_EQ(panda.toolLinkName(), "tcp");
}

TEST(RobotModelTest, PandaLinksCarryCapsulesAndBoxes) {
    const RobotModel panda = RobotModel::builtin("panda");
    int capsules = 0, boxes = 0, others = 0;
    for (const Link& link : panda.links()) {
        for (const CollisionShape& c : link.collision) {
            if (c.shape.kind == geometry::ShapeKind::Capsule)
                ++capsules;
            else if (c.shape.kind == geometry::ShapeKind::Box)
                ++boxes;
            else
                ++others;
        }
    }
    EXPECT_EQ(capsules, 14);  // every cylinder+two-spheres group became one capsule
    EXPECT_EQ(boxes, 3);      // palm and two fingers
    EXPECT_EQ(others, 0);
}

TEST(RobotModelTest, PandaZeroConfigurationTcpMatchesTheDhTable) {
    const RobotModel panda = RobotModel::builtin("panda");
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    const Pose tcp = panda.toolPose(q);
    // Hand-computed: x = 0.0825 - 0.0825 + 0.088, z = 0.333 + 0.316 + 0.384 - 0.107 - 0.1034,
    // pointing down.
    EXPECT_NEAR(tcp.translation().x(), 0.088, 1e-9);
    EXPECT_NEAR(tcp.translation().y(), 0.0, 1e-9);
    EXPECT_NEAR(tcp.translation().z(), 0.8226, 1e-9);
    EXPECT_NEAR(tcp.linear().col(2).z(), -1.0, 1e-9);
    EXPECT_TRUE(tcp.matrix().isApprox(pandaTcpFromDh(q), 1e-9));
}

TEST(RobotModelTest, PandaForwardKinematicsMatchesTheDhTableEverywhere) {
    const RobotModel panda = RobotModel::builtin("panda");
    Rng rng(7);
    std::vector<Pose> poses;
    for (int i = 0; i < 50; ++i) {
        const Eigen::VectorXd q = panda.randomConfiguration(rng);
        const Pose base = geometry::makePose(0.3, -0.2, 0.7, 0.4);
        const Pose tcp = panda.toolPose(q, base);
        EXPECT_TRUE(tcp.matrix().isApprox(base.matrix() * pandaTcpFromDh(q), 1e-9));
        panda.linkPoses(q, base, poses);
        EXPECT_TRUE(poses[static_cast<std::size_t>(panda.toolLink())].isApprox(tcp, 1e-12));
    }
}

TEST(RobotModelTest, PusherAndGripperMoveAlongTheirAxes) {
    const RobotModel pusher = RobotModel::builtin("pusher");
    Eigen::VectorXd q(2);
    q << 0.4, -0.3;
    EXPECT_TRUE(pusher.toolPose(q).translation().isApprox(Eigen::Vector3d(0.4, -0.3, 0.025)));

    const RobotModel gripper = RobotModel::builtin("gripper");
    Eigen::VectorXd g(4);
    g << 0.1, 0.2, 0.5, kPi / 2;
    const Pose tcp = gripper.toolPose(g);
    EXPECT_TRUE(tcp.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.51)));
    EXPECT_NEAR(tcp.linear().col(2).z(), -1.0, 1e-12);  // approach straight down
    // The fingers close along the tool's y axis; at yaw pi/2 that is world x.
    EXPECT_NEAR(std::abs(tcp.linear().col(1).x()), 1.0, 1e-12);
}

TEST(RobotModelTest, JacobianMatchesFiniteDifferences) {
    for (const std::string name : {"panda", "gripper", "pusher"}) {
        const RobotModel robot = RobotModel::builtin(name);
        Rng rng(3);
        const Pose base = geometry::makePose(0.1, 0.2, 0.3, 0.5);
        for (int trial = 0; trial < 20; ++trial) {
            const Eigen::VectorXd q =
                robot.middleConfiguration() +
                0.5 * (robot.randomConfiguration(rng) - robot.middleConfiguration());
            const RobotModel::Jacobian J = robot.toolJacobian(q, base);
            const double h = 1e-6;
            for (int i = 0; i < robot.dof(); ++i) {
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += h;
                qm[i] -= h;
                const Pose tp = robot.toolPose(qp, base), tm = robot.toolPose(qm, base);
                const Eigen::Vector3d dv = (tp.translation() - tm.translation()) / (2 * h);
                const Eigen::AngleAxisd dr(tp.linear() * tm.linear().transpose());
                const Eigen::Vector3d dw = dr.axis() * dr.angle() / (2 * h);
                EXPECT_LT((J.col(i).head<3>() - dv).norm(), 1e-6) << name << " joint " << i;
                EXPECT_LT((J.col(i).tail<3>() - dw).norm(), 1e-6) << name << " joint " << i;
            }
        }
    }
}

TEST(RobotModelTest, SelfCollisionFilterCoversAdjacentAndWeldedLinks) {
    const RobotModel panda = RobotModel::builtin("panda");
    auto idx = [&](const char* n) { return panda.linkIndex(n); };
    EXPECT_TRUE(panda.isSelfCollisionFiltered(idx("panda_link3"), idx("panda_link4")));
    // link7 -> link8 -> hand -> fingers are welded: one body, and link6 touches it through joint 7.
    EXPECT_TRUE(panda.isSelfCollisionFiltered(idx("panda_hand"), idx("panda_leftfinger")));
    EXPECT_TRUE(panda.isSelfCollisionFiltered(idx("panda_link7"), idx("panda_rightfinger")));
    EXPECT_TRUE(panda.isSelfCollisionFiltered(idx("panda_link6"), idx("panda_hand")));
    // Listed in the URDF as <disable_collisions>.
    EXPECT_TRUE(panda.isSelfCollisionFiltered(idx("panda_link5"), idx("panda_link7")));
    EXPECT_FALSE(panda.isSelfCollisionFiltered(idx("panda_link2"), idx("panda_link4")));
    EXPECT_FALSE(panda.isSelfCollisionFiltered(idx("panda_link1"), idx("panda_hand")));
    const auto& pairs = panda.adjacentLinkPairs();
    EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
    for (const auto& [a, b] : pairs) EXPECT_LT(a, b);
}

// Closest distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9).
double segmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                       const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
    const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    if (a < 1e-12 && e < 1e-12) return r.norm();
    if (a < 1e-12) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e < 1e-12) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return ((p1 + d1 * s) - (p2 + d2 * t)).norm();
}

TEST(RobotModelTest, PandaReadyConfigurationKeepsCapsulesApart) {
    // The usual "ready" pose must not self-collide: every capsule pair that the filter does not
    // exempt is at least 1 cm apart.
    const RobotModel panda = RobotModel::builtin("panda");
    Eigen::VectorXd ready(7);
    ready << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
    const auto poses = panda.linkPoses(ready);
    struct Segment {
        Eigen::Vector3d a, b;
        double r;
        int link;
    };
    std::vector<Segment> caps;
    for (std::size_t l = 0; l < panda.links().size(); ++l) {
        for (const CollisionShape& c : panda.links()[l].collision) {
            if (c.shape.kind != geometry::ShapeKind::Capsule) continue;
            const Pose t = poses[l] * c.origin;
            const Eigen::Vector3d h(0, 0, c.shape.length / 2);
            caps.push_back({t * -h, t * h, c.shape.radius, static_cast<int>(l)});
        }
    }
    int pairs = 0;
    for (const auto& x : caps) {
        for (const auto& y : caps) {
            if (x.link >= y.link || panda.isSelfCollisionFiltered(x.link, y.link)) continue;
            ++pairs;
            EXPECT_GT(segmentDistance(x.a, x.b, y.a, y.b) - x.r - y.r, 0.01)
                << panda.links()[static_cast<std::size_t>(x.link)].name << " vs "
                << panda.links()[static_cast<std::size_t>(y.link)].name;
        }
    }
    EXPECT_GT(pairs, 20);
}

TEST(RobotModelTest, RandomConfigurationsAreWithinLimitsAndDeterministic) {
    const RobotModel panda = RobotModel::builtin("panda");
    Rng a(11), b(11);
    for (int i = 0; i < 100; ++i) {
        const Eigen::VectorXd qa = panda.randomConfiguration(a);
        EXPECT_TRUE(panda.withinLimits(qa));
        EXPECT_EQ(qa, panda.randomConfiguration(b));
    }
    Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 5.0);
    EXPECT_FALSE(panda.withinLimits(q));
    const Eigen::VectorXd c = panda.clampToLimits(q);
    EXPECT_TRUE(panda.withinLimits(c));
    EXPECT_EQ(c, panda.upperLimits());
}

}  // namespace
}  // namespace hbf::robot
