#include "TestRobots.h"

#include "collision/CollisionWorld.h"
#include "geometry/Shape.h"
#include "robot/RobotModel.h"
#include "util/Random.h"

#include <gtest/gtest.h>

#include <thread>

using namespace hbf;
using namespace hbf::collision;
using geometry::makePose;
using geometry::Shape;

namespace {

// A 1 m x 1 m table top, 4 cm thick, its surface at z = 0.
int addTable(CollisionWorld& world) { return world.addFixture("table", Shape::box(1.0, 1.0, 0.04), makePose(0, 0, -0.02)); }

}  // namespace

TEST(CollisionWorld, BoxesTwoMillimetresApartDoNotCollide) {
    CollisionWorld world;
    world.addFixture("wall", Shape::box(0.1, 0.1, 0.1), makePose(0, 0, 0));
    const int o = world.addObject("block", Shape::box(0.1, 0.1, 0.1));
    EXPECT_FALSE(world.objectCollides(o, makePose(0.102, 0, 0), {}));
    EXPECT_FALSE(world.objectCollides(o, makePose(0.002, 0.102, 0.05), {}));
}

TEST(CollisionWorld, BoxesOverlappingHalfAMillimetreCollide) {
    CollisionWorld world;
    world.addFixture("wall", Shape::box(0.1, 0.1, 0.1), makePose(0, 0, 0));
    const int o = world.addObject("block", Shape::box(0.1, 0.1, 0.1));
    EXPECT_TRUE(world.objectCollides(o, makePose(0.0995, 0, 0), {}));
    // Corner first: a box turned 45 degrees pushing its edge 0.5 mm into the face.
    EXPECT_TRUE(world.objectCollides(o, makePose(0.05 + 0.05 * std::sqrt(2.0) - 0.0005, 0, 0, M_PI / 4), {}));
    EXPECT_FALSE(world.objectCollides(o, makePose(0.05 + 0.05 * std::sqrt(2.0) + 0.002, 0, 0, M_PI / 4), {}));
}

TEST(CollisionWorld, ObjectsRestingOnTheTableAreNotInCollision) {
    CollisionWorld world;
    addTable(world);
    const int box = world.addObject("box", Shape::box(0.05, 0.05, 0.1));
    const int cyl = world.addObject("cylinder", Shape::cylinder(0.03, 0.12));
    const int sph = world.addObject("ball", Shape::sphere(0.04));
    for (double yaw : {0.0, 0.4, 1.3}) {
        EXPECT_FALSE(world.objectCollides(box, makePose(0.1, 0.2, 0.05, yaw), {}));
        EXPECT_FALSE(world.objectCollides(cyl, makePose(-0.2, 0.1, 0.06, yaw), {}));
        EXPECT_TRUE(world.objectCollides(box, makePose(0.1, 0.2, 0.049, yaw), {}));
        EXPECT_TRUE(world.objectCollides(cyl, makePose(-0.2, 0.1, 0.059, yaw), {}));
    }
    EXPECT_FALSE(world.objectCollides(sph, makePose(0, 0, 0.04), {}));
    EXPECT_TRUE(world.objectCollides(sph, makePose(0, 0, 0.039), {}));
    // Stacked: the box on top of the cylinder touches it, not more.
    const std::vector<ObjectPlacement> others{{cyl, makePose(0, 0, 0.06)}};
    EXPECT_FALSE(world.objectCollides(box, makePose(0, 0, 0.12 + 0.05), others));
    EXPECT_TRUE(world.objectCollides(box, makePose(0, 0, 0.12 + 0.049), others));
}

TEST(CollisionWorld, ObjectContactsNameTheBodiesInTheWay) {
    CollisionWorld world;
    addTable(world);
    const int cabinet = world.addFixture("cabinet", Shape::box(0.3, 0.3, 0.3), makePose(0.3, 0, 0.15));
    const int a = world.addObject("A", Shape::box(0.1, 0.1, 0.1));
    const int b = world.addObject("B", Shape::box(0.1, 0.1, 0.1));
    const std::vector<ObjectPlacement> others{{b, makePose(0.1, 0, 0.05)}, {a, makePose(5, 5, 5)}};
    const auto hits = world.objectContacts(a, makePose(0.16, 0, 0.04), others);
    ASSERT_EQ(hits.size(), 3u);
    EXPECT_EQ(hits[0], (BodyRef{BodyKind::Fixture, 0}));
    EXPECT_EQ(hits[1], (BodyRef{BodyKind::Fixture, cabinet}));
    EXPECT_EQ(hits[2], (BodyRef{BodyKind::Object, b}));
    EXPECT_EQ(world.bodyName(hits[1]), "cabinet");
    EXPECT_TRUE(world.objectContacts(a, makePose(-0.3, 0, 0.05), others).empty());
    EXPECT_EQ(world.objectContacts(a, makePose(0.16, 0, 0.04), others, false).size(), 1u);
}

TEST(CollisionWorld, AdjacentLinksAreFilteredButFoldedLinksCollide) {
    CollisionWorld world;
    world.setRobot(testsupport::planarArm(3, 0.3));
    // Straight and bent arms: adjacent boxes overlap at every joint, which must not count.
    EXPECT_FALSE(world.robotCollidesWithFixtures(Eigen::Vector3d(0, 0, 0)));
    EXPECT_FALSE(world.robotCollidesWithFixtures(Eigen::Vector3d(0.3, 1.2, -1.0)));
    EXPECT_FALSE(world.robotCollidesWithFixtures(Eigen::Vector3d(0, 3.0, 0)));  // link 2 folded over link 1
    // Folded twice: link 3 crosses link 1.
    const Eigen::Vector3d folded(0, 2.6, 2.6);
    EXPECT_TRUE(world.robotCollidesWithFixtures(folded));
    const auto contacts = world.robotContacts(folded, {}, {});
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0], (Contact{{BodyKind::Link, 1}, {BodyKind::Link, 3}}));
}

TEST(CollisionWorld, RobotAgainstFixturesAndObjectsSeparately) {
    CollisionWorld world;
    world.setRobot(testsupport::planarArm(2, 0.3));
    const int post = world.addFixture("post", Shape::cylinder(0.05, 0.4), makePose(0.45, 0, 0.2));
    const int box = world.addObject("box", Shape::box(0.06, 0.06, 0.2));
    const std::vector<ObjectPlacement> objects{{box, makePose(0, 0.45, 0.1)}};
    const Eigen::Vector2d alongX(0, 0), alongY(M_PI / 2, 0), diagonal(M_PI / 4, 0);
    EXPECT_TRUE(world.robotCollidesWithFixtures(alongX));
    EXPECT_FALSE(world.robotCollidesWithObjects(alongX, {}, objects));
    EXPECT_FALSE(world.robotCollidesWithFixtures(alongY));
    EXPECT_TRUE(world.robotCollidesWithObjects(alongY, {}, objects));
    EXPECT_TRUE(world.robotCollides(alongY, {}, objects));
    EXPECT_FALSE(world.robotCollides(diagonal, {}, objects));
    const auto contacts = world.robotContacts(alongX, {}, objects);
    ASSERT_FALSE(contacts.empty());
    EXPECT_EQ(contacts.back().b, (BodyRef{BodyKind::Fixture, post}));
}

TEST(CollisionWorld, HeldObjectMovesWithTheHandAndMayTouchIt) {
    CollisionWorld world;
    world.setRobot(testsupport::planarArm(2, 0.3));
    world.addFixture("post", Shape::cylinder(0.05, 0.4), makePose(0.0, 0.68, 0.2));
    const int cup = world.addObject("cup", Shape::cylinder(0.04, 0.1));
    // Held at the end of link 2 (the tool link), overlapping it: the hand may touch what it holds.
    const Attachment grasp{cup, makePose(0.3, 0, 0)};
    const Eigen::Vector2d clear(0, 0), intoPost(M_PI / 2, 0);
    EXPECT_FALSE(world.robotCollidesWithFixtures(clear, grasp));
    EXPECT_FALSE(world.robotCollidesWithFixtures(intoPost));  // empty hand: the arm stops short
    EXPECT_TRUE(world.robotCollidesWithFixtures(intoPost, grasp));
    const auto contacts = world.robotContacts(intoPost, grasp, {});
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].a, (BodyRef{BodyKind::Held, cup}));
    EXPECT_TRUE(geometry::approxEqual(world.heldPose(intoPost, grasp), makePose(0, 0.6, 0.1, M_PI / 2), 1e-9, 1e-9));
    // Folded back onto link 1, the held object hits a non-hand link.
    EXPECT_TRUE(world.robotCollidesWithFixtures(Eigen::Vector2d(0, 2.9), Attachment{cup, makePose(0.15, 0, 0)}));
    // The held object is never tested against itself when listed among the objects.
    const std::vector<ObjectPlacement> objects{{cup, makePose(0.3, 0, 0.1)}};
    EXPECT_FALSE(world.robotCollidesWithObjects(clear, grasp, objects));
}

TEST(CollisionWorld, ConcurrentQueriesGiveTheSequentialAnswers) {
    CollisionWorld world;
    world.setRobot(testsupport::planarArm(3, 0.3));
    world.addFixture("post", Shape::cylinder(0.05, 0.4), makePose(0.45, 0.2, 0.2));
    world.addFixture("wall", Shape::box(0.05, 0.8, 0.3), makePose(-0.5, 0, 0.15));
    const int box = world.addObject("box", Shape::box(0.06, 0.06, 0.2));
    const std::vector<ObjectPlacement> objects{{box, makePose(0.2, -0.4, 0.1)}};
    Rng rng(21);
    std::vector<Eigen::VectorXd> qs;
    for (int i = 0; i < 4000; ++i)
        qs.push_back(Eigen::Vector3d(rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI)));
    std::vector<char> expected(qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i) expected[i] = world.robotCollides(qs[i], {}, objects);
    const auto countTrue = std::count(expected.begin(), expected.end(), 1);
    ASSERT_GT(countTrue, 400);
    ASSERT_LT(countTrue, 3600);
    std::vector<char> got[2];
    auto run = [&](int t) {
        got[t].resize(qs.size());
        for (int pass = 0; pass < 3; ++pass)
            for (std::size_t k = 0; k < qs.size(); ++k) {
                const std::size_t i = t == 0 ? k : qs.size() - 1 - k;  // different orders
                got[t][i] = world.robotCollides(qs[i], {}, objects);
            }
    };
    std::thread a(run, 0), b(run, 1);
    a.join();
    b.join();
    EXPECT_EQ(got[0], expected);
    EXPECT_EQ(got[1], expected);
}

TEST(CollisionWorld, BadInputsAreNamed) {
    CollisionWorld world;
    EXPECT_THROW(CollisionWorld(CollisionOptions{0.04, 1e-4}), std::invalid_argument);
    EXPECT_THROW(CollisionWorld(CollisionOptions{0.0003, 0.0002}), std::invalid_argument);
    try {
        world.addFixture("shelf", Shape::box(0.1, 0.0, 0.1), makePose(0, 0, 0));
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("shelf"), std::string::npos) << e.what();
    }
    EXPECT_THROW(world.robotCollidesWithFixtures(Eigen::Vector2d(0, 0)), std::logic_error);
    world.setRobot(testsupport::planarArm(2, 0.3));
    try {
        world.robotCollidesWithFixtures(Eigen::Vector3d(0, 0, 0));
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("3 entries"), std::string::npos) << e.what();
    }
    EXPECT_THROW(world.objectCollides(3, makePose(0, 0, 0), {}), std::out_of_range);
}

TEST(CollisionWorld, PandaModelSelfCollisionAndTable) {
    auto model = std::make_shared<const robot::RobotModel>(robot::RobotModel::builtin("panda"));
    CollisionWorld world;
    world.setRobot(RobotGeometry::fromModel(model, makePose(0, 0, 0)));
    const int table = world.addFixture("table", Shape::box(1.2, 1.2, 0.04), makePose(0.4, 0, -0.021));
    // The ready pose is free; bent down through the table it is not.
    Eigen::VectorXd ready(7);
    ready << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    for (const auto& c : world.robotContacts(ready, {}, {}))
        ADD_FAILURE() << world.bodyName(c.a) << " collides with " << world.bodyName(c.b) << " at the ready pose";
    Eigen::VectorXd down = ready;
    down[1] = 1.6;
    EXPECT_TRUE(world.robotCollidesWithFixtures(down));
    bool table_hit = false;
    for (const auto& c : world.robotContacts(down, {}, {})) table_hit |= c.b == BodyRef{BodyKind::Fixture, table};
    EXPECT_TRUE(table_hit);
    // The hand is the tool's parent and its fingers.
    const auto& g = world.robot();
    std::vector<std::string> hand;
    for (int l : g.handLinks) hand.push_back(g.linkNames[std::size_t(l)]);
    EXPECT_NE(std::find(hand.begin(), hand.end(), "panda_leftfinger"), hand.end());
    EXPECT_EQ(std::find(hand.begin(), hand.end(), "panda_link5"), hand.end());
}
