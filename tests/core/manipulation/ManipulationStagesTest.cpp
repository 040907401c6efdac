// The stages of the tabletop domain on their own: the declared parameters, the robot capabilities
// (built-in, declared in a scene, refused when malformed) and the grasp generator's directions.
#include "PlanHelpers.h"

#include "manipulation/GraspGenerator.h"
#include "manipulation/ManipulationParams.h"
#include "scene/SceneError.h"
#include "scene/SceneWriter.h"
#include "util/Params.h"

#include <cmath>
#include <set>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

// A one-object scene for `robot` (a JSON object's members) with a 5 cm cube on a table.
std::string sceneText(const std::string& robot) {
    return R"({
  "version": 1,
  "robot": {)" +
           robot + R"(},
  "fixtures": [
    {"id": "table", "role": "table", "shape": {"type": "box", "size": [1.2, 1.2, 0.05]},
     "pose": {"xyz": [0.5, 0, -0.025]}}
  ],
  "objects": [
    {"id": "A", "shape": {"type": "box", "size": [0.05, 0.05, 0.05]}, "pose": {"xyz": [0.5, 0, 0.025]}}
  ],
  "goal": [{"type": "hand_empty"}]
})";
}

scene::Scene parse(const std::string& robot) {
    return scene::parseScene(sceneText(robot), "caps.json", HBF_SOURCE_DIR);
}

const char* kPanda = R"("model": "panda", "initial": [0, -0.785, 0, -2.356, 0, 1.571, 0.785])";

scene::SceneError loadError(const std::string& robot) {
    try {
        parse(robot);
    } catch (const scene::SceneError& e) {
        return e;
    }
    ADD_FAILURE() << "loaded: " << robot;
    return scene::SceneError("", 0, 0, "", "");
}

}  // namespace

TEST(ManipulationStages, EveryParameterIsDeclaredOnceWithItsDefaultInRange) {
    const ManipulationParams defaults;
    std::set<std::string> names;
    for (const ManipulationParamSpec& s : manipulationParamSpecs()) {
        EXPECT_EQ(s.name.rfind("manip.", 0), 0u) << s.name;
        EXPECT_TRUE(names.insert(s.name).second) << "declared twice: " << s.name;
        EXPECT_FALSE(s.description.empty()) << s.name;
        const double v =
            std::visit([&defaults](auto f) { return static_cast<double>(defaults.*f); }, s.field);
        EXPECT_LE(s.min, v) << s.name;
        EXPECT_LE(v, s.max) << s.name;
    }
    // No two declarations share a field.
    const auto& specs = manipulationParamSpecs();
    for (size_t i = 0; i < specs.size(); ++i)
        for (size_t j = i + 1; j < specs.size(); ++j)
            EXPECT_FALSE(specs[i].field == specs[j].field)
                << specs[i].name << ", " << specs[j].name;
}

TEST(ManipulationStages, ParametersGoThroughAParamSet) {
    ParamSet set;
    declareManipulationParams(set);
    EXPECT_EQ(set.specs().size(), manipulationParamSpecs().size());
    EXPECT_EQ(set.integer("manip.ik.restarts"), 12);
    EXPECT_DOUBLE_EQ(set.real("manip.retreat.back"), 0.08);
    EXPECT_FALSE(set.set("manip.ik.place_restarts", "5").has_value());
    EXPECT_FALSE(set.set("manip.retreat.lift", "0.07").has_value());
    EXPECT_TRUE(set.set("manip.ik.place_restarts", "0").has_value());  // out of range
    EXPECT_TRUE(set.set("manip.ik.restarts", "2.5").has_value());      // not an integer
    const ManipulationParams p = manipulationParamsFrom(set);
    EXPECT_EQ(p.ikPlaceRestarts, 5);
    EXPECT_DOUBLE_EQ(p.retreatLift, 0.07);
    EXPECT_EQ(p.ikRestarts, ManipulationParams{}.ikRestarts);
}

TEST(ManipulationStages, BuiltInRobotsDeclareWhatTheyCanDo) {
    const scene::RobotCapabilities pusher = scene::builtInCapabilities("pusher");
    EXPECT_FALSE(pusher.grasp);
    EXPECT_TRUE(pusher.push);
    EXPECT_TRUE(pusher.graspDirections.empty());
    const scene::RobotCapabilities gripper = scene::builtInCapabilities("gripper");
    EXPECT_TRUE(gripper.graspsFrom(scene::GraspDirection::Top));
    EXPECT_FALSE(gripper.graspsFrom(scene::GraspDirection::Side));
    EXPECT_FALSE(gripper.articulated);
    const scene::RobotCapabilities panda = scene::builtInCapabilities("panda");
    EXPECT_TRUE(panda.graspsFrom(scene::GraspDirection::Side));
    EXPECT_TRUE(panda.articulated);
    EXPECT_THROW(scene::builtInCapabilities("robby"), std::invalid_argument);
}

TEST(ManipulationStages, DeclaredFingerGapsAreTheHandsMeasuredOnes) {
    // The declared gap of each built-in hand is the one its geometry measures (a URDF robot
    // without a declaration gets the measured one).
    for (const char* file :
         {"scenes/examples/pick_place_gripper.json", "scenes/examples/pick_place_panda.json"}) {
        scene::Scene s = loadExample(file);
        const auto declared = ManipulationWorld::create(s);
        s.robot.capabilities = s.robot.effectiveCapabilities();
        s.robot.capabilities->fingerGap.reset();
        const auto measured = ManipulationWorld::create(s);
        EXPECT_NEAR(declared->handOpening(), measured->handOpening(), 1e-12) << file;
        EXPECT_GT(declared->handOpening(), 0.05) << file;
    }
}

TEST(ManipulationStages, ASceneDeclaresARobotsCapabilities) {
    const scene::Scene s = parse(
        std::string(kPanda) + R"(, "capabilities": {"push": false, "grasp_directions": ["top"]})");
    ASSERT_TRUE(s.robot.capabilities.has_value());
    const scene::RobotCapabilities c = s.robot.effectiveCapabilities();
    EXPECT_TRUE(c.grasp);
    EXPECT_FALSE(c.push);
    EXPECT_EQ(c.graspDirections, std::vector<scene::GraspDirection>{scene::GraspDirection::Top});
    EXPECT_TRUE(c.articulated);  // the panda's, not stated
    ASSERT_TRUE(c.fingerGap.has_value());
    EXPECT_DOUBLE_EQ(*c.fingerGap, 0.08);
    // Written and read back the same.
    const scene::Scene again =
        scene::parseScene(scene::serializeScene(s), "again.json", HBF_SOURCE_DIR);
    EXPECT_EQ(again.robot, s.robot);
    // Only top grasps are generated for it.
    const auto world = ManipulationWorld::create(s);
    const auto grasps = candidateGrasps(*world, 0);
    ASSERT_FALSE(grasps.empty());
    for (const geometry::Pose& g : grasps) EXPECT_LT(g.linear().col(2).z(), -0.99);
}

TEST(ManipulationStages, TheGraspGeneratorMakesEachDeclaredDirection) {
    scene::Scene s = parse(std::string(kPanda) +
                           R"(, "capabilities": {"grasp_directions": ["side", "diagonal"]})");
    const auto world = ManipulationWorld::create(s);
    const auto grasps = candidateGrasps(*world, 0);
    int side = 0, diagonal = 0;
    for (const geometry::Pose& g : grasps) {
        const double z = g.linear().col(2).z();  // the approach axis, in the object's frame
        EXPECT_NEAR(g.linear().col(1).z(), 0.0, 1e-9) << "the fingers close horizontally";
        if (std::abs(z) < 1e-9)
            ++side;
        else if (z < -0.1 && z > -0.99)
            ++diagonal;
        else
            ADD_FAILURE() << "a grasp from another direction, approach z = " << z;
    }
    // A quarter turn between directions (manip.grasp.side_yaw_step): the four sides of the cube.
    EXPECT_EQ(side, 4);
    EXPECT_EQ(diagonal, 4);
}

TEST(ManipulationStages, MalformedCapabilitiesAreRefusedWithLineAndField) {
    struct Case {
        std::string capabilities, field, message;
    };
    const Case cases[] = {
        {R"({"grasp": "yes"})", "robot.capabilities.grasp", "must be true or false"},
        {R"({"grap": true})", "robot.capabilities.grap", "did you mean 'grasp'"},
        {R"({"grasp_directions": ["top", "front"]})", "robot.capabilities.grasp_directions[1]",
         "unknown value 'front'"},
        {R"({"grasp_directions": ["top", "top"]})", "robot.capabilities.grasp_directions[1]",
         "listed twice"},
        {R"({"grasp": false, "grasp_directions": ["top"]})", "robot.capabilities.grasp_directions",
         "cannot grasp"},
        {R"({"grasp_directions": []})", "robot.capabilities.grasp_directions",
         "at least one grasp direction"},
        {R"({"finger_gap": -0.1})", "robot.capabilities.finger_gap", "must be more than 0"},
        {R"([true])", "robot.capabilities", "must be robot capabilities"},
    };
    for (const Case& c : cases) {
        const scene::SceneError e =
            loadError(std::string(kPanda) + ", \"capabilities\": " + c.capabilities);
        EXPECT_EQ(e.line(), 3u) << c.capabilities;  // the robot's line
        EXPECT_EQ(e.field(), c.field) << c.capabilities;
        EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("caps.json:3:"), std::string::npos) << e.what();
    }
}

TEST(ManipulationStages, ARobotThatCannotGraspCannotHaveAHoldingGoal) {
    const scene::SceneError e = [] {
        try {
            scene::parseScene(R"({"version": 1,
 "robot": {"model": "panda", "initial": [0, -0.785, 0, -2.356, 0, 1.571, 0.785], "capabilities": {"grasp": false}},
 "fixtures": [{"id": "table", "role": "table", "shape": {"type": "box", "size": [1.2, 1.2, 0.05]},
               "pose": {"xyz": [0.5, 0, -0.025]}}],
 "objects": [{"id": "A", "shape": {"type": "box", "size": [0.05, 0.05, 0.05]}, "pose": {"xyz": [0.5, 0, 0.025]}}],
 "goal": [{"type": "holding", "object": "A"}]})",
                              "hold.json", HBF_SOURCE_DIR);
        } catch (const scene::SceneError& e) {
            return e;
        }
        return scene::SceneError("", 0, 0, "", "");
    }();
    EXPECT_NE(std::string(e.what()).find("cannot hold objects"), std::string::npos) << e.what();
}
