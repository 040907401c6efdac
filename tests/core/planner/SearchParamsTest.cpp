// The search's declared parameters (planner/model/SearchParams.h), how a run resolves them
// (defaults, the domain's preset, the caller's settings), and the catalogue the front ends use.
#include "MockDomains.h"
#include "planio/ParamCatalogue.h"
#include "planner/Planner.h"
#include "planner/model/PlannerOptions.h"
#include "planner/model/SearchParams.h"

#include <gtest/gtest.h>

using namespace hbf;
using namespace hbf::planner;

namespace {

TEST(SearchParams, EveryParameterIsDeclaredWithUnitRangeDefaultAndDescription) {
    const ParamSet p = searchParams();
    ASSERT_GE(p.specs().size(), 7u);
    for (const ParamSpec& s : p.specs()) {
        SCOPED_TRACE(s.name);
        EXPECT_EQ(s.name.rfind("search.", 0), 0u);
        EXPECT_FALSE(s.description.empty());
        EXPECT_LE(s.min, s.defaultValue);
        EXPECT_LE(s.defaultValue, s.max);
        if (s.type == ParamType::Boolean) {
            EXPECT_EQ(s.min, 0.0);
            EXPECT_EQ(s.max, 1.0);
        } else if (s.type == ParamType::Integer) {
            EXPECT_FALSE(s.unit.empty()) << "a count says what it counts";
            EXPECT_LT(s.min, s.max);
        }
    }
    // The defaults the search had as literals.
    const SearchParams d = SearchParams::read(p);
    EXPECT_EQ(d.samplerCallsPerExpansion, 1000);
    EXPECT_EQ(d.regrowthCallsPerExpansion, 3);
    EXPECT_EQ(d.regenerationPenalty, 1.0);
    EXPECT_TRUE(d.macroActions);
    EXPECT_FALSE(d.greedyGrowth);
    EXPECT_FALSE(listParams(p).empty());
}

TEST(SearchParams, SettingsAreCheckedAgainstTheDeclaration) {
    PlannerOptions o;
    EXPECT_FALSE(o.set("search.sampler_calls_per_expansion", "20"));
    const auto unknown = o.set("search.sampler_call_per_expansion", "20");
    ASSERT_TRUE(unknown);
    EXPECT_NE(unknown->find("did you mean 'search.sampler_calls_per_expansion'"), std::string::npos)
        << *unknown;
    EXPECT_TRUE(o.set("search.regeneration_penalty", -1.0));  // out of range
    EXPECT_TRUE(o.set("search.macro_actions", "maybe"));
    EXPECT_THROW(o.with("ik.restarts", 3), std::invalid_argument);  // not the search's
    EXPECT_EQ(o.settings().size(), 1u);                             // only the valid one was kept
    EXPECT_EQ(o.explicitValue("search.sampler_calls_per_expansion"), 20.0);
    EXPECT_FALSE(o.explicitValue("search.greedy_growth"));
}

TEST(SearchParams, ARunResolvesDefaultsThenThePresetThenTheSettings) {
    const OptionPreset preset{"greedy-domain",
                              {{"search.greedy_growth", "true"},
                               {"search.regrowth_calls_per_expansion", "5"},
                               {"domain.something", "1"}}};  // the domain's own: not the search's
    PlannerOptions o;
    ParamSet p = o.resolve(preset);
    EXPECT_TRUE(p.flag("search.greedy_growth"));
    EXPECT_EQ(p.integer("search.regrowth_calls_per_expansion"), 5);
    EXPECT_EQ(p.integer("search.sampler_calls_per_expansion"), 1000);
    o.with("search.greedy_growth", 0.0);  // the caller's word wins over the domain's
    p = o.resolve(preset);
    EXPECT_FALSE(p.flag("search.greedy_growth"));
    EXPECT_EQ(p.integer("search.regrowth_calls_per_expansion"), 5);
    const OptionPreset broken{"broken", {{"search.greedy_growth", "2"}}};
    try {
        o.resolve(broken);
        FAIL() << "a preset value outside the declaration must be refused";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("preset 'broken'"), std::string::npos) << e.what();
    }
}

TEST(SearchParams, SettingTheBudgetChangesTheSearch) {
    // A goal region the sampler never hits: every expansion spends its whole budget.
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        std::int64_t calls[2] = {0, 0};
        for (int i = 0; i < 2; ++i) {
            auto problem = hbf::planner::testing::regionProblem(11.0, 12.0);
            PlannerOptions o;
            o.seed = seed;
            o.with("search.sampler_calls_per_expansion", i == 0 ? 2 : 6);
            Control control;
            control.setIterationLimit(3);
            const Result r = Planner(o).solve(*problem, control);
            EXPECT_FALSE(r.solved());
            calls[i] = r.stats.samplerCalls;
        }
        // The same expansions, each with three times the calls.
        EXPECT_GT(calls[0], 0) << "seed " << seed;
        EXPECT_EQ(calls[1], 3 * calls[0]) << "seed " << seed;
    }
}

TEST(SearchParams, TheProblemsPresetAppliesUnlessTheCallerSetsTheParameter) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const auto run = [seed](const OptionPreset& preset, std::optional<double> greedy) {
            auto problem = hbf::planner::testing::keyDoorProblem();
            problem->setPreset(preset);
            PlannerOptions o;
            o.seed = seed;
            if (greedy) o.with("search.greedy_growth", *greedy);
            Control control;
            const Result r = Planner(o).solve(*problem, control);
            EXPECT_TRUE(r.solved());
            return r.stats.graphActions;
        };
        const OptionPreset greedyPreset{"greedy", {{"search.greedy_growth", "true"}}};
        const auto full = run({}, std::nullopt);
        const auto greedy = run({}, 1.0);
        EXPECT_EQ(run(greedyPreset, std::nullopt), greedy);
        EXPECT_EQ(run(greedyPreset, 0.0), full);
    }
}

TEST(ParamCatalogue, ListsEverySearchParameterAndAPresetPerSceneKind) {
    ParamSet all = planio::allParams();
    const ParamSet search = searchParams();
    for (const ParamSpec& s : search.specs()) EXPECT_TRUE(all.find(s.name)) << s.name;
    for (scene::SceneKind kind : {scene::SceneKind::Tabletop, scene::SceneKind::Blocksworld}) {
        const OptionPreset& p = planio::presetFor(kind);
        EXPECT_EQ(p.name, scene::toString(kind));
        ParamSet fresh = planio::allParams();
        EXPECT_FALSE(planio::applyPreset(fresh, p.name)) << p.name;
    }
    EXPECT_FALSE(planio::applyPreset(all, "tabletop"));
    EXPECT_TRUE(all.flag("search.greedy_growth"));
    const auto error = planio::applyPreset(all, "kitchen");
    ASSERT_TRUE(error);
    EXPECT_EQ(*error, "unknown preset 'kitchen' (known: blocksworld, tabletop)");
}

}  // namespace
