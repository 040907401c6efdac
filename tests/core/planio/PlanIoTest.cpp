// Plan file format v1 (docs/plan-format.md): canonical round trip, strict reader errors with line
// and field, scene hash, and export -> file -> replay -> independent validation.
#include "io/FileIo.h"
#include "manipulation/ManipulationPlanValidator.h"
#include "planio/PlanCheck.h"
#include "planio/PlanExport.h"
#include "planio/PlanFileError.h"
#include "planio/PlanReader.h"
#include "planio/PlanReplay.h"
#include "planio/PlanWriter.h"
#include "planio/ProblemFile.h"
#include "planio/SceneHash.h"
#include "planner/model/PlanValidator.h"
#include "planner/Planner.h"

#include "SolvedPlan.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using namespace hbf;
using namespace hbf::planio;

namespace {

const std::string kSource = HBF_SOURCE_DIR;

// A tabletop plan with one action of several kinds and every optional member set.
PlanFile sampleTabletopPlan() {
    PlanFile p;
    p.scenePath = "scenes/examples/push_cabinet.json";
    p.sceneKind = "tabletop";
    p.sceneName = "Push A into the yellow cabinet";
    p.sceneHash = "fnv1a64:0123456789abcdef";
    p.settings.heuristic = "ff";
    p.settings.search = "hill";
    p.settings.seed = 18446744073709551615ull;  // the largest seed survives the trip
    p.settings.timeoutS = 2.5;
    p.settings.maxIterations = 100;
    p.settings.greedyGrowth = true;
    p.settings.params = {{"search.greedy_growth", 1.0}, {"manip.ik.restarts", 7.0}};
    p.status = "solved";
    p.cost = 3;
    p.statistics = {{"visited", 4}, {"expanded", 3}, {"motion_planning_s", 0.1 + 0.2}};

    PlanAction move;
    move.name = "move(q0, q1)";
    move.actionTemplate = "Move";
    move.args = {0, 1};
    move.motion = PlanMotion{};
    move.motion->kind = "move";
    move.motion->path = {{-0.6, 0.3}, {-0.1, 1.0 / 3.0}};

    PlanAction push;
    push.name = "push(A)";
    push.actionTemplate = "Push";
    push.args = {2};
    push.cost = 1.5;
    push.motion = PlanMotion{};
    push.motion->kind = "push";
    push.motion->object = "A";
    push.motion->objectBefore = PlanPose{{0.1, 0.0, 0.79}, {1, 0, 0, 0}};
    push.motion->objectAfter =
        PlanPose{{0.45, 0.0, 0.79}, {0.7071067811865476, 0, 0, 0.7071067811865476}};
    push.motion->path = {{0.0, 0.0}, {0.35, 0.0}};
    push.motion->objectPath = {*push.motion->objectBefore, *push.motion->objectAfter};

    PlanAction pick;
    pick.name = "pick(B)";
    pick.actionTemplate = "Pick";
    pick.args = {1, -3};
    pick.motion = PlanMotion{};
    pick.motion->kind = "pick";
    pick.motion->object = "B";
    pick.motion->held = PlanGrasp{"B", PlanPose{{0, 0, 0.1}, {0, 1, 0, 0}}};
    pick.motion->objectBefore = PlanPose{{0.2, -0.2, 0.79}, {1, 0, 0, 0}};
    pick.motion->path = {{0.2, -0.2, 0.9, 0.0}};

    PlanAction clean;
    clean.name = "clean(B)";
    clean.actionTemplate = "Clean";
    clean.motion = PlanMotion{};
    clean.motion->kind = "clean";
    clean.motion->object = "B";
    clean.motion->region = "sink";

    p.actions = {move, push, pick, clean};
    return p;
}

// The 1-based line of the first occurrence of `needle` in `text` (0 when absent).
std::uint32_t lineOf(const std::string& text, const std::string& needle) {
    const auto at = text.find(needle);
    if (at == std::string::npos) return 0;
    std::uint32_t line = 1;
    for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
    return line;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the plan text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

std::string tempPath(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "hbf_planio_test";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

}  // namespace

// --- round trip ----------------------------------------------------------------------------

TEST(PlanFormat, WriteParseWriteIsByteForByte) {
    const PlanFile p = sampleTabletopPlan();
    const std::string text = writePlan(p);
    const PlanFile back = parsePlan(text, "mem.json");
    EXPECT_EQ(back, p);
    EXPECT_EQ(writePlan(back), text);
    // The canonical text starts with the format and version, in that order.
    EXPECT_EQ(text.rfind("{\n  \"format\": \"hbf-plan\",\n  \"version\": 1,", 0), 0u) << text;
}

TEST(PlanFormat, SaveAndLoadRoundTripThroughAFile) {
    const PlanFile p = sampleTabletopPlan();
    const std::string path = tempPath("roundtrip.json");
    savePlan(path, p);
    const std::string bytes = io::readFileLimited(path, PlanLimits::kMaxFileBytes);
    EXPECT_EQ(bytes, writePlan(p));
    EXPECT_EQ(loadPlan(path), p);
}

TEST(PlanFormat, OptionalMembersAreLeftOutWhenUnset) {
    PlanFile p = sampleTabletopPlan();
    p.settings.timeoutS.reset();
    p.settings.maxIterations.reset();
    p.settings.greedyGrowth.reset();
    p.settings.params.clear();
    const std::string text = writePlan(p);
    EXPECT_EQ(text.find("timeout_s"), std::string::npos);
    EXPECT_EQ(text.find("greedy_growth"), std::string::npos);
    EXPECT_EQ(parsePlan(text, "mem.json"), p);
}

// --- reader errors: each names the line and the field --------------------------------------

struct ReaderCase {
    const char* name;
    const char* from;     // text of the canonical plan to replace ...
    const char* to;       // ... with this
    const char* field;    // the field the error must name
    const char* message;  // a part of the message
};

TEST(PlanFormat, EveryReaderErrorNamesLineAndField) {
    const std::string good = writePlan(sampleTabletopPlan());
    const ReaderCase cases[] = {
        {"wrong format", "\"hbf-plan\"", "\"hbf-scene\"", "format", "not a plan file"},
        {"wrong version", "\"version\": 1", "\"version\": 2", "version",
         "unsupported plan format version 2"},
        {"unknown top key", "\"status\":", "\"stauts\": \"solved\", \"status\":", "stauts",
         "did you mean 'status'"},
        {"unknown kind", "\"kind\": \"tabletop\"", "\"kind\": \"warehouse\"", "scene.kind",
         "unknown value 'warehouse'"},
        {"bad hash", "\"fnv1a64:0123456789abcdef\"", "\"fnv1a64:xyz\"", "scene.hash",
         "is not a scene hash"},
        {"unknown heuristic", "\"heuristic\": \"ff\"", "\"heuristic\": \"fast\"",
         "planner.heuristic", "unknown value 'fast'"},
        {"negative seed", "\"seed\": 18446744073709551615", "\"seed\": -1", "planner.seed",
         "must not be negative"},
        {"zero timeout", "\"timeout_s\": 2.5", "\"timeout_s\": 0", "planner.timeout_s",
         "must be positive"},
        {"greedy not bool", "\"greedy_growth\": true", "\"greedy_growth\": 1",
         "planner.greedy_growth", "true or false"},
        {"unknown parameter", "\"manip.ik.restarts\"", "\"manip.ik.restart\"",
         "planner.params.manip.ik.restart", "did you mean 'manip.ik.restarts'"},
        {"parameter out of range", "\"manip.ik.restarts\": 7", "\"manip.ik.restarts\": 0",
         "planner.params.manip.ik.restarts", "must be an integer in [1, 1000]"},
        {"unknown status", "\"status\": \"solved\"", "\"status\": \"done\"", "status",
         "unknown value 'done'"},
        {"length disagrees", "\"length\": 4", "\"length\": 5", "length", "says 5 actions"},
        {"negative cost", "\"cost\": 1.5", "\"cost\": -1.5", "actions[1].cost",
         "must not be negative"},
        {"fractional arg", "\"args\": [1, -3]", "\"args\": [1, 2.5]", "actions[2].args[1]",
         "whole number"},
        {"unknown motion kind", "\"kind\": \"push\"", "\"kind\": \"shove\"",
         "actions[1].motion.kind", "unknown value 'shove'"},
        {"member of another kind", "\"kind\": \"move\",", "\"kind\": \"move\", \"object\": \"A\",",
         "actions[0].motion.object", "does not belong to a move action"},
        {"zero quaternion", "\"quat\": [0, 1, 0, 0]", "\"quat\": [0, 0, 0, 0]",
         "actions[2].motion.held.grasp.quat", "zero quaternion"},
        {"short xyz", "\"xyz\": [0, 0, 0.1]", "\"xyz\": [0, 0]", "actions[2].motion.held.grasp.xyz",
         "must have 3 numbers"},
        {"ragged path", "[-0.1, 0.3333333333333333]", "[-0.1]", "actions[0].motion.path[1]",
         "as many joint values"},
        {"NaN", "\"cost\": 1.5", "\"cost\": NaN", "actions[1].cost", "NaN"},
        {"syntax error", "\"status\": \"solved\",", "\"status\": \"solved\"", "", "expected ','"},
    };
    for (const ReaderCase& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string text = replaced(good, c.from, c.to);
        const std::uint32_t expectedLine = lineOf(text, c.to);
        try {
            parsePlan(text, "plan.json");
            ADD_FAILURE() << "no error for: " << c.name;
        } catch (const PlanFileError& e) {
            EXPECT_EQ(e.file(), "plan.json");
            EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
            if (std::string(c.name) != "syntax error") {
                EXPECT_EQ(e.field(), c.field) << e.what();
                EXPECT_EQ(e.line(), expectedLine) << e.what();
            } else {
                EXPECT_GT(e.line(), 0u) << e.what();
            }
            EXPECT_GT(e.column(), 0u) << e.what();
            // what() is "file:line:column: ..."
            EXPECT_EQ(std::string(e.what()).rfind("plan.json:" + std::to_string(e.line()) + ":", 0),
                      0u)
                << e.what();
        }
    }
}

TEST(PlanFormat, MissingRequiredFieldNamesTheObject) {
    const std::string good = writePlan(sampleTabletopPlan());
    // Drop a pick's grasp: the motion object is named, at its own line.
    PlanFile p = sampleTabletopPlan();
    p.actions[2].motion->held.reset();
    const std::string text = writePlan(p);
    try {
        parsePlan(text, "plan.json");
        FAIL() << "a pick without 'held' was accepted";
    } catch (const PlanFileError& e) {
        EXPECT_EQ(e.field(), "actions[2].motion");
        EXPECT_NE(std::string(e.what()).find("missing required field 'held'"), std::string::npos)
            << e.what();
        EXPECT_GT(e.line(), lineOf(text, "\"pick(B)\"") - 2);
    }
}

TEST(PlanFormat, MissingFileIsOneErrorNamingIt) {
    try {
        loadPlan("no-such-plan.json");
        FAIL();
    } catch (const PlanFileError& e) {
        EXPECT_EQ(e.file(), "no-such-plan.json");
        EXPECT_EQ(e.line(), 0u);
        EXPECT_EQ(std::string(e.what()).rfind("no-such-plan.json: ", 0), 0u) << e.what();
    }
}

// --- scene hash ----------------------------------------------------------------------------

TEST(SceneHash, Fnv1a64KnownValues) {
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
    EXPECT_EQ(sceneHash("a"), "fnv1a64:af63dc4c8601ec8c");
    EXPECT_EQ(sceneHash(""), "fnv1a64:cbf29ce484222325");
}

TEST(SceneHash, FileHashIsTheHashOfItsBytesAndSeesOneByte) {
    const std::string scene = kSource + "/scenes/examples/push_cabinet.json";
    std::string bytes = io::readFileLimited(scene, 1u << 24);
    EXPECT_EQ(sceneFileHash(scene), sceneHash(bytes));
    bytes.back() = bytes.back() == ' ' ? '\t' : ' ';
    EXPECT_NE(sceneHash(bytes), sceneFileHash(scene));
}

// --- export, replay, independent validation ------------------------------------------------

namespace {

using Solved = test::SolvedPlan;

// The seeds the export tests plan on (docs/decisions/0060-test-seeds.md): each must solve.
constexpr std::uint64_t kSeeds[] = {1, 2, 3};

Solved solve(const std::string& relative, std::uint64_t seed = 1) {
    return test::solvePlan(relative, seed);
}

}  // namespace

TEST(PlanExport, SolvedPushCabinetSurvivesTheFileAndValidatesIndependently) {
    for (std::uint64_t seed : kSeeds) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        Solved s = solve("scenes/examples/push_cabinet.json", seed);
        ASSERT_EQ(s.plan.status, "solved");
        ASSERT_FALSE(s.plan.actions.empty());
        for (const PlanAction& a : s.plan.actions) ASSERT_TRUE(a.motion) << a.name;
        const std::string text = writePlan(s.plan);
        const PlanFile back = parsePlan(text, "push.json");
        EXPECT_EQ(back, s.plan);
        EXPECT_EQ(writePlan(back), text);

        const std::vector<planner::Action> actions =
            replayTabletop(back, *s.scene.world(), "push.json");
        ASSERT_EQ(actions.size(), s.plan.actions.size());
        const planner::ValidationReport v =
            manipulation::ManipulationPlanValidator(*s.scene.world()).validate(actions);
        EXPECT_TRUE(v.valid) << v.message;

        const PlanCheckResult c = checkPlan(s.scene, back, "push.json");
        EXPECT_EQ(c.status, PlanCheckStatus::Valid) << c.message;
    }
}

TEST(PlanExport, TamperedPushCabinetPlanFailsAtTheStep) {
    for (std::uint64_t seed : kSeeds) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        Solved s = solve("scenes/examples/push_cabinet.json", seed);
        ASSERT_GE(s.plan.actions.size(), 2u);

        // Without its first action the second does not start where the robot is.
        PlanFile dropped = parsePlan(writePlan(s.plan), "t.json");
        dropped.actions.erase(dropped.actions.begin());
        const PlanCheckResult c1 = checkPlan(s.scene, dropped, "t.json");
        EXPECT_EQ(c1.status, PlanCheckStatus::Invalid);
        EXPECT_EQ(c1.failedStep, 0) << c1.message;
        EXPECT_NE(c1.message.find("step 1"), std::string::npos) << c1.message;

        // An object that the scene does not have.
        PlanFile unknown = s.plan;
        std::size_t withObject = 0;
        while (withObject < unknown.actions.size() &&
               unknown.actions[withObject].motion->object.empty())
            ++withObject;
        ASSERT_LT(withObject, unknown.actions.size());
        unknown.actions[withObject].motion->object = "Z";
        const PlanCheckResult c2 = checkPlan(s.scene, unknown, "t.json");
        EXPECT_EQ(c2.status, PlanCheckStatus::Invalid);
        EXPECT_EQ(c2.failedStep, static_cast<int>(withObject));
        EXPECT_NE(c2.message.find("unknown object 'Z'"), std::string::npos) << c2.message;

        // A waypoint moved into the cabinet's back wall (x = 0.61).
        PlanFile moved = s.plan;
        std::size_t move = 0;
        while (move < moved.actions.size() && moved.actions[move].motion->kind != "move") ++move;
        ASSERT_LT(move, moved.actions.size());
        auto& path = moved.actions[move].motion->path;
        ASSERT_FALSE(path.empty());
        path.insert(path.end() - 1, std::vector<double>{0.61, 0.0});
        const PlanCheckResult c3 = checkPlan(s.scene, moved, "t.json");
        EXPECT_EQ(c3.status, PlanCheckStatus::Invalid) << c3.message;
        EXPECT_EQ(c3.failedStep, static_cast<int>(move)) << c3.message;

        // Another scene's hash.
        PlanFile other = s.plan;
        other.sceneHash = "fnv1a64:0000000000000000";
        const PlanCheckResult c4 = checkPlan(s.scene, other, "t.json");
        EXPECT_EQ(c4.status, PlanCheckStatus::SceneMismatch);
        EXPECT_NE(c4.message.find("scene.hash"), std::string::npos) << c4.message;
    }
}

TEST(PlanExport, BlocksworldPlanReplaysThroughTheDomainAndValidates) {
    Solved s = solve("scenes/blocksworld/sussman.json");
    ASSERT_FALSE(s.plan.actions.empty());
    for (const PlanAction& a : s.plan.actions) EXPECT_FALSE(a.effects.empty()) << a.name;
    const std::string path = tempPath("sussman-plan.json");
    savePlan(path, s.plan);
    const PlanCheckResult ok = checkPlanFile(s.scene, path);
    EXPECT_EQ(ok.status, PlanCheckStatus::Valid) << ok.message;
    EXPECT_EQ(ok.length, s.plan.actions.size());

    // Two steps swapped: the first that cannot run is named.
    PlanFile swapped = s.plan;
    std::swap(swapped.actions[0], swapped.actions[1]);
    savePlan(path, swapped);
    const PlanCheckResult bad = checkPlanFile(s.scene, path);
    EXPECT_EQ(bad.status, PlanCheckStatus::Invalid);
    EXPECT_GE(bad.failedStep, 0);
    EXPECT_LE(bad.failedStep, 1) << bad.message;
    EXPECT_NE(bad.message.find(path + ":"), std::string::npos) << bad.message;

    // A broken file is a bad plan file, not an invalid plan.
    io::writeFileAtomically(path, "{\"format\": \"hbf-plan\", \"version\": 1}");
    const PlanCheckResult broken = checkPlanFile(s.scene, path);
    EXPECT_EQ(broken.status, PlanCheckStatus::BadPlanFile);
    EXPECT_NE(broken.message.find("missing required field 'scene'"), std::string::npos)
        << broken.message;
}
