#include "scene/RobotJointCount.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "util/Random.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using hbf::scene::loadScene;
using hbf::scene::SceneError;

const fs::path kInvalid = fs::path(HBF_TEST_DATA_DIR) / "scenes" / "invalid";
const fs::path kValid = fs::path(HBF_TEST_DATA_DIR) / "scenes" / "valid";

SceneError loadError(const fs::path& file, const hbf::scene::SceneLoadOptions& options = {}) {
    try {
        loadScene(file, options);
    } catch (const SceneError& e) {
        return e;
    }
    ADD_FAILURE() << file << " loaded without an error";
    return SceneError("", 0, 0, "", "");
}

// One file of tests/data/scenes/invalid per loader rule, with the one error it must give.
struct InvalidCase {
    const char* name;
    std::uint32_t line;  // 0: not checked here (the file-level cases below)
    std::uint32_t column;
    const char* field;
    const char* message;  // a substring of SceneError::message()
};

const InvalidCase kCases[] = {
    {"malformed_json", 3, 3, "", "malformed JSON: expected ',' or '}' after an object member"},
    {"trailing_comma", 17, 72, "goal[1]", "trailing comma"},
    {"unknown_key", 14, 105, "objects[1].colr", "unknown key 'colr' (did you mean 'color'?)"},
    {"missing_field", 14, 5, "objects[1]", "missing required field 'pose'"},
    {"wrong_type", 4, 44, "robot.initial", "must be an array of joint values, got a string"},
    {"nan", 14, 88, "objects[1].pose.xyz[0]",
     "'NaN' is not a JSON number: JSON has no NaN or Infinity"},
    {"infinity", 14, 93, "objects[1].pose.xyz[1]", "'-Infinity' is not a JSON number"},
    {"overflow", 14, 96, "objects[1].pose.xyz[2]",
     "number 1e999 is too large for a double (overflows to infinity)"},
    {"negative_size", 15, 57, "objects[2].shape.size[1]", "must be positive, got -0.1"},
    {"zero_size", 6, 75, "fixtures[0].shape.size[1]", "must be positive, got 0"},
    {"nan_size", 6, 75, "fixtures[0].shape.size[1]", "'nan' is not a JSON number"},
    {"huge_extent", 14, 88, "objects[1].pose.xyz[0]", "must be within ±1000 m, got 5000"},
    {"huge_size", 6, 75, "fixtures[0].shape.size[1]", "must be at most 1000 m, got 2000"},
    {"zero_quaternion", 14, 112, "objects[1].pose.quat", "zero quaternion"},
    {"duplicate_id", 15, 12, "objects[2].id",
     "duplicate id 'A' (already used by objects[0] at line 13)"},
    {"duplicate_id_across_kinds", 15, 12, "objects[2].id",
     "duplicate id 'table' (already used by fixtures[0] at line 6)"},
    {"unknown_object", 17, 44, "goal[0].object", "unknown object 'D'"},
    {"unknown_region", 17, 59, "goal[0].region",
     "unknown region 'goal_aera' (did you mean 'goal_area'?)"},
    {"unknown_fixture", 10, 36, "regions[0].fixture",
     "unknown fixture 'tabel' (did you mean 'table'?)"},
    {"reference_wrong_kind", 17, 59, "goal[0].region", "'table' is a fixture, not a region"},
    {"missing_mesh", 15, 51, "objects[2].shape.path", "'meshes/missing.stl' not found"},
    {"mesh_escapes_folder", 15, 51, "objects[2].shape.path", "leads outside the scene's folder"},
    {"mesh_absolute_path", 15, 51, "objects[2].shape.path",
     "must be relative to the scene's folder, not absolute"},
    {"mesh_unsupported_type", 15, 51, "objects[2].shape.path", "unsupported file type"},
    {"wrong_version", 2, 14, "version",
     "unsupported format version 2 (this build reads version 1)"},
    {"missing_version", 1, 1, "", "missing required field 'version'"},
    {"duplicate_key", 4, 60, "robot.model", "duplicate key 'model' (first at line 4)"},
    {"unknown_kind", 3, 11, "kind", "unknown kind 'tabletpo' (did you mean 'tabletop'?)"},
    {"color_out_of_range", 14, 115, "objects[1].color[0]", "must be within [0, 1], got 1.5"},
    {"angle_in_degrees", 14, 118, "objects[1].pose.rpy[2]",
     "must be within ±2π (angles are radians, not degrees), got 90"},
    {"region_off_fixture", 10, 53, "regions[0].area", "extends beyond the top of fixture 'table'"},
    {"region_empty", 10, 86, "regions[0].area.max[1]",
     "must be greater than min[1] (0.2), got 0.2"},
    {"home_length_mismatch", 4, 68, "robot.home",
     "must have as many values as 'initial' (4), got 3"},
    {"robot_at_home_without_home", 17, 12, "goal[0]",
     "'robot_at_home' needs the robot's 'home' configuration"},
    {"pusher_holding", 17, 12, "goal[0]", "the pusher robot cannot hold objects"},
    {"cleaned_without_sink", 17, 12, "goal[0]", "'cleaned' needs a region with role 'sink'"},
    {"contradictory_goal", 17, 48, "goal[1]", "contradicts goal[0]: the robot has one hand"},
    {"duplicate_goal", 17, 48, "goal[1]", "repeats goal[0]"},
    {"on_itself", 17, 50, "goal[0].base", "an object cannot rest on itself"},
    {"empty_goal", 17, 11, "goal", "must have at least one constraint"},
    {"unknown_robot_model", 4, 22, "robot.model", "unknown value 'pandas' (did you mean 'panda'?)"},
    {"unknown_goal_type", 17, 21, "goal[0].type", "unknown value 'inside'"},
    {"not_an_object", 1, 1, "", "a scene must be a JSON object, got an array"},
    {"empty_file", 1, 1, "", "malformed JSON: empty document"},
    {"comment", 2, 3, "", "comments are not allowed in JSON"},
    {"unterminated_string", 3, 11, "name", "unterminated string"},
    {"bad_id", 14, 12, "objects[1].id", "'my object' is not a valid id"},
    {"negative_seed", 17, 23, "planner.seed", "must not be negative, got -1"},
    {"zero_timeout", 17, 28, "planner.timeout_s", "must be within (0, 1e+06] seconds, got 0"},
    {"fractional_iterations", 17, 33, "planner.max_iterations", "must be a whole number, got 2.5"},
    {"unknown_search", 17, 25, "planner.search", "unknown value 'hill_climbing'"},
    {"both_rpy_and_quat", 14, 122, "objects[1].pose.quat", "give either 'rpy' or 'quat', not both"},
    {"blocksworld_kind", 2, 11, "kind", "this is a blocksworld problem"},
    {"missing_robot", 1, 1, "", "missing required field 'robot'"},
    {"leading_zero", 14, 93, "objects[1].pose.xyz[1]", "numbers must not have leading zeros"},
    {"invalid_utf8", 3, 21, "name", "invalid UTF-8 in string"},
    {"missing_urdf", 4, 21, "robot.urdf", "'robots/arm.urdf' not found"},
    {"model_and_urdf", 4, 33, "robot.urdf", "give either 'model' or 'urdf', not both"},
    {"no_robot_model", 4, 12, "robot", "missing required field 'model' (a built-in robot) or 'urdf' (a file)"},
    {"deep_nesting", 3, 74,
     "name[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]["
     "0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]["
     "0][0][0]",
     "malformed JSON: nesting deeper than 64 levels"},
};

class InvalidScene : public testing::TestWithParam<InvalidCase> {};

TEST_P(InvalidScene, GivesItsOneSpecificErrorWithFileLineColumnAndField) {
    const InvalidCase& c = GetParam();
    const fs::path file = kInvalid / (std::string(c.name) + ".json");
    ASSERT_TRUE(fs::exists(file)) << file;
    const SceneError e = loadError(file);
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    if (c.line > 0) {
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_EQ(e.column(), c.column) << e.what();
    }
    // what() reads "file:line:column: field: message".
    std::string expected = file.string();
    if (e.line() > 0) expected += ":" + std::to_string(e.line()) + ":" + std::to_string(e.column());
    expected += ": ";
    if (!e.field().empty()) expected += e.field() + ": ";
    EXPECT_EQ(std::string(e.what()), expected + e.message());
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidScene, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<InvalidCase>& info) {
                             return std::string(info.param.name);
                         });

TEST(SceneLoader, EveryInvalidFileIsCoveredByATest) {
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(kInvalid)) {
        if (entry.path().extension() != ".json") continue;
        ++files;
        const std::string stem = entry.path().stem().string();
        const bool covered = std::any_of(std::begin(kCases), std::end(kCases),
                                         [&](const InvalidCase& c) { return stem == c.name; });
        EXPECT_TRUE(covered) << entry.path();
    }
    EXPECT_EQ(files, std::size(kCases));
}

TEST(SceneLoader, ExampleFromTheFormatDocumentation) {
    const SceneError e = loadError(kInvalid / "negative_size.json");
    EXPECT_EQ(std::string(e.what()),
              (kInvalid / "negative_size.json").string() +
                  ":15:57: objects[2].shape.size[1]: must be positive, got -0.1");
}

class TempDir {
  public:
    TempDir() {
        path_ = fs::temp_directory_path() /
                ("hbf-scene-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

  private:
    static inline int counter_ = 0;
    fs::path path_;
};

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SceneLoader, RefusesA100MegabyteFileWithoutReadingIt) {
    TempDir dir;
    const fs::path big = dir.path() / "big.json";
    writeText(big, "{");
    fs::resize_file(big, 100u << 20);  // sparse: costs no disk
    const SceneError e = loadError(big);
    EXPECT_EQ(e.line(), 0u);
    EXPECT_NE(e.message().find("file too large (104857600 bytes; the limit is 16777216)"),
              std::string::npos)
        << e.what();
}

TEST(SceneLoader, MissingFileAndFolderAreClearErrors) {
    TempDir dir;
    EXPECT_EQ(loadError(dir.path() / "nothere.json").message(), "cannot open: no such file");
    EXPECT_EQ(loadError(dir.path()).message(), "is a folder, not a file");
}

TEST(SceneLoader, RefusesAMeshLinkThatLeadsOutOfTheScenesFolder) {
    TempDir dir;
    fs::create_directories(dir.path() / "scene" / "meshes");
    fs::copy_file(kValid / "meshes" / "cube.stl", dir.path() / "outside.stl");
    fs::create_symlink(dir.path() / "outside.stl", dir.path() / "scene" / "meshes" / "link.stl");
    std::string text = readText(kValid / "minimal.json");
    const std::string box = "{\"type\": \"box\", \"size\": [0.05, 0.05, 0.05]}";
    text.replace(text.rfind(box), box.size(),
                 "{\"type\": \"mesh\", \"path\": \"meshes/link.stl\"}");
    writeText(dir.path() / "scene" / "s.json", text);
    const SceneError e = loadError(dir.path() / "scene" / "s.json");
    EXPECT_EQ(e.field(), "objects[0].shape.path");
    EXPECT_NE(e.message().find("resolves (through a link) outside the scene's folder"),
              std::string::npos)
        << e.what();
}

TEST(SceneLoader, LoadsTheMinimalScene) {
    const hbf::scene::Scene s = loadScene(kValid / "minimal.json");
    EXPECT_EQ(s.robot.model, "gripper");
    EXPECT_EQ(s.robot.initial, (std::vector<double>{0, 0, 0.5, 0}));
    ASSERT_EQ(s.fixtures.size(), 1u);
    EXPECT_EQ(s.fixtures[0].role, hbf::scene::FixtureRole::Obstacle);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].shape.shape.kind, hbf::geometry::ShapeKind::Box);
    EXPECT_TRUE(s.objects[0].pose.isometry().isApprox(hbf::geometry::makePose(0, 0, 0.025)));
    ASSERT_EQ(s.goal.size(), 1u);
    EXPECT_EQ(s.goal[0], hbf::scene::GoalConstraint::holding("A"));
    EXPECT_TRUE(s.planner.empty());
}

TEST(SceneLoader, LoadsEveryFieldOfTheFormat) {
    using namespace hbf::scene;
    const Scene s = loadScene(kValid / "all_features.json");
    EXPECT_EQ(s.name, "every field");
    ASSERT_TRUE(s.robot.home.has_value());
    EXPECT_EQ(s.robot.base.form(), ScenePose::Form::Quaternion);
    ASSERT_EQ(s.fixtures.size(), 3u);
    EXPECT_EQ(s.fixtures[0].role, FixtureRole::Table);
    EXPECT_EQ(s.fixtures[0].color, (Color{0.55, 0.4, 0.25, 1.0}));
    EXPECT_EQ(s.fixtures[2].shape.shape.kind, hbf::geometry::ShapeKind::Mesh);
    EXPECT_EQ(s.fixtures[2].shape.meshScale, Eigen::Vector3d::Constant(0.1));
    EXPECT_EQ(s.fixtures[2].shape.meshFile, (kValid / "meshes" / "cube.stl").lexically_normal());
    EXPECT_EQ(s.fixtures[2].shape.shape.mesh, nullptr);  // no importer given
    ASSERT_EQ(s.regions.size(), 3u);
    EXPECT_EQ(s.regions[0].role, RegionRole::Sink);
    EXPECT_EQ(s.regions[1].role, RegionRole::Stove);
    EXPECT_EQ(s.regions[2].kind, Region::Kind::Volume);
    const Eigen::AlignedBox3d sink = s.regionBox(s.regions[0]);
    EXPECT_DOUBLE_EQ(sink.min().z(), 0.0);  // the table's top
    EXPECT_DOUBLE_EQ(sink.max().x(), -0.3);
    ASSERT_EQ(s.objects.size(), 6u);
    EXPECT_EQ(s.objects[0].cleaned, false);
    EXPECT_EQ(s.objects[0].cooked, false);
    EXPECT_FALSE(s.objects[1].cleaned.has_value());
    EXPECT_EQ(s.objects[2].shape.shape.kind, hbf::geometry::ShapeKind::Capsule);
    const Eigen::Vector3d axis = s.objects[2].pose.isometry().linear() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(axis.x(), 1.0, 1e-12);  // the pill lies along x
    EXPECT_EQ(s.goal.size(), 6u);
    EXPECT_EQ(s.goal[3], GoalConstraint::on("A", "B"));
    EXPECT_EQ(s.planner.search, "gbfs");
    EXPECT_EQ(s.planner.seed, 18446744073709551615ull);
    EXPECT_EQ(s.planner.timeoutS, 30.0);
    EXPECT_EQ(s.planner.maxIterations, 5000u);
    ASSERT_NE(s.planner.findParam("manip.samples.per_batch"), nullptr);
    EXPECT_EQ(s.planner.findParam("manip.samples.per_batch")->value, 4.0);
    ASSERT_NE(s.planner.findParam("manip.motion.resolution"), nullptr);
    EXPECT_EQ(s.planner.findParam("manip.motion.resolution")->value, 0.01);
    ASSERT_NE(s.planner.findParam("search.greedy_growth"), nullptr);
    EXPECT_TRUE(s.planner.findParam("search.greedy_growth")->boolean);
    EXPECT_EQ(s.planner.findParam("search.greedy_growth")->value, 0.0);
}

TEST(SceneLoader, MeshImporterIsCalledAndItsMeshScaled) {
    hbf::scene::SceneLoadOptions options;
    int calls = 0;
    options.meshImporter = [&](const fs::path& file) {
        ++calls;
        EXPECT_EQ(file.filename(), "cube.stl");
        auto mesh = std::make_shared<hbf::geometry::TriangleMesh>();
        mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
        mesh->triangles = {{0, 1, 2}};
        return mesh;
    };
    const hbf::scene::Scene s = loadScene(kValid / "all_features.json", options);
    EXPECT_EQ(calls, 2);
    ASSERT_NE(s.objects[5].shape.shape.mesh, nullptr);
    EXPECT_EQ(s.objects[5].shape.shape.mesh->vertices[2], Eigen::Vector3d(0, 0.04, 0.02));
}

TEST(SceneLoader, MeshImporterFailureIsAnErrorAtThePath) {
    hbf::scene::SceneLoadOptions options;
    options.meshImporter =
        [](const fs::path&) -> std::shared_ptr<const hbf::geometry::TriangleMesh> {
        throw std::runtime_error("binary STL truncated");
    };
    const SceneError e = loadError(kValid / "all_features.json", options);
    EXPECT_EQ(e.field(), "fixtures[2].shape.path");
    EXPECT_EQ(e.message(), "cannot read mesh: binary STL truncated");
    EXPECT_GT(e.line(), 0u);
}

TEST(SceneLoader, JointCountIsCheckedWhenTheRobotModelIsKnown) {
    hbf::scene::SceneLoadOptions options;
    options.robotJointCount = [](const hbf::scene::RobotSpec& r) -> std::optional<std::size_t> {
        return r.model == "gripper" ? std::optional<std::size_t>(3) : std::nullopt;
    };
    const SceneError e = loadError(kValid / "minimal.json", options);
    EXPECT_EQ(e.field(), "robot.initial");
    EXPECT_EQ(e.message(), "the gripper robot has 3 joints, got 4 values");
    EXPECT_EQ(e.line(), 3u);
}

TEST(SceneLoader, LoadsARobotFromTheScenesOwnUrdf) {
    hbf::scene::SceneLoadOptions options;
    options.robotJointCount = &hbf::scene::robotJointCount;
    const hbf::scene::Scene s = loadScene(kValid / "urdf_robot.json", options);
    EXPECT_TRUE(s.robot.model.empty());
    EXPECT_EQ(s.robot.urdf, "robots/disk.urdf");
    EXPECT_EQ(s.robot.urdfFile, (kValid / "robots" / "disk.urdf").lexically_normal());
    // The joint count comes from that file: 2 joints, so a 3-value configuration is refused.
    std::string text = readText(kValid / "urdf_robot.json");
    const std::string initial = "\"initial\": [0.2, -0.2]";
    text.replace(text.find(initial), initial.size(), "\"initial\": [0.2, -0.2, 0]");
    try {
        hbf::scene::parseScene(text, "three.json", kValid, options);
        FAIL() << "accepted 3 values for a 2-joint robot";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.field(), "robot.initial");
        EXPECT_EQ(e.message(), "'robots/disk.urdf' has 2 joints, got 3 values");
    }
}

TEST(SceneLoader, RefusesControlCharactersInFilePaths) {
    std::string text = readText(kValid / "minimal.json");
    const std::string box = "{\"type\": \"box\", \"size\": [0.05, 0.05, 0.05]}";
    text.replace(text.rfind(box), box.size(),
                 "{\"type\": \"mesh\", \"path\": \"\\u0000../../x.stl\"}");
    try {
        hbf::scene::parseScene(text, "nul.json", kValid);
        FAIL() << "accepted a NUL in a path";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.message(), "a file path must not contain control characters");
    }
}

// Damaged files (truncated anywhere, bytes flipped, tokens duplicated) give a SceneError and
// nothing else: no crash, no other exception type. A cheap, deterministic cousin of the fuzz
// target.
TEST(SceneLoader, DamagedFilesOnlyEverGiveASceneError) {
    const std::string original = readText(kValid / "all_features.json");
    hbf::Rng rng(2015);
    int errors = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text = original;
        switch (trial % 3) {
            case 0:
                text.resize(rng.below(text.size()));
                break;
            case 1:
                for (int k = 0; k < 3; ++k)
                    text[rng.below(text.size())] = static_cast<char>(rng.below(256));
                break;
            default: {
                const std::size_t at = rng.below(text.size());
                text.insert(at, text.substr(rng.below(text.size()), 1 + rng.below(12)));
            }
        }
        try {
            hbf::scene::parseScene(text, "damaged.json", kValid);
        } catch (const SceneError& e) {
            ++errors;
            EXPECT_FALSE(e.message().empty());
        } catch (const std::exception& e) {
            ADD_FAILURE() << "trial " << trial << ": " << e.what();
        }
    }
    EXPECT_GT(errors, 2500);
}

TEST(SceneLoader, DetectsTheKindOfAProblemFile) {
    using hbf::scene::SceneKind;
    EXPECT_EQ(hbf::scene::detectSceneKind(kValid / "minimal.json"), SceneKind::Tabletop);
    EXPECT_EQ(hbf::scene::detectSceneKind(kValid / "all_features.json"), SceneKind::Tabletop);
    EXPECT_EQ(hbf::scene::detectSceneKind(kInvalid / "blocksworld_kind.json"),
              SceneKind::Blocksworld);
    EXPECT_THROW(hbf::scene::detectSceneKind(kInvalid / "unknown_kind.json"), SceneError);
    EXPECT_THROW(hbf::scene::detectSceneKind(kInvalid / "malformed_json.json"), SceneError);
}

}  // namespace
