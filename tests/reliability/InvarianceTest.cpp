// Invariances (issue 7, docs/reliability.md): changing a problem in ways that cannot matter keeps
// it solvable, and every plan found still passes both independent validators (the model's and
// the geometric one at 4x the planner's finest resolution):
// - the whole world moved rigidly (robot base, fixtures, objects and regions translated);
// - every object renamed (the goal follows the new names);
// - an obstacle added far from everything the plan touches.
// On the example scenes, which solve in well under a second each.
#include "manipulation/ManipulationPlanValidator.h"
#include "manipulation/TabletopProblem.h"
#include "planner/PlanValidator.h"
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
    EXPECT_TRUE(r.solved()) << what << ": " << p::toString(r.status) << "\n"
                            << r.diagnosis.summary;
    if (!r.solved()) return 0;
    const auto model = p::PlanValidator(*tp.problem).validate(r.plan);
    EXPECT_TRUE(model.valid) << what << ": " << model.message;
    const auto geometric = m::ManipulationPlanValidator(tp.domain->world()).validate(r.plan);
    EXPECT_TRUE(geometric.valid) << what << ": " << geometric.message;
    return r.plan.size();
}

s::ScenePose moved(const s::ScenePose& pose, const Eigen::Vector3d& by) {
    hbf::geometry::Pose t = pose.isometry();
    t.translation() += by;
    return s::ScenePose::fromIsometry(t);
}

s::Scene translated(s::Scene scene, const Eigen::Vector3d& by) {
    scene.robot.base = moved(scene.robot.base, by);
    for (auto& f : scene.fixtures) f.pose = moved(f.pose, by);
    for (auto& o : scene.objects) o.pose = moved(o.pose, by);
    for (auto& r : scene.regions) {
        // Areas are x-y rectangles on their fixture's top (which moves with the fixture).
        const Eigen::Vector3d shift = r.kind == s::Region::Kind::Area
                                          ? Eigen::Vector3d(by.x(), by.y(), 0.0)
                                          : by;
        r.min += shift;
        r.max += shift;
    }
    return scene;
}

s::Scene renamed(s::Scene scene) {
    auto rename = [](std::string& id) {
        if (!id.empty()) id = "renamed_" + id;
    };
    auto isObject = [&](const std::string& id) { return scene.findObject(id) != nullptr; };
    for (auto& g : scene.goal) {
        if (isObject(g.object)) rename(g.object);
        if (isObject(g.base)) rename(g.base);
    }
    for (auto& o : scene.objects) rename(o.id);
    return scene;
}

s::Scene withFarObstacle(s::Scene scene) {
    s::Fixture far;
    far.id = "far_obstacle";
    far.role = s::FixtureRole::Obstacle;
    far.shape.shape = hbf::geometry::Shape::box(0.3, 0.3, 0.3);
    // Far behind the robot's base, out of every reach over the table.
    const Eigen::Vector3d base = scene.robot.base.isometry().translation();
    far.pose = s::ScenePose::fromRpy(base + Eigen::Vector3d(-3.0, -3.0, 0.15));
    scene.fixtures.push_back(far);
    return scene;
}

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
