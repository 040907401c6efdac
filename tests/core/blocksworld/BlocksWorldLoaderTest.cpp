#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"

#include <gtest/gtest.h>

#include <string>

using namespace hbf::blocksworld;

namespace {

const std::string kData = std::string(HBF_TEST_DATA_DIR) + "/blocksworld/";

// The message of the ProblemFileError that loading `file` throws ("" when it loads).
std::string loadError(const std::string& file, int* line = nullptr) {
    try {
        BlocksWorldDomain domain(BlocksWorldLoader::loadFile(kData + file));
        (void)domain;
    } catch (const ProblemFileError& e) {
        if (line) *line = e.line();
        return e.what();
    }
    return {};
}

}  // namespace

TEST(BlocksWorldLoader, ReadsStacksBottomToTop) {
    const BlocksWorldSpec spec = BlocksWorldLoader::parse(
        R"({"kind": "blocksworld", "initial": [["a","b","c"],["d"]], "goal": [["c","b"]]})",
        "inline.json");
    EXPECT_EQ(spec.name, "inline");
    ASSERT_EQ(spec.initial.size(), 2u);
    EXPECT_EQ(spec.initial[0], (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(spec.goal[0], (std::vector<std::string>{"c", "b"}));
    auto problem = BlocksWorldDomain(spec).makeProblem();
    EXPECT_EQ(problem->numVariables(), 4 + 4 + 1);
    EXPECT_EQ(problem->goal().size(), 2u);
    EXPECT_FALSE(problem->isGoal(problem->initialState()));
}

TEST(BlocksWorldLoader, SyntaxErrorNamesFileLineAndColumn) {
    int line = 0;
    const std::string e = loadError("syntax-error.json", &line);
    EXPECT_NE(e.find("syntax-error.json:4:"), std::string::npos) << e;
    EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
    EXPECT_EQ(line, 4);
}

TEST(BlocksWorldLoader, ContentErrorNamesFileLineColumnAndField) {
    int line = 0;
    const std::string e = loadError("misplaced-number.json", &line);
    EXPECT_NE(e.find("misplaced-number.json:5:11: initial[1][1]: a block name must be a string, "
                     "not a number"),
              std::string::npos)
        << e;
    EXPECT_EQ(line, 5);
}

TEST(BlocksWorldLoader, ContentErrorsNameTheField) {
    const auto expectError = [](const std::string& file, const std::string& text) {
        const std::string e = loadError(file);
        // file:line:column: field: message
        EXPECT_EQ(e.rfind(kData + file + ":1:", 0), 0u) << e;
        EXPECT_NE(e.find(text), std::string::npos) << e;
    };
    expectError("bad-block-name.json", "initial[1][1]: a block name must be a string");
    expectError("duplicate-block.json", "initial[1][0]: block 'a' appears twice");
    expectError("unknown-goal-block.json", "goal[0][1]: block 'z' is not in 'initial'");
    expectError("missing-goal.json", "goal: missing");
    expectError("unknown-field.json", "goals: unknown field");
    expectError("unknown-kind.json", "kind: must be \"blocksworld\", not \"warehouse\"");
    expectError("empty.json", "malformed JSON");
    EXPECT_NE(loadError("no-such-file.json").find("no-such-file.json: no such file"),
              std::string::npos);
}

TEST(BlocksWorldLoader, BadInputNeverCrashes) {
    const char* inputs[] = {
        "",
        "null",
        "[]",
        "42",
        "{}",
        R"({"kind": 3})",
        R"({"kind": "blocksworld"})",
        R"({"kind": "blocksworld", "initial": {}, "goal": []})",
        R"({"kind": "blocksworld", "initial": [[]], "goal": []})",
        R"({"kind": "blocksworld", "initial": [["table"]], "goal": []})",
        R"({"kind": "blocksworld", "initial": [["a"]], "goal": [[]]})",
        R"({"kind": "blocksworld", "initial": [["a"]], "goal": [["a", "a"]]})",
        R"({"kind": "blocksworld", "initial": [["a", ""]], "goal": []})",
        R"({"kind": "blocksworld", "name": 5, "initial": [["a"]], "goal": []})",
        "{\"kind\": \"blocksworld\", \"initial\": [[\"a\"]], \"goal\": [[\"a\"]]",
        "\xff\xfe",
    };
    for (const char* text : inputs) {
        EXPECT_THROW(BlocksWorldDomain(BlocksWorldLoader::parse(text, "input.json")),
                     ProblemFileError)
            << text;
    }
}

TEST(BlocksWorldLoader, ExampleScenesLoad) {
    for (const char* f :
         {"example.json", "sussman.json", "restack-10-5.json", "restack-40-20.json"}) {
        const std::string path = std::string(HBF_SOURCE_DIR) + "/scenes/blocksworld/" + f;
        EXPECT_NO_THROW(BlocksWorldDomain(BlocksWorldLoader::loadFile(path)).makeProblem()) << path;
    }
}

TEST(BlocksWorldDomain, RejectsInconsistentSpecs) {
    BlocksWorldSpec spec;
    spec.initial = {{"a", "b"}, {"b"}};
    EXPECT_THROW(BlocksWorldDomain{spec}, std::invalid_argument);
    spec.initial = {{"a", "b"}};
    spec.goal = {{"c"}};
    EXPECT_THROW(BlocksWorldDomain{spec}, std::invalid_argument);
    EXPECT_THROW(restackSpec(3, 4), std::invalid_argument);
}
