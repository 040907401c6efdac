// The initial state's checks: quiet on every shipped scene, and each kind of mistake named with
// its bodies (and, for resting, by how much).
#include "PlanHelpers.h"

#include "manipulation/InitialStateCheck.h"
#include "manipulation/ManipulationWorld.h"
#include "scene/ScenePose.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using namespace hbf;
using namespace hbf::manipulation;
using hbf::manipulation::test::loadExample;

namespace {

std::vector<SceneFinding> findings(const scene::Scene& s) {
    return checkInitialState(*ManipulationWorld::create(s));
}

std::string joined(const std::vector<SceneFinding>& f) {
    std::string out;
    for (const SceneFinding& x : f) out += std::string(toString(x.severity)) + ": " + x.message + "\n";
    return out;
}

scene::MovableObject& object(scene::Scene& s, const std::string& id) {
    for (scene::MovableObject& o : s.objects)
        if (o.id == id) return o;
    throw std::out_of_range(id);
}

void moveBy(scene::MovableObject& o, const Eigen::Vector3d& by) {
    o.pose = scene::ScenePose::fromRpy(o.pose.xyz() + by, o.pose.rpy());
}

}  // namespace

TEST(InitialStateCheck, EveryShippedSceneIsQuiet) {
    int scenes = 0;
    for (const char* folder : {"scenes/examples", "scenes/paper"}) {
        for (const auto& entry :
             std::filesystem::directory_iterator(std::string(HBF_SOURCE_DIR) + "/" + folder)) {
            if (entry.path().extension() != ".json") continue;
            const std::string rel = std::string(folder) + "/" + entry.path().filename().string();
            const scene::Scene s = loadExample(rel);
            if (s.robot.model.empty() && s.robot.urdfFile.empty()) continue;
            EXPECT_EQ(joined(findings(s)), "") << rel;
            ++scenes;
        }
    }
    EXPECT_GE(scenes, 8);
}

TEST(InitialStateCheck, AFloatingOrSunkObjectIsAWarningSayingByHowMuch) {
    scene::Scene s = loadExample("scenes/examples/push_cabinet.json");
    moveBy(object(s, "A"), {0, 0, 0.03});
    auto f = findings(s);
    ASSERT_EQ(f.size(), 1u) << joined(f);
    EXPECT_EQ(f[0].severity, SceneFinding::Severity::Warning);
    EXPECT_EQ(f[0].message, "object A floats 3 cm above fixture table");
    EXPECT_EQ(f[0].bodies, std::vector<std::string>{"A"});

    moveBy(object(s, "A"), {0, 0, -0.04});
    f = findings(s);
    ASSERT_EQ(f.size(), 1u) << joined(f);
    EXPECT_EQ(f[0].message, "object A sinks 1 cm into fixture table");
}

TEST(InitialStateCheck, OverlappingObjectsAreAnErrorNamingBoth) {
    scene::Scene s = loadExample("scenes/examples/push_cabinet.json");
    object(s, "B").pose = object(s, "A").pose;
    const auto f = findings(s);
    ASSERT_FALSE(f.empty());
    EXPECT_EQ(f[0].severity, SceneFinding::Severity::Error);
    EXPECT_EQ(f[0].message, "object A overlaps object B") << joined(f);
    EXPECT_EQ(f[0].bodies, (std::vector<std::string>{"A", "B"}));
}

TEST(InitialStateCheck, ARobotInCollisionAtItsInitialConfigurationIsAnError) {
    scene::Scene s = loadExample("scenes/paper/p3_regrasp.json");
    // The arm's base sunk into the table: its links are in the table at the start.
    s.robot.base = scene::ScenePose::fromRpy(s.robot.base.xyz() - Eigen::Vector3d(0, 0, 0.3),
                                             s.robot.base.rpy());
    const auto f = findings(s);
    ASSERT_FALSE(f.empty());
    EXPECT_EQ(f[0].severity, SceneFinding::Severity::Error);
    EXPECT_EQ(f[0].bodies.front(), "robot");
    EXPECT_NE(f[0].message.find("at its initial configuration"), std::string::npos) << joined(f);
    EXPECT_NE(f[0].message.find("in collision with fixture"), std::string::npos) << joined(f);
}
