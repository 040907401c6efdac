#include "robot/InverseKinematics.h"
#include "robot/RobotModel.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"
#include "util/Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace hbf::scene;

const fs::path kScenes = fs::path(HBF_SOURCE_DIR) / "scenes";

std::vector<fs::path> tabletopScenes() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(kScenes)) {
        if (entry.path().extension() == ".json" &&
            detectSceneKind(entry.path()) == SceneKind::Tabletop) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SceneFiles, EveryShippedSceneLoadsAndIsInCanonicalForm) {
    const std::vector<fs::path> files = tabletopScenes();
    EXPECT_GE(files.size(), 10u);
    SceneLoadOptions options;
    options.robotJointCount = &robotJointCount;  // the shipped URDFs' joint counts
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        Scene s;
        ASSERT_NO_THROW(s = loadScene(file, options));
        // Shipped scenes are written by the saver, so that editing one in the GUI changes only
        // what was edited.
        EXPECT_EQ(serializeScene(s), readText(file));
        EXPECT_FALSE(s.name.empty());
        EXPECT_FALSE(s.description.empty());
    }
}

Scene load(const std::string& relative) {
    return loadScene(kScenes / relative);
}

TEST(SceneFiles, TheDefaultSceneIsTheSlidesCabinetProblem) {
    const Scene s = load("examples/push_cabinet.json");
    EXPECT_EQ(s.robot.model, "pusher");
    ASSERT_NE(s.findObject("A"), nullptr);
    ASSERT_NE(s.findObject("B"), nullptr);
    ASSERT_EQ(s.goal.size(), 1u);
    EXPECT_EQ(s.goal[0].type, GoalConstraint::Type::InRegion);
    EXPECT_EQ(s.goal[0].object, "A");
    const Region* cabinet = s.findRegion(s.goal[0].region);
    ASSERT_NE(cabinet, nullptr);
    // B stands between A and the cabinet's opening (on the straight push line).
    const Eigen::Vector3d a = s.findObject("A")->pose.xyz();
    const Eigen::Vector3d b = s.findObject("B")->pose.xyz();
    const Eigen::Vector3d c = s.regionBox(*cabinet).center();
    const double t = (b - a).head<2>().dot((c - a).head<2>()) / (c - a).head<2>().squaredNorm();
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 1.0);
    EXPECT_LT(((a + t * (c - a)) - b).head<2>().norm(), 0.03);
}

TEST(SceneFiles, PaperProblemsMatchTheirDescriptions) {
    for (const char* name :
         {"p1_push", "p2_distractors", "p3_regrasp", "p4_stacking", "p5_crowded", "p6_separate"}) {
        const Scene s = load(std::string("paper/") + name + ".json");
        EXPECT_EQ(s.robot.model, "panda") << name;
    }
    EXPECT_GE(load("paper/p2_distractors.json").objects.size(), 21u);
    const Scene p5 = load("paper/p5_crowded.json");
    EXPECT_GE(p5.objects.size(), 20u);
    EXPECT_LE(p5.objects.size(), 40u);
    EXPECT_TRUE(std::all_of(p5.objects.begin(), p5.objects.end(), [](const MovableObject& m) {
        return m.shape.shape.kind == hbf::geometry::ShapeKind::Cylinder;
    }));
    const Scene p6 = load("paper/p6_separate.json");
    EXPECT_GE(p6.objects.size(), 8u);
    EXPECT_GE(p6.goal.size(), 8u);
}

// Every object of a paper problem within the Panda's reach (0.855 m from its shoulder, 0.333 m
// above the base), with a margin for the hand.
TEST(SceneFiles, PaperObjectsAreWithinThePandasReach) {
    for (const auto& entry : fs::directory_iterator(kScenes / "paper")) {
        if (entry.path().extension() != ".json") continue;
        const Scene s = loadScene(entry.path());
        const Eigen::Vector3d shoulder = s.robot.base.isometry() * Eigen::Vector3d(0, 0, 0.333);
        for (const MovableObject& m : s.objects) {
            EXPECT_LT((m.pose.xyz() - shoulder).norm(), 0.80) << entry.path() << " " << m.id;
        }
        for (const Region& r : s.regions) {
            const Eigen::AlignedBox3d box = s.regionBox(r);
            for (const auto corner :
                 {Eigen::AlignedBox3d::BottomLeftFloor, Eigen::AlignedBox3d::BottomRightFloor,
                  Eigen::AlignedBox3d::TopLeftFloor, Eigen::AlignedBox3d::TopRightFloor}) {
                EXPECT_LT((box.corner(corner) - shoulder).norm(), 0.85)
                    << entry.path() << " " << r.id;
            }
        }
    }
}

// Reachable in the sense that matters: the Panda's inverse kinematics finds a top-down hand pose
// over every object (the TCP level with the object's upper half) and over every region's centre.
TEST(SceneFiles, PaperObjectsAndRegionsHaveTopDownHandPoses) {
    const hbf::robot::RobotModel panda = hbf::robot::RobotModel::builtin("panda");
    const hbf::robot::InverseKinematics ik(panda);
    for (const auto& entry : fs::directory_iterator(kScenes / "paper")) {
        if (entry.path().extension() != ".json") continue;
        const Scene s = loadScene(entry.path());
        const hbf::geometry::Pose base = s.robot.base.isometry();
        const Eigen::VectorXd seed = Eigen::Map<const Eigen::VectorXd>(s.robot.initial.data(), 7);
        hbf::Rng rng(7);
        auto reachable = [&](const Eigen::Vector3d& p) {
            for (const double yaw : {0.0, 1.5707963267948966}) {
                if (ik.solve(hbf::robot::IkTarget::topDown(p, yaw, true), base, seed, rng).solved())
                    return true;
            }
            return false;
        };
        for (const MovableObject& m : s.objects) {
            const Eigen::AlignedBox3d b = m.shape.shape.worldBounds(m.pose.isometry());
            const Eigen::Vector3d grasp(b.center().x(), b.center().y(), b.max().z() - 0.02);
            EXPECT_TRUE(reachable(grasp)) << entry.path() << " " << m.id;
        }
        for (const Region& r : s.regions) {
            const Eigen::AlignedBox3d b = s.regionBox(r);
            EXPECT_TRUE(reachable({b.center().x(), b.center().y(), b.min().z() + 0.05}))
                << entry.path() << " " << r.id;
        }
    }
}

// The robot's initial configuration is clear of every fixture and object (bounding boxes of its
// links' collision shapes: conservative, so a pass means clear; resting contact, such as the
// pusher's disk on the table, is allowed within 0.5 mm).
TEST(SceneFiles, TheRobotStartsClearOfEverything) {
    for (const fs::path& file : tabletopScenes()) {
        const Scene s = loadScene(file);
        const hbf::robot::RobotModel robot =
            s.robot.model.empty() ? hbf::robot::RobotModel::fromUrdfFile(s.robot.urdfFile)
                                  : hbf::robot::RobotModel::builtin(s.robot.model);
        const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(
            s.robot.initial.data(), static_cast<Eigen::Index>(s.robot.initial.size()));
        const std::vector<hbf::geometry::Pose> links = robot.linkPoses(q, s.robot.base.isometry());
        std::vector<std::pair<std::string, Eigen::AlignedBox3d>> bodies;
        for (const Fixture& f : s.fixtures)
            bodies.emplace_back(f.id, f.shape.shape.worldBounds(f.pose.isometry()));
        for (const MovableObject& m : s.objects)
            bodies.emplace_back(m.id, m.shape.shape.worldBounds(m.pose.isometry()));
        for (std::size_t i = 0; i < robot.links().size(); ++i) {
            for (const auto& c : robot.links()[i].collision) {
                const Eigen::AlignedBox3d box = c.shape.worldBounds(links[i] * c.origin);
                for (const auto& [id, body] : bodies) {
                    const Eigen::AlignedBox3d overlap = box.intersection(body);
                    const bool penetrates =
                        !overlap.isEmpty() && (overlap.sizes().array() > 5e-4).all();
                    EXPECT_FALSE(penetrates)
                        << file << ": link " << robot.links()[i].name << " and " << id;
                }
            }
        }
    }
}

// Initial objects must not interpenetrate each other or the fixtures (bounding boxes of upright
// shapes, 0.5 mm tolerance for resting contact).
TEST(SceneFiles, NoTwoBodiesOverlapInitially) {
    for (const fs::path& file : tabletopScenes()) {
        const Scene s = loadScene(file);
        std::vector<std::pair<std::string, Eigen::AlignedBox3d>> boxes;
        for (const Fixture& f : s.fixtures)
            boxes.emplace_back(f.id, f.shape.shape.worldBounds(f.pose.isometry()));
        for (const MovableObject& m : s.objects)
            boxes.emplace_back(m.id, m.shape.shape.worldBounds(m.pose.isometry()));
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            for (std::size_t j = i + 1; j < boxes.size(); ++j) {
                const Eigen::AlignedBox3d overlap = boxes[i].second.intersection(boxes[j].second);
                const bool penetrates =
                    !overlap.isEmpty() && (overlap.sizes().array() > 5e-4).all();
                EXPECT_FALSE(penetrates)
                    << file << ": " << boxes[i].first << " and " << boxes[j].first;
            }
        }
    }
}

}  // namespace
