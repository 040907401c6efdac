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
    EXPECT_NE(e.find("JSON syntax error"), std::string::npos) << e;
    EXPECT_EQ(line, 4);
}

TEST(BlocksWorldLoader, ContentErrorsNameTheField) {
    EXPECT_NE(loadError("bad-block-name.json")
                  .find("field 'initial[1][1]': a block name must be a string"),
              std::string::npos);
    EXPECT_NE(
        loadError("duplicate-block.json").find("field 'initial[1][0]': block 'a' appears twice"),
        std::string::npos);
    EXPECT_NE(loadError("unknown-goal-block.json")
                  .find("field 'goal[0][1]': block 'z' is not in 'initial'"),
              std::string::npos);
    EXPECT_NE(loadError("missing-goal.json").find("field 'goal': missing"), std::string::npos);
    EXPECT_NE(loadError("unknown-field.json").find("field 'goals': unknown field"),
              std::string::npos);
    EXPECT_NE(loadError("unknown-kind.json").find("field 'kind'"), std::string::npos);
    EXPECT_NE(loadError("empty.json").find("empty.json:1:1: JSON syntax error"), std::string::npos);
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
