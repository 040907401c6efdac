#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace hbf::scene;

const fs::path kValid = fs::path(HBF_TEST_DATA_DIR) / "scenes" / "valid";

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

class TempDir {
  public:
    TempDir() {
        path_ = fs::temp_directory_path() / ("hbf-writer-test-" + std::to_string(::getpid()) + "-" +
                                             std::to_string(counter_++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }
    // Files other than `keep` (leftover temporaries).
    std::size_t countFiles() const {
        return static_cast<std::size_t>(
            std::distance(fs::directory_iterator(path_), fs::directory_iterator()));
    }

  private:
    static inline int counter_ = 0;
    fs::path path_;
};

// A scene built in code with awkward numbers: every double must come back bit for bit.
Scene awkwardScene() {
    Scene s;
    s.name = "awkward \"numbers\"\n";
    s.robot.model = "panda";
    s.robot.base = ScenePose::fromRpy({-0.0, 1.0 / 3.0, 0.74}, {0, 0, 3.141592653589793});
    s.robot.initial = {0.1,
                       -0.7853981633974483,
                       1e-17,
                       -2.356194490192345,
                       0,
                       1.5707963267948966,
                       0.7853981633974483};
    s.robot.home = s.robot.initial;
    Fixture table;
    table.id = "table";
    table.role = FixtureRole::Table;
    table.shape.shape = hbf::geometry::Shape::box(1.2, 0.8, 0.74);
    table.pose = ScenePose::fromRpy({0.6, 0, 0.37});
    table.color = {0.1, 0.2, 0.30000000000000004, 1};
    s.fixtures.push_back(table);
    Region r;
    r.id = "r1";
    r.fixture = "table";
    r.min = {0.3, -0.1, 0};
    r.max = {0.5, 0.1, 0};
    s.regions.push_back(r);
    MovableObject a;
    a.id = "A";
    a.shape.shape = hbf::geometry::Shape::cylinder(0.025, 0.1);
    a.pose =
        ScenePose::fromQuaternion({0.5, 0.1, 0.79}, {0.9238795325112867, 0, 0, 0.3826834323650898});
    a.cleaned = true;
    s.objects.push_back(a);
    s.goal.push_back(GoalConstraint::inRegion("A", "r1"));
    s.goal.push_back(GoalConstraint::robotAtHome());
    s.planner.seed = 12345678901234567890ull;
    s.planner.setParam("manip.motion.resolution", 0.005);
    s.planner.setParam("search.greedy_growth", 1.0, true);
    return s;
}

TEST(SceneWriter, LoadOfSaveIsTheSameScene) {
    const Scene s = awkwardScene();
    const std::string text = serializeScene(s);
    const Scene back = parseScene(text, "memory.json", ".");
    EXPECT_TRUE(back == s) << text;
    EXPECT_EQ(serializeScene(back), text);
}

TEST(SceneWriter, EveryFieldSurvivesARoundTrip) {
    const Scene s = loadScene(kValid / "all_features.json");
    const std::string text = serializeScene(s);
    const Scene back = parseScene(text, "memory.json", kValid);
    EXPECT_TRUE(back == s) << text;
}

TEST(SceneWriter, SaveOfLoadIsByteIdenticalForSavedFiles) {
    TempDir dir;
    fs::create_directories(dir.path() / "meshes");
    fs::copy_file(kValid / "meshes" / "cube.stl", dir.path() / "meshes" / "cube.stl");
    const fs::path file = dir.path() / "scene.json";
    Scene s = loadScene(kValid / "all_features.json");
    s.baseDir = dir.path();  // as if copied there with its meshes
    saveScene(s, file);
    const std::string first = readText(file);
    saveScene(loadScene(file), file);
    EXPECT_EQ(readText(file), first);
    EXPECT_EQ(serializeScene(loadScene(file)), first);
}

TEST(SceneWriter, CanonicalFormIsStable) {
    // Fixed layout: the beginning of a saved file, as documented in docs/scene-format.md.
    const std::string text = serializeScene(loadScene(kValid / "minimal.json"));
    const std::string head =
        "{\n"
        "  \"version\": 1,\n"
        "  \"kind\": \"tabletop\",\n"
        "  \"units\": {\"length\": \"m\", \"angle\": \"rad\"},\n"
        "  \"robot\": {\n"
        "    \"model\": \"gripper\",\n"
        "    \"base\": {\"xyz\": [0, 0, 0]},\n"
        "    \"initial\": [0, 0, 0.5, 0]\n"
        "  },\n"
        "  \"fixtures\": [\n"
        "    {\n"
        "      \"id\": \"table\",\n"
        "      \"role\": \"obstacle\",\n"
        "      \"shape\": {\"type\": \"box\", \"size\": [1, 1, 0.05]},\n"
        "      \"pose\": {\"xyz\": [0, 0, -0.025]},\n"
        "      \"color\": [0.6, 0.6, 0.6, 1]\n"
        "    }\n"
        "  ],\n";
    EXPECT_EQ(text.substr(0, head.size()), head);
}

TEST(SceneWriter, SaveReplacesTheFileAndLeavesNoTemporary) {
    TempDir dir;
    const fs::path file = dir.path() / "scene.json";
    writeText(file, "old bytes");
    saveScene(awkwardScene(), file);
    EXPECT_EQ(readText(file), serializeScene(awkwardScene()));
    EXPECT_EQ(dir.countFiles(), 1u);
}

TEST(SceneWriter, SaveIntoAMissingFolderFailsClearly) {
    TempDir dir;
    const fs::path file = dir.path() / "no" / "such" / "scene.json";
    try {
        saveScene(awkwardScene(), file);
        FAIL() << "saved into a missing folder";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_NE(e.message().find("does not exist"), std::string::npos) << e.what();
    }
}

TEST(SceneWriter, SaveOntoAFolderFailsAndLeavesItIntact) {
    TempDir dir;
    const fs::path target = dir.path() / "scene.json";
    fs::create_directories(target);
    writeText(target / "inside.txt", "keep me");
    try {
        saveScene(awkwardScene(), target);
        FAIL() << "saved over a folder";
    } catch (const SceneError& e) {
        EXPECT_NE(e.message().find("a folder has that name"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readText(target / "inside.txt"), "keep me");
    EXPECT_EQ(dir.countFiles(), 1u);
}

TEST(SceneWriter, SaveBelowAFileFailsClearly) {
    TempDir dir;
    writeText(dir.path() / "plain", "x");
    try {
        saveScene(awkwardScene(), dir.path() / "plain" / "scene.json");
        FAIL() << "saved below a file";
    } catch (const SceneError& e) {
        EXPECT_NE(e.message().find("is not a folder"), std::string::npos) << e.what();
    }
}

// A full disk, simulated with a file-size limit (the tests run as root, who ignores permissions
// but not RLIMIT_FSIZE): the write fails, the original stays, the temporary is removed.
TEST(SceneWriter, AFailedWriteLeavesTheOriginalIntact) {
    TempDir dir;
    const fs::path file = dir.path() / "scene.json";
    const std::string original = serializeScene(loadScene(kValid / "minimal.json"));
    writeText(file, original);

    struct rlimit old {};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 64;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        saveScene(awkwardScene(), file);
    } catch (const SceneError& e) {
        message = e.message();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previousHandler);

    EXPECT_NE(message.find("write failed"), std::string::npos) << message;
    EXPECT_NE(message.find("the original is unchanged"), std::string::npos) << message;
    EXPECT_EQ(readText(file), original);
    EXPECT_EQ(dir.countFiles(), 1u);
}

TEST(SceneWriter, SaveAsToAnotherFolderRewritesRelativeMeshPaths) {
    // dir/project/scene/all_features.json with its meshes/ beside it.
    TempDir dir;
    const fs::path project = dir.path() / "project";
    fs::create_directories(project / "scene" / "meshes");
    fs::create_directories(dir.path() / "elsewhere");
    fs::copy_file(kValid / "all_features.json", project / "scene" / "all_features.json");
    fs::copy_file(kValid / "meshes" / "cube.stl", project / "scene" / "meshes" / "cube.stl");
    const Scene s = loadScene(project / "scene" / "all_features.json");
    // Saved one folder up: "meshes/cube.stl" becomes "scene/meshes/cube.stl", and loads again.
    saveScene(s, project / "moved.json");
    EXPECT_NE(readText(project / "moved.json").find("\"path\": \"scene/meshes/cube.stl\""),
              std::string::npos);
    const Scene moved = loadScene(project / "moved.json");
    EXPECT_EQ(moved.fixtures[2].shape.meshFile, s.fixtures[2].shape.meshFile);
    EXPECT_EQ(moved.objects[5].shape.meshFile, s.objects[5].shape.meshFile);
    // Into a folder from which the mesh would lie outside: refused, nothing written.
    try {
        saveScene(s, dir.path() / "elsewhere" / "s.json");
        FAIL() << "saved a scene whose mesh lies outside its folder";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.field(), "fixtures[2].shape.path");
        EXPECT_NE(e.message().find("copy it there first"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir.path() / "elsewhere" / "s.json"));
}

}  // namespace
