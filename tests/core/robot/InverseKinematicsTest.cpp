#include "robot/InverseKinematics.h"

#include "util/Random.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>

namespace hbf::robot {
namespace {

using geometry::Pose;
constexpr double kPi = std::numbers::pi;

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(InverseKinematicsTest, PandaRoundTripsSucceedOnReachableTargets) {
    const RobotModel panda = RobotModel::builtin("panda");
    const InverseKinematics ik(panda);
    const Pose base = geometry::makePose(0.1, -0.2, 0.7, 0.3);
    Rng rng(2024);
    const int trials = 200;
    int solved = 0;
    for (int i = 0; i < trials; ++i) {
        const Eigen::VectorXd qTrue = panda.randomConfiguration(rng);
        const Pose target = panda.toolPose(qTrue, base);
        // Start from the middle of the joint ranges, not from the answer.
        const IkResult r =
            ik.solve(IkTarget::fullPose(target), base, panda.middleConfiguration(), rng);
        if (!r.solved()) continue;
        ++solved;
        EXPECT_TRUE(panda.withinLimits(r.q));
        const Pose reached = panda.toolPose(r.q, base);
        EXPECT_LE((reached.translation() - target.translation()).norm(), 1e-3);
        EXPECT_LE(angleBetween(reached.linear(), target.linear()), 1e-3);
        EXPECT_NEAR(r.positionError, (reached.translation() - target.translation()).norm(), 1e-12);
    }
    EXPECT_GE(solved, trials * 95 / 100) << solved << " of " << trials;
}

TEST(InverseKinematicsTest, PandaTopDownTargetsOverTheTable) {
    const RobotModel panda = RobotModel::builtin("panda");
    const InverseKinematics ik(panda);
    const Pose base = Pose::Identity();
    Rng rng(5);
    int solved = 0;
    const int trials = 100;
    for (int i = 0; i < trials; ++i) {
        // Grasp heights above a table at z = 0, in front of the robot.
        const Eigen::Vector3d p(rng.uniform(0.3, 0.7), rng.uniform(-0.4, 0.4),
                                rng.uniform(0.05, 0.4));
        const double yaw = rng.uniform(-kPi, kPi);
        const IkResult r =
            ik.solve(IkTarget::topDown(p, yaw, true), base, panda.middleConfiguration(), rng);
        if (!r.solved()) continue;
        ++solved;
        const Pose tcp = panda.toolPose(r.q, base);
        EXPECT_LE((tcp.translation() - p).norm(), 1e-3);
        EXPECT_NEAR(tcp.linear().col(2).z(), -1.0, 1e-5);  // approach straight down
        // Yaw matches up to the half turn the parallel jaws cannot tell apart.
        const double dyaw = std::remainder(geometry::yawOf(tcp) - yaw, kPi);
        EXPECT_LE(std::abs(dyaw), 2e-3);
    }
    EXPECT_GE(solved, trials * 95 / 100) << solved << " of " << trials;
}

TEST(InverseKinematicsTest, GripperAndPusherSolveInAFewIterations) {
    const RobotModel gripper = RobotModel::builtin("gripper");
    const InverseKinematics ikGripper(gripper);
    Rng rng(9);
    for (int i = 0; i < 50; ++i) {
        const Eigen::Vector3d p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.1, 1.0));
        const double yaw = rng.uniform(-3, 3);
        const IkResult r = ikGripper.solve(IkTarget::topDown(p, yaw), Pose::Identity(),
                                           Eigen::VectorXd::Zero(4), rng);
        ASSERT_TRUE(r.solved());
        EXPECT_EQ(r.attempts, 1);
        EXPECT_LE(r.iterations, 10);
        EXPECT_NEAR(r.q[3], yaw, 1e-3);
    }
    const RobotModel pusher = RobotModel::builtin("pusher");
    const InverseKinematics ikPusher(pusher);
    const IkResult r = ikPusher.solve(IkTarget::position({0.3, -0.4, 0.025}), Pose::Identity(),
                                      Eigen::VectorXd::Zero(2), rng);
    ASSERT_TRUE(r.solved());
    EXPECT_NEAR(r.q[0], 0.3, 1e-3);
    EXPECT_NEAR(r.q[1], -0.4, 1e-3);
}

TEST(InverseKinematicsTest, UnreachableTargetsFailCleanly) {
    const RobotModel panda = RobotModel::builtin("panda");
    IkOptions options;
    options.maxAttempts = 5;
    const InverseKinematics ik(panda, options);
    Rng rng(1);
    const IkResult r = ik.solve(IkTarget::position({3.0, 0, 0.5}), Pose::Identity(),
                                panda.middleConfiguration(), rng);
    EXPECT_EQ(r.status, IkResult::Status::NotConverged);
    EXPECT_EQ(r.attempts, 5);
    EXPECT_TRUE(panda.withinLimits(r.q));
    EXPECT_GT(r.positionError, 1.5);  // best effort: the arm reaches about 0.9 m
    EXPECT_THROW(
        ik.solve(IkTarget::position({0, 0, 0}), Pose::Identity(), Eigen::VectorXd::Zero(3), rng),
        std::invalid_argument);
    EXPECT_THROW(ik.solve(IkTarget::position({std::nan(""), 0, 0}), Pose::Identity(),
                          panda.middleConfiguration(), rng),
                 std::invalid_argument);
}

TEST(InverseKinematicsTest, CancelStopsALongSolveQuickly) {
    const RobotModel panda = RobotModel::builtin("panda");
    std::atomic<int> polls{0};
    IkOptions options;
    options.maxAttempts = 1'000'000;  // would run for minutes
    options.cancel = [&] { return ++polls > 50; };
    const InverseKinematics ik(panda, options);
    Rng rng(1);
    const auto start = std::chrono::steady_clock::now();
    const IkResult r = ik.solve(IkTarget::position({3.0, 0, 0.5}), Pose::Identity(),
                                panda.middleConfiguration(), rng);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, IkResult::Status::Cancelled);
    EXPECT_LT(seconds, 0.1);
}

TEST(InverseKinematicsTest, SameSeedSameAnswer) {
    const RobotModel panda = RobotModel::builtin("panda");
    const InverseKinematics ik(panda);
    const IkTarget target = IkTarget::topDown({0.5, 0.1, 0.2}, 0.7);
    Rng a(77), b(77);
    const IkResult ra = ik.solve(target, Pose::Identity(), panda.middleConfiguration(), a);
    const IkResult rb = ik.solve(target, Pose::Identity(), panda.middleConfiguration(), b);
    ASSERT_TRUE(ra.solved());
    EXPECT_EQ(ra.q, rb.q);
    EXPECT_EQ(ra.iterations, rb.iterations);
}

}  // namespace
}  // namespace hbf::robot
