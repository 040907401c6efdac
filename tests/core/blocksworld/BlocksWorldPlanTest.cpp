#include "blocksworld/BlocksWorldDomain.h"
#include "planner/PlanValidator.h"
#include "planner/Planner.h"

#include <gtest/gtest.h>

using namespace hbf::planner;
using namespace hbf::blocksworld;

namespace {

Result plan(const BlocksWorldSpec& spec, PlannerOptions options, std::unique_ptr<Problem>* keep = nullptr) {
    auto problem = BlocksWorldDomain(spec).makeProblem();
    Control control;
    control.setTimeLimit(20.0);
    Result r = Planner(options).solve(*problem, control);
    if (r.solved()) {
        const ValidationReport v = PlanValidator(*problem).validate(r.plan);
        EXPECT_TRUE(v.valid) << v.message;
    }
    if (keep) *keep = std::move(problem);
    return r;
}

}  // namespace

TEST(BlocksWorldPlan, Restack10Of5TakesTenActions) {
    Result r = plan(restackSpec(10, 5), {});
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_EQ(r.plan.size(), 10u);
    EXPECT_EQ(r.stats.statesVisited, 6);
}
