// Invariances (issue 7, docs/reliability.md): changing a problem in ways that cannot matter keeps
// it solvable, and every plan found still passes both independent validators (the model's and
// the geometric one at 4x the planner's finest resolution):
// - the whole world moved rigidly (robot base, fixtures, objects and regions translated);
// - every object renamed (the goal follows the new names);
// - an obstacle added far from everything the plan touches.
// On the example scenes, which solve in well under a second each, on several seeds.
#include "../core/manipulation/SeedSweep.h"
#include "SceneVariants.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <string>

namespace {

namespace s = hbf::scene;

s::Scene load(const std::string& relative) {
    return s::loadScene(std::string(HBF_SOURCE_DIR) + "/" + relative, s::fullLoadOptions());
}

// Each variant is planned on seeds 1-3 (SeedSweep.h, docs/decisions/0060-test-seeds.md): every
// plan passes both validators and keeps within the bounds of its goal and scene, and at least 2
// of the 3 seeds solve it (the kitchen misses 1 of seeds 1-60, the other scenes none). Returns
// how many seeds solved it.
int planAndValidate(const s::Scene& scene, const std::string& what) {
    using hbf::manipulation::test::SweepOptions;
    return hbf::manipulation::test::planOverSeeds(scene, what, SweepOptions(3, 2).withoutRuns())
        .solved;
}

using hbf::test::renamed;
using hbf::test::translated;
using hbf::test::withFarObstacle;

class Invariance : public ::testing::TestWithParam<const char*> {};

TEST_P(Invariance, KeepsTheProblemSolvable) {
    const s::Scene scene = load(GetParam());
    ASSERT_GT(planAndValidate(scene, "original"), 0);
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
