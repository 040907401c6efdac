// A run's declared parameters in their four layers (defaults, preset, the scene's planner block,
// the caller's settings), the scene's planner.params as the loader checks it, and the plan file
// recording what was not a default.
#include "manipulation/ManipulationWorld.h"
#include "planio/ParamCatalogue.h"
#include "planio/ProblemFile.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace hbf;
using namespace hbf::planio;

namespace {

scene::PlannerSettings sceneBlock() {
    scene::PlannerSettings s;
    s.setParam("search.greedy_growth", 0.0, true);  // against the tabletop preset's true
    s.setParam("manip.ik.restarts", 7.0);
    s.setParam("manip.motion.resolution", 0.01);
    return s;
}

// The scene text of pick_place_gripper with a planner block spliced in before the last brace.
std::string withPlannerBlock(const std::string& block) {
    std::ifstream in(std::string(HBF_SOURCE_DIR) + "/scenes/examples/pick_place_gripper.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t end = text.rfind('}');
    return text.substr(0, end) + ",\n  \"planner\": " + block + "\n}\n";
}

std::string loadError(const std::string& block) {
    try {
        (void)scene::parseScene(withPlannerBlock(block), "x.json",
                                std::string(HBF_SOURCE_DIR) + "/scenes/examples",
                                problemLoadOptions());
    } catch (const scene::SceneError& e) {
        return e.what();
    }
    return "(loaded)";
}

}  // namespace

TEST(RunParams, EachLayerOverTheOneBefore) {
    // Defaults, then the preset: tabletop grows greedily, blocksworld does not.
    EXPECT_TRUE(runParams(scene::SceneKind::Tabletop, {}).flag("search.greedy_growth"));
    EXPECT_FALSE(runParams(scene::SceneKind::Blocksworld, {}).flag("search.greedy_growth"));
    // The scene over the preset.
    const ParamSet fromScene = runParams(scene::SceneKind::Tabletop, sceneBlock());
    EXPECT_FALSE(fromScene.flag("search.greedy_growth"));
    EXPECT_EQ(fromScene.integer("manip.ik.restarts"), 7);
    // The caller over the scene, even when the caller's value is the declared default.
    const double defaultRestarts = allParams().value("manip.ik.restarts");
    const ParamSet fromCaller = runParams(scene::SceneKind::Tabletop, sceneBlock(),
                                          {{"manip.ik.restarts", defaultRestarts},
                                           {"search.greedy_growth", 1.0}});
    EXPECT_EQ(fromCaller.value("manip.ik.restarts"), defaultRestarts);
    EXPECT_TRUE(fromCaller.flag("search.greedy_growth"));
    EXPECT_EQ(fromCaller.real("manip.motion.resolution"), 0.01);
    // changed() is what a plan records: the preset's value, the scene's, not the caller's default.
    const auto changed = fromCaller.changed();
    EXPECT_EQ(changed.size(), 2u);
    EXPECT_THROW(runParams(scene::SceneKind::Tabletop, {}, {{"manip.ik.restarts", 0.0}}),
                 std::invalid_argument);
}

TEST(RunParams, OptionsTakeTheScenesTypedSettingsOnlyWhereTheCallerGaveNone) {
    scene::PlannerSettings s = sceneBlock();
    s.heuristic = "zero";
    s.search = "hill";
    s.seed = 42;
    planner::PlannerOptions caller;
    caller.heuristic = planner::HeuristicKind::Add;
    (void)caller.set("search.greedy_growth", 1.0);

    const planner::PlannerOptions none = layeredOptions(s, caller, {});
    EXPECT_EQ(none.heuristic, planner::HeuristicKind::Zero);
    EXPECT_EQ(none.search, planner::SearchKind::HillClimbing);
    EXPECT_EQ(none.seed, 42u);
    // The scene's search.* first, the caller's after: the caller's greedy growth wins.
    ASSERT_EQ(none.settings().size(), 2u);
    EXPECT_EQ(none.explicitValue("search.greedy_growth"), 1.0);

    const planner::PlannerOptions all = layeredOptions(s, caller, {true, true, true});
    EXPECT_EQ(all.heuristic, planner::HeuristicKind::Add);
    EXPECT_EQ(all.search, caller.search);
    EXPECT_EQ(all.seed, caller.seed);
}

TEST(RunParams, SceneParamsAreCheckedAtTheirLine) {
    const std::string unknown = loadError("{\"params\": {\"manip.ik.restart\": 3}}");
    EXPECT_NE(unknown.find("x.json:"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("planner.params.manip.ik.restart"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("did you mean 'manip.ik.restarts'"), std::string::npos) << unknown;

    const std::string range = loadError("{\"params\": {\"manip.ik.restarts\": 0}}");
    EXPECT_NE(range.find("must be an integer in [1, 1000]"), std::string::npos) << range;

    const std::string type = loadError("{\"params\": {\"search.greedy_growth\": 1}}");
    EXPECT_NE(type.find("is true or false, got a number"), std::string::npos) << type;

    const std::string notBool = loadError("{\"params\": {\"manip.ik.restarts\": true}}");
    EXPECT_NE(notBool.find("is a number in [1, 1000]"), std::string::npos) << notBool;

    const std::string twice = loadError(
        "{\"sampler\": {\"motion_resolution\": 0.01}, \"params\": {\"manip.motion.resolution\": "
        "0.02}}");
    EXPECT_NE(twice.find("is set twice"), std::string::npos) << twice;

    const std::string notObject = loadError("{\"params\": [1]}");
    EXPECT_NE(notObject.find("must be an object of declared parameters"), std::string::npos)
        << notObject;

    EXPECT_EQ(loadError("{\"params\": {\"manip.ik.restarts\": 3, \"search.greedy_growth\": "
                        "false}}"),
              "(loaded)");
}

TEST(RunParams, TheSavedSceneReadsAsWritten) {
    const scene::Scene s = scene::parseScene(
        withPlannerBlock("{\"sampler\": {\"samples_per_batch\": 2}, \"params\": "
                         "{\"search.greedy_growth\": false, \"manip.ik.restarts\": 3}}"),
        "x.json", std::string(HBF_SOURCE_DIR) + "/scenes/examples", problemLoadOptions());
    const std::string text = scene::serializeScene(s);
    // The older sampler spelling is saved as the parameter it stands for.
    EXPECT_EQ(text.find("\"sampler\""), std::string::npos);
    EXPECT_NE(text.find("\"manip.samples.per_batch\": 2"), std::string::npos) << text;
    EXPECT_NE(text.find("\"search.greedy_growth\": false"), std::string::npos) << text;
    EXPECT_NE(text.find("\"manip.ik.restarts\": 3"), std::string::npos) << text;
    const scene::Scene back = scene::parseScene(
        text, "y.json", std::string(HBF_SOURCE_DIR) + "/scenes/examples", problemLoadOptions());
    EXPECT_EQ(back.planner, s.planner);
}

TEST(RunParams, ALoadedProblemIsBuiltWithTheLayeredValues) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hbf-runparams";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / "scene.json";
    {
        std::ofstream out(file);
        // Absolute base: the scene's relative paths (none for a built-in robot) stay valid.
        out << withPlannerBlock(
            "{\"params\": {\"manip.motion.resolution\": 0.01, \"manip.ik.restarts\": 5}}");
    }
    const LoadedProblem fromScene = loadProblemFile(file.string());
    ASSERT_NE(fromScene.world(), nullptr);
    EXPECT_EQ(fromScene.world()->params().motionResolution, 0.01);
    EXPECT_EQ(fromScene.world()->params().ikRestarts, 5);
    const LoadedProblem fromCaller =
        loadProblemFile(file.string(), {{"manip.motion.resolution", 0.03}});
    EXPECT_EQ(fromCaller.world()->params().motionResolution, 0.03);
    EXPECT_EQ(fromCaller.world()->params().ikRestarts, 5);
    EXPECT_EQ(fromCaller.params.real("manip.motion.resolution"), 0.03);
    std::filesystem::remove_all(dir);
}
