#include "PlanHelpers.h"

#include <map>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

std::map<std::string, double> asMap(const std::vector<std::pair<std::string, double>>& stats) {
    return {stats.begin(), stats.end()};
}

}  // namespace

TEST(DomainStatistics, SolvedPushCabinetReportsItsWork) {
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/examples/push_cabinet.json"));
    planner::PlannerOptions options;
    options.seed = 1;
    planner::Control control;
    control.setTimeLimit(10.0);
    const planner::Result r = planner::Planner(options).solve(*tp.problem, control);
    ASSERT_TRUE(r.solved()) << r.message;

    // Through the base class: what `hbf bench` sees.
    const planner::Problem& base = *tp.problem;
    const auto stats = base.domainStatistics();
    std::vector<std::string> names;
    for (const auto& [name, value] : stats) names.push_back(name);
    EXPECT_EQ(names, (std::vector<std::string>{"collision_checks", "motion_planning_s", "ik_calls",
                                               "motion_queries", "rrt_queries"}));
    const auto m = asMap(stats);
    EXPECT_GT(m.at("collision_checks"), 0.0);
    EXPECT_GT(m.at("ik_calls"), 0.0);
    EXPECT_GT(m.at("motion_queries"), 0.0);
    EXPECT_GE(m.at("motion_planning_s"), 0.0);
    EXPECT_LE(m.at("rrt_queries"), m.at("motion_queries"));
    for (const auto& [name, value] : stats) std::cout << name << " = " << value << "\n";

    // The independent validator works on the same world: its checks are counted too.
    const double before = m.at("collision_checks");
    EXPECT_TRUE(ManipulationPlanValidator(tp.domain->world()).validate(r.plan).valid);
    EXPECT_GT(asMap(base.domainStatistics()).at("collision_checks"), before);
}

TEST(DomainStatistics, APlainProblemReportsNone) {
    planner::Problem p;
    EXPECT_TRUE(p.domainStatistics().empty());
}
