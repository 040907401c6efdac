#include "../collision/TestRobots.h"

#include "collision/CollisionWorld.h"
#include "collision/SweptVolume.h"
#include "geometry/Shape.h"
#include "motion/MotionPlanner.h"
#include "motion/Trajectory.h"
#include "robot/RobotModel.h"
#include "util/Random.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

using namespace hbf;
using namespace hbf::motion;
using collision::Attachment;
using collision::CollisionWorld;
using geometry::makePose;
using geometry::Shape;

namespace {

// A 2-link planar arm (links 0.3 m) and a wall with a gap it must swing through: the straight
// joint-space path from start to goal crosses the wall.
CollisionWorld armAroundWall() {
    CollisionWorld world;
    world.setRobot(testsupport::planarArm(2, 0.3));
    world.addFixture("wall", Shape::box(0.1, 0.3, 0.4), makePose(0.45, 0.0, 0.2));
    world.addFixture("post", Shape::cylinder(0.05, 0.4), makePose(-0.35, 0.3, 0.2));
    return world;
}

// A disk in a 2 m square room split by a wall with one door.
CollisionWorld diskRoom() {
    CollisionWorld world;
    world.setRobot(testsupport::planarDisk(0.05, 1.0));
    world.addFixture("wall south", Shape::box(0.1, 1.4, 0.3), makePose(0, -0.3, 0.15));
    world.addFixture("wall north", Shape::box(0.1, 0.3, 0.3), makePose(0, 0.85, 0.15));
    return world;
}

// The disk inside a closed box: the goal outside can never be reached.
CollisionWorld diskJail() {
    CollisionWorld world;
    world.setRobot(testsupport::planarDisk(0.05, 1.0));
    world.addFixture("north", Shape::box(0.5, 0.05, 0.3), makePose(0, 0.25, 0.15));
    world.addFixture("south", Shape::box(0.5, 0.05, 0.3), makePose(0, -0.25, 0.15));
    world.addFixture("east", Shape::box(0.05, 0.5, 0.3), makePose(0.25, 0, 0.15));
    world.addFixture("west", Shape::box(0.05, 0.5, 0.3), makePose(-0.25, 0, 0.15));
    return world;
}

void expectValidPath(const MotionPlanner& planner, const MotionResult& r,
                     const MotionRequest& req) {
    ASSERT_TRUE(r.solved()) << toString(r.status) << ": " << r.message;
    ASSERT_GE(r.trajectory.size(), 2);
    EXPECT_EQ(r.trajectory.front(), req.start);
    EXPECT_EQ(r.trajectory.back(), req.goal);
    // The validator's standard: four times denser than the search checked its tree edges (which
    // is what the planner certifies), and four times denser again.
    EXPECT_TRUE(
        planner.isTrajectoryValid(r.trajectory, req.held, planner.options().resolution / 4));
    EXPECT_TRUE(
        planner.isTrajectoryValid(r.trajectory, req.held, planner.certifiedResolution() / 4));
}

}  // namespace

TEST(MotionPlanner, ArmSwingsAroundTheWallOnSeededQueries) {
    const CollisionWorld world = armAroundWall();
    const MotionPlanner planner(world);
    Rng rng(2024);
    int solved = 0, direct = 0;
    for (int i = 0; i < 8; ++i) {
        MotionRequest req;
        // Start above the wall, goal below it: the arm must swing around the far side.
        req.start = Eigen::Vector2d(rng.uniform(0.5, 1.2), rng.uniform(-0.5, 0.5));
        req.goal = Eigen::Vector2d(rng.uniform(-1.2, -0.5), rng.uniform(-0.5, 0.5));
        if (!planner.isValid(req.start) || !planner.isValid(req.goal)) continue;
        const MotionResult r = planner.plan(req, rng);
        expectValidPath(planner, r, req);
        ++solved;
        direct += r.stats.direct;
        EXPECT_GT(r.stats.collisionChecks, 0);
        EXPECT_LE(r.trajectory.length(), r.stats.rawLength + 1e-9);
    }
    EXPECT_GE(solved, 6);
    EXPECT_LT(direct, solved);  // the wall really is in the way of most
}

TEST(MotionPlanner, DiskFindsTheDoor) {
    const CollisionWorld world = diskRoom();
    const MotionPlanner planner(world);
    Rng rng(7);
    MotionRequest req{Eigen::Vector2d(-0.6, -0.6), Eigen::Vector2d(0.6, -0.6), {}};
    const MotionResult r = planner.plan(req, rng);
    expectValidPath(planner, r, req);
    EXPECT_FALSE(r.stats.direct);
    // Every path goes through the door (y between 0.4 and 0.7) at x = 0.
    bool throughDoor = false;
    for (const auto& q : r.trajectory.densify(0.01))
        if (std::abs(q[0]) < 0.01) throughDoor |= q[1] > 0.4 && q[1] < 0.7;
    EXPECT_TRUE(throughDoor);
}

TEST(MotionPlanner, SameSeedSameTrajectoryDifferentSeedDifferentTrajectory) {
    const CollisionWorld world = diskRoom();
    const MotionPlanner planner(world);
    MotionRequest req{Eigen::Vector2d(-0.6, -0.6), Eigen::Vector2d(0.6, -0.6), {}};
    Rng a(99), b(99), c(100);
    const MotionResult ra = planner.plan(req, a);
    const MotionResult rb = planner.plan(req, b);
    const MotionResult rc = planner.plan(req, c);
    ASSERT_TRUE(ra.solved() && rb.solved() && rc.solved());
    EXPECT_EQ(ra.trajectory.waypoints(), rb.trajectory.waypoints());
    EXPECT_EQ(ra.stats.collisionChecks, rb.stats.collisionChecks);
    EXPECT_NE(ra.trajectory.waypoints(), rc.trajectory.waypoints());
    // And again after other queries have run in between (no hidden global state).
    Rng d(99);
    const MotionResult rd = planner.plan(req, d);
    EXPECT_EQ(ra.trajectory.waypoints(), rd.trajectory.waypoints());
}

TEST(MotionPlanner, SameSeedSameTrajectoryFromConcurrentThreads) {
    const CollisionWorld world = armAroundWall();
    const MotionPlanner planner(world);
    MotionRequest req{Eigen::Vector2d(1.0, 0.2), Eigen::Vector2d(-1.0, -0.3), {}};
    Rng seq(5);
    const MotionResult expected = planner.plan(req, seq);
    ASSERT_TRUE(expected.solved());
    MotionResult got[2];
    auto run = [&](int t) {
        Rng rng(5);
        got[t] = planner.plan(req, rng);
    };
    std::thread t0(run, 0), t1(run, 1);
    t0.join();
    t1.join();
    EXPECT_EQ(got[0].trajectory.waypoints(), expected.trajectory.waypoints());
    EXPECT_EQ(got[1].trajectory.waypoints(), expected.trajectory.waypoints());
}

TEST(MotionPlanner, InvalidEndpointsAreReportedWithTheObstacle) {
    const CollisionWorld world = diskRoom();
    const MotionPlanner planner(world);
    Rng rng(1);
    const MotionResult r =
        planner.plan({Eigen::Vector2d(0.0, -0.3), Eigen::Vector2d(0.6, -0.6), {}}, rng);
    EXPECT_EQ(r.status, MotionStatus::InvalidStart);
    EXPECT_NE(r.message.find("wall south"), std::string::npos) << r.message;
    const MotionResult g =
        planner.plan({Eigen::Vector2d(0.6, -0.6), Eigen::Vector2d(1.5, 0.0), {}}, rng);
    EXPECT_EQ(g.status, MotionStatus::InvalidGoal);
    EXPECT_NE(g.message.find("outside"), std::string::npos) << g.message;
    EXPECT_THROW(planner.plan({Eigen::Vector3d(0, 0, 0), Eigen::Vector2d(0, 0), {}}, rng),
                 std::invalid_argument);
}

TEST(MotionPlanner, CancelReturnsWithin100Milliseconds) {
    const CollisionWorld world = diskJail();
    MotionOptions options;
    options.checkBudget = 0;  // only the cancel flag can end it
    const MotionPlanner planner(world, options);
    Rng rng(3);
    std::atomic<bool> cancel{false};
    std::chrono::steady_clock::time_point cancelledAt;
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        cancelledAt = std::chrono::steady_clock::now();
        cancel = true;
    });
    const MotionResult r = planner.plan({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.7, 0.7), {}}, rng,
                                        [&] { return cancel.load(); });
    const auto returnedAt = std::chrono::steady_clock::now();
    canceller.join();
    EXPECT_EQ(r.status, MotionStatus::Cancelled);
    EXPECT_LT(std::chrono::duration<double>(returnedAt - cancelledAt).count(), 0.1);
}

TEST(MotionPlanner, CheckBudgetEndsAnImpossibleQueryAtTheSameCount) {
    const CollisionWorld world = diskJail();
    MotionOptions options;
    options.checkBudget = 20000;
    const MotionPlanner planner(world, options);
    Rng a(3), b(3);
    const MotionResult r1 = planner.plan({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.7, 0.7), {}}, a);
    // A second run with another thread hogging the CPU stops at the same point.
    std::atomic<bool> done{false};
    std::thread hog([&] {
        volatile double x = 0;
        while (!done) x = x + 1.0;
    });
    const MotionResult r2 = planner.plan({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.7, 0.7), {}}, b);
    done = true;
    hog.join();
    EXPECT_EQ(r1.status, MotionStatus::Timeout);
    EXPECT_EQ(r2.status, MotionStatus::Timeout);
    EXPECT_NE(r1.message.find("collision checks"), std::string::npos) << r1.message;
    EXPECT_GE(r1.stats.collisionChecks, options.checkBudget);
    // The budget is polled between extensions: it overshoots by at most one extension's checks.
    EXPECT_LT(r1.stats.collisionChecks, options.checkBudget + 2000);
    EXPECT_EQ(r1.stats.collisionChecks, r2.stats.collisionChecks);
    EXPECT_EQ(r1.stats.attempts, r2.stats.attempts);
}

TEST(MotionPlanner, OptionalTimeCapEndsAnImpossibleQuery) {
    const CollisionWorld world = diskJail();
    MotionOptions options;
    options.checkBudget = 0;
    options.timeBudget = 0.2;
    const MotionPlanner planner(world, options);
    Rng rng(3);
    const auto t0 = std::chrono::steady_clock::now();
    const MotionResult r =
        planner.plan({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.7, 0.7), {}}, rng);
    EXPECT_EQ(r.status, MotionStatus::Timeout);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.3);
}

TEST(MotionPlanner, HoldingAnObjectChangesWhatIsValid) {
    // The bare disk fits through the door; holding a wide plank it does not.
    CollisionWorld world = diskRoom();
    const int plank = world.addObject("plank", Shape::box(0.1, 0.5, 0.05));
    const MotionPlanner planner(world, MotionOptions{.resolution = 0.02, .checkBudget = 50000});
    const Attachment held{plank, makePose(0, 0, 0.06)};
    MotionRequest req{Eigen::Vector2d(-0.6, -0.6), Eigen::Vector2d(0.6, -0.6), held};
    Rng rng(4);
    const MotionResult r = planner.plan(req, rng);
    EXPECT_EQ(r.status, MotionStatus::Timeout);
    // Lifted above the walls, it passes through the door with the disk.
    req.held = Attachment{plank, makePose(0, 0, 0.4)};
    const MotionResult lifted = planner.plan(req, rng);
    expectValidPath(planner, lifted, req);
}

TEST(MotionPlanner, SweptVolumeOfAPlannedMotionFindsTheObjectsInTheWay) {
    // Motions are planned against fixtures; the movable objects are checked against the sweep.
    CollisionWorld world = diskRoom();
    const int box = world.addObject("box", Shape::box(0.1, 0.1, 0.1));
    const MotionPlanner planner(world);
    Rng rng(8);
    const MotionRequest req{Eigen::Vector2d(-0.6, 0.55), Eigen::Vector2d(0.6, 0.55), {}};
    const MotionResult r = planner.plan(req, rng);
    ASSERT_TRUE(r.solved());
    const collision::SweptVolume sweep(world, r.trajectory.densify(planner.certifiedResolution()));
    EXPECT_TRUE(sweep.collides(box, makePose(0.0, 0.55, 0.05)));   // in the doorway
    EXPECT_FALSE(sweep.collides(box, makePose(0.6, -0.6, 0.05)));  // out of the way
}

TEST(MotionPlanner, PandaReachesOverTheTable) {
    auto model = std::make_shared<const robot::RobotModel>(robot::RobotModel::builtin("panda"));
    CollisionWorld world;
    world.setRobot(collision::RobotGeometry::fromModel(model));
    world.addFixture("table", Shape::box(1.2, 1.2, 0.04), makePose(0.4, 0, -0.02));
    world.addFixture("shelf", Shape::box(0.3, 0.6, 0.02), makePose(0.55, 0, 0.35));
    const MotionPlanner planner(world);
    Eigen::VectorXd start(7), goal(7);
    start << -1.2, 0.6, 0, -1.6, 0, 2.2, 0.785;  // hand low on one side
    goal << 1.2, 0.6, 0, -1.6, 0, 2.2, 0.785;    // low on the other side
    ASSERT_TRUE(planner.isValid(start)) << world.robotContacts(start, {}, {}).size();
    ASSERT_TRUE(planner.isValid(goal));
    Rng rng(11);
    const MotionRequest req{start, goal, {}};
    const MotionResult r = planner.plan(req, rng);
    expectValidPath(planner, r, req);
}

TEST(MotionPlanner, GripperCarriesABlockFromTableToTableAroundAWall) {
    auto model = std::make_shared<const robot::RobotModel>(robot::RobotModel::builtin("gripper"));
    CollisionWorld world;
    world.setRobot(collision::RobotGeometry::fromModel(model));
    world.addFixture("table", Shape::box(2.0, 2.0, 0.04), makePose(0, 0, -0.02));
    world.addFixture("wall", Shape::box(0.1, 1.0, 0.5), makePose(0, 0, 0.25));
    const int block = world.addObject("block", Shape::box(0.08, 0.08, 0.08));
    // The block rests on the table between the fingers; the grasp is fixed by that start.
    Eigen::VectorXd start(4), goal(4);
    start << -0.4, 0.0, 0.01, 0.0;
    goal << 0.4, 0.2, 0.01, 1.0;
    const geometry::Pose blockAtStart = makePose(-0.4, 0.0, 0.04);
    const Attachment held{block, model->toolPose(start).inverse() * blockAtStart};
    ASSERT_FALSE(world.robotCollidesWithFixtures(start, held))
        << "resting on the table is touching, not colliding";
    const MotionPlanner planner(world);
    Rng rng(12);
    const MotionRequest req{start, goal, held};
    const MotionResult r = planner.plan(req, rng);
    expectValidPath(planner, r, req);
    // The block ends resting on the table at the goal, turned with the hand.
    const geometry::Pose end = world.heldPose(goal, held);
    EXPECT_NEAR(end.translation().z(), 0.04, 1e-9);
    EXPECT_NEAR(geometry::yawOf(end), 1.0, 1e-9);
}

TEST(Trajectory, DensifyKeepsEndpointsAndSpacing) {
    const Trajectory t({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0.5)});
    EXPECT_DOUBLE_EQ(t.length(), 1.5);
    const auto pts = t.densify(0.1);
    EXPECT_EQ(pts.front(), t.front());
    EXPECT_EQ(pts.back(), t.back());
    for (std::size_t i = 1; i < pts.size(); ++i)
        EXPECT_LE((pts[i] - pts[i - 1]).norm(), 0.1 + 1e-12);
    EXPECT_EQ(pts.size(), 16u);
    EXPECT_TRUE(t.at(1.25).isApprox(Eigen::Vector2d(1, 0.25)));
    EXPECT_EQ(t.reversed().front(), t.back());
    EXPECT_THROW(Trajectory({Eigen::Vector2d(0, 0), Eigen::Vector3d(0, 0, 0)}),
                 std::invalid_argument);
}
