// Invariances (issue 7, docs/reliability.md): changing a problem in ways that cannot matter keeps
// it solvable, and every plan found still passes both independent validators (the model's and
// the geometric one at 4x the planner's finest resolution):
// - the whole world moved rigidly (robot base, fixtures, objects and regions translated);
// - every object renamed (the goal follows the new names);
// - an obstacle added far from everything the plan touches.
// On the example scenes, which solve in well under a second each.
#include "SceneVariants.h"
#include "manipulation/ManipulationPlanValidator.h"
#include "manipulation/TabletopProblem.h"
#include "planner/model/PlanValidator.h"
#include "planner/Planner.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace {

namespace m = hbf::manipulation;
namespace p = hbf::planner;
namespace s = hbf::scene;

s::Scene load(const std::string& relative) {
    return s::loadScene(std::string(HBF_SOURCE_DIR) + "/" + relative, s::fullLoadOptions());
}

// Plans with seed 1 and checks the plan with both validators; returns the plan's length.
std::size_t planAndValidate(const s::Scene& scene, const std::string& what) {
    m::TabletopProblem tp = m::buildTabletopProblem(scene);
    p::PlannerOptions options;
    options.seed = 1;
    p::Control control;
    control.setTimeLimit(20.0);
    const p::Result r = p::Planner(options).solve(*tp.problem, control);
    EXPECT_TRUE(r.solved()) << what << ": " << p::toString(r.status) << "\n" << r.diagnosis.summary;
    if (!r.solved()) return 0;
    const auto model = p::PlanValidator(*tp.problem).validate(r.plan);
    EXPECT_TRUE(model.valid) << what << ": " << model.message;
    const auto geometric = m::ManipulationPlanValidator(tp.domain->world()).validate(r.plan);
    EXPECT_TRUE(geometric.valid) << what << ": " << geometric.message;
    return r.plan.size();
}

using hbf::test::renamed;
using hbf::test::translated;
using hbf::test::withFarObstacle;

class Invariance : public ::testing::TestWithParam<const char*> {};

TEST_P(Invariance, KeepsTheProblemSolvable) {
    const s::Scene scene = load(GetParam());
    ASSERT_GT(planAndValidate(scene, "original"), 0u);
    planAndValidate(translated(scene, Eigen::Vector3d(1.7, -2.3, 0.4)), "translated world");
    planAndValidate(renamed(scene), "renamed objects");
    planAndValidate(withFarObstacle(scene), "far obstacle");
}

INSTANTIATE_TEST_SUITE_P(Examples, Invariance,
                         ::testing::Values("scenes/examples/push_cabinet.json",
                                           "scenes/examples/pick_place_gripper.json",
                                           "scenes/examples/pick_place_panda.json",
                                           "scenes/examples/kitchen.json",
                                           "scenes/paper/p1_push.json",
                                           "scenes/paper/p2_distractors.json"));

}  // namespace
