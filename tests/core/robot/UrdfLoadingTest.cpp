#include "robot/RobotModel.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace hbf::robot {
namespace {

namespace fs = std::filesystem;

class UrdfLoadingTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("hbf_urdf_test_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "meshes");
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const fs::path& rel, const std::string& text) const {
        std::ofstream(dir_ / rel, std::ios::binary) << text;
        return dir_ / rel;
    }
    fs::path dir_;
};

// A tetrahedron 0.1 m on a side, as OBJ.
const char* kTetraObj =
    "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

std::string oneLinkRobot(const std::string& collision, const std::string& extra = "") {
    return R"(<?xml version="1.0"?><robot name="r">
  <link name="base"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="arm">)" +
           collision + R"(</link>
  <joint name="t" type="fixed"><parent link="arm"/><child link="tcp"/><origin xyz="0.5 0 0"/></joint>
  <link name="tcp"/>)" +
           extra + "</robot>";
}

std::string loadError(const std::string& xml, const fs::path& dir) {
    try {
        RobotModel::fromUrdfString(xml, dir, {}, "test.urdf");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << xml;
    return {};
}

TEST_F(UrdfLoadingTest, MalformedDescriptionsAreErrorsNotCrashes) {
    EXPECT_NE(loadError("", dir_).find("empty"), std::string::npos);
    EXPECT_NE(loadError("<robot name='r'><link name='a'>", dir_).find("test.urdf"),
              std::string::npos);
    EXPECT_NE(loadError("not xml at all", dir_).find("not a valid URDF"), std::string::npos);
    // A joint naming a missing link.
    EXPECT_NE(
        loadError(R"(<robot name="r"><link name="a"/><joint name="j" type="fixed"><parent link="a"/>
        <child link="ghost"/></joint></robot>)",
                  dir_)
            .find("test.urdf"),
        std::string::npos);
    // Revolute without limits: urdfdom's own reason reaches the message.
    const std::string noLimits = loadError(
        R"(<robot name="r"><link name="a"/><link name="tcp"/><joint name="j" type="revolute">
        <parent link="a"/><child link="tcp"/></joint></robot>)",
        dir_);
    EXPECT_NE(noLimits.find("does not specify limits"), std::string::npos) << noLimits;
    const std::string floating = loadError(R"(<robot name="r"><link name="a"/><link name="tcp"/>
        <joint name="free" type="floating"><parent link="a"/><child link="tcp"/></joint></robot>)",
                                           dir_);
    EXPECT_NE(floating.find("joint 'free': floating and planar joints are not supported"),
              std::string::npos)
        << floating;
    EXPECT_THROW(RobotModel::fromUrdfFile(dir_ / "missing.urdf"), std::runtime_error);
    EXPECT_THROW(RobotModel::builtin("r2d2"), std::runtime_error);
}

TEST_F(UrdfLoadingTest, MissingToolFrameIsNamed) {
    const std::string msg = loadError(R"(<robot name="r"><link name="a"/></robot>)", dir_);
    EXPECT_NE(msg.find("no tool frame"), std::string::npos) << msg;
    RobotLoadOptions options;
    options.toolLinkNames = {"a"};
    EXPECT_EQ(
        RobotModel::fromUrdfString(R"(<robot name="r"><link name="a"/></robot>)", dir_, options)
            .dof(),
        0);
}

TEST_F(UrdfLoadingTest, CylinderWithEndSpheresBecomesACapsule) {
    const RobotModel r = RobotModel::fromUrdfString(oneLinkRobot(R"(
      <collision><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
      <collision><origin xyz="0.05 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
      <collision><origin xyz="0.35 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
      <collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.02"/></geometry></collision>
      <collision><geometry><box size="0.1 0.2 0.3"/></geometry></collision>)"),
                                                    dir_);
    const Link& arm = r.links()[static_cast<std::size_t>(r.linkIndex("arm"))];
    ASSERT_EQ(arm.collision.size(), 3u);
    EXPECT_EQ(arm.collision[0].shape.kind, geometry::ShapeKind::Capsule);
    EXPECT_DOUBLE_EQ(arm.collision[0].shape.radius, 0.04);
    EXPECT_DOUBLE_EQ(arm.collision[0].shape.length, 0.3);
    EXPECT_TRUE(arm.collision[0].origin.translation().isApprox(Eigen::Vector3d(0.2, 0, 0)));
    EXPECT_EQ(arm.collision[1].shape.kind, geometry::ShapeKind::Sphere);  // unrelated sphere kept
    EXPECT_EQ(arm.collision[2].shape.kind, geometry::ShapeKind::Box);
    EXPECT_TRUE(arm.collision[2].shape.size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
}

TEST_F(UrdfLoadingTest, MeshesResolveRelativeAndPackagePaths) {
    write("meshes/tetra.obj", kTetraObj);
    const std::string xml = oneLinkRobot(R"(
      <collision><geometry><mesh filename="meshes/tetra.obj" scale="2 2 2"/></geometry></collision>
      <collision><geometry><mesh filename="package://my_robot/meshes/tetra.obj"/></geometry></collision>)");
    const fs::path urdf = write("robot.urdf", xml);
    const RobotModel r = RobotModel::fromUrdfFile(urdf);
    const Link& arm = r.links()[static_cast<std::size_t>(r.linkIndex("arm"))];
    ASSERT_EQ(arm.collision.size(), 2u);
    ASSERT_EQ(arm.collision[0].shape.kind, geometry::ShapeKind::Mesh);
    EXPECT_TRUE(arm.collision[0].shape.mesh->bounds().max().isApprox(Eigen::Vector3d(0.2, 0.2, 0.2),
                                                                     1e-6));  // assimp reads floats
    EXPECT_TRUE(
        arm.collision[1].shape.mesh->bounds().max().isApprox(Eigen::Vector3d(0.1, 0.1, 0.1), 1e-6));
    EXPECT_EQ(arm.collision[0].shape.mesh->vertices.size(), 4u);  // the hull of the tetrahedron
    EXPECT_EQ(arm.collision[1].shape.meshPath, "package://my_robot/meshes/tetra.obj");

    const std::string missing = loadError(
        oneLinkRobot(
            R"(<collision><geometry><mesh filename="meshes/nope.stl"/></geometry></collision>)"),
        dir_);
    EXPECT_NE(missing.find("link 'arm'"), std::string::npos) << missing;
    EXPECT_NE(missing.find("nope.stl"), std::string::npos) << missing;
    EXPECT_NE(missing.find("file not found"), std::string::npos) << missing;
}

TEST_F(UrdfLoadingTest, LinkMeshesBecomeTheirHullAndFlatOnesAreRefused) {
    // A tetrahedron with a point inside and one on an edge: the hull keeps the four corners.
    write("meshes/cloud.obj",
          "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nv 0.02 0.02 0.02\nv 0.05 0 0\n"
          "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 1 5 6\n");
    const RobotModel r = RobotModel::fromUrdfString(
        oneLinkRobot(
            R"(<collision><geometry><mesh filename="meshes/cloud.obj"/></geometry></collision>)"),
        dir_);
    const Link& arm = r.links()[static_cast<std::size_t>(r.linkIndex("arm"))];
    ASSERT_EQ(arm.collision.size(), 1u);
    EXPECT_EQ(arm.collision[0].shape.mesh->vertices.size(), 4u);
    EXPECT_EQ(arm.collision[0].shape.mesh->triangles.size(), 4u);

    // A square tilted out of every axis plane is flat, whatever the rounding of its coordinates.
    write("meshes/flat.obj",
          "v 0 0 0\nv 0.06 0.08 0\nv 0.06 0.08 0.1\nv 0 0 0.1\nf 1 2 3\nf 1 3 4\n");
    const std::string flat = loadError(
        oneLinkRobot(
            R"(<collision><geometry><mesh filename="meshes/flat.obj"/></geometry></collision>)"),
        dir_);
    EXPECT_NE(flat.find("link 'arm': mesh 'meshes/flat.obj' is flat or degenerate"),
              std::string::npos)
        << flat;
}

TEST_F(UrdfLoadingTest, DisableCollisionsElementsAddFilteredPairs) {
    const std::string base = R"(<robot name="r"><link name="a"/><link name="b"/><link name="tcp"/>
        <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
        <joint name="j2" type="revolute"><parent link="b"/><child link="tcp"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
    const RobotModel plain = RobotModel::fromUrdfString(base + "</robot>", dir_);
    EXPECT_FALSE(plain.isSelfCollisionFiltered(plain.linkIndex("a"), plain.linkIndex("tcp")));
    const RobotModel filtered = RobotModel::fromUrdfString(
        base +
            R"(<!-- <disable_collisions link1="a" link2="ghost"/> --><disable_collisions link1="tcp" link2="a"/></robot>)",
        dir_);
    EXPECT_TRUE(
        filtered.isSelfCollisionFiltered(filtered.linkIndex("a"), filtered.linkIndex("tcp")));
    // Errors name the file, the element's line and the element.
    const std::string msg =
        loadError(base + "\n\n<disable_collisions link1=\"a\" link2=\"ghost\"/></robot>", dir_);
    EXPECT_NE(msg.find("test.urdf:5: <disable_collisions link1=\"a\" link2=\"ghost\">"),
              std::string::npos)
        << msg;
    const std::string half = loadError(base + "\n<disable_collisions link1=\"a\"/></robot>", dir_);
    EXPECT_NE(half.find("test.urdf:4: <disable_collisions>: missing attribute 'link2'"),
              std::string::npos)
        << half;
    // Elements in CDATA or comments are text, not elements.
    const RobotModel quoted = RobotModel::fromUrdfString(
        base + R"(<![CDATA[<disable_collisions link1="a" link2="tcp"/>]]></robot>)", dir_);
    EXPECT_FALSE(quoted.isSelfCollisionFiltered(quoted.linkIndex("a"), quoted.linkIndex("tcp")));
}

TEST_F(UrdfLoadingTest, ContinuousJointsWrapInsteadOfClamping) {
    const RobotModel r =
        RobotModel::fromUrdfString(R"(<robot name="r"><link name="a"/><link name="tcp"/>
        <joint name="spin" type="continuous"><parent link="a"/><child link="tcp"/><axis xyz="0 0 1"/></joint></robot>)",
                                   dir_);
    ASSERT_EQ(r.dof(), 1);
    EXPECT_TRUE(r.isContinuous(0));
    Eigen::VectorXd q(1);
    q << 3 * 3.141592653589793 + 0.5;
    EXPECT_NEAR(r.clampToLimits(q)[0], -3.141592653589793 + 0.5, 1e-12);
    EXPECT_TRUE(r.withinLimits(q));
}

TEST_F(UrdfLoadingTest, ResourcesDirectoryCanBeOverridden) {
    fs::create_directories(dir_ / "robots");
    write("robots/pusher.urdf", R"(<robot name="tiny"><link name="tcp"/></robot>)");
    ::setenv("HBF_RESOURCES_DIR", dir_.c_str(), 1);
    const RobotModel r = RobotModel::builtin("pusher");
    ::unsetenv("HBF_RESOURCES_DIR");
    EXPECT_EQ(r.name(), "tiny");
    EXPECT_EQ(RobotModel::builtin("pusher").name(), "pusher");
}

}  // namespace
}  // namespace hbf::robot
