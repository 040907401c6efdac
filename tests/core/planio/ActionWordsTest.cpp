// Plans in words (planio::describePlan): every action kind of the tabletop domain and of the blocks
// world, over several seeds of the paper's scenes, says what it does with the plan's own values.
#include "manipulation/ManipulationWorld.h"
#include "planio/ActionWords.h"
#include "planio/PlanExport.h"
#include "planio/ProblemFile.h"
#include "planner/Planner.h"

#include "SolvedPlan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <string>

using namespace hbf;
using namespace hbf::planio;

namespace {

constexpr std::uint64_t kSeeds[] = {1, 2, 3};

using Solved = test::SolvedPlan;

Solved solve(const std::string& relative, std::uint64_t seed) {
    return test::solvePlan(relative, seed, 30.0);
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

// The verb each tabletop kind's words start with.
const std::map<std::string, std::string> kVerb = {
    {"move", "Move"},    {"move_holding", "Carry "}, {"pick", "Pick "},   {"place", "Place "},
    {"stack", "Stack "}, {"push", "Push "},          {"clean", "Clean "}, {"cook", "Cook "}};

// Checks the words of one tabletop action against its motion; returns the kind.
std::string checkTabletopAction(const PlanAction& a, const ActionWords& w, const PlanAction* next,
                                const std::string& where) {
    const PlanMotion& m = *a.motion;
    SCOPED_TRACE(where + ": " + a.name + " -> " + w.text);
    EXPECT_NE(w.text, a.name);
    EXPECT_TRUE(startsWith(w.text, kVerb.at(m.kind)));
    EXPECT_TRUE(startsWith(w.details, a.name + "\n")) << w.details;  // the raw name comes first
    EXPECT_TRUE(contains(w.details, "kind " + m.kind)) << w.details;
    if (!m.object.empty()) {
        EXPECT_TRUE(contains(w.text, " " + m.object));
    }
    if (m.kind == "pick") {
        EXPECT_TRUE(std::regex_search(w.text, std::regex("\\((top|side|diagonal) grasp")));
    }
    if (m.kind == "stack") {
        EXPECT_EQ(w.text, "Stack " + m.object + " on " + m.base);
    }
    if (m.kind == "clean" || m.kind == "cook") {
        EXPECT_TRUE(contains(w.text, m.region));
    }
    if (m.kind == "push") {
        // The distance said is the object's displacement in the plane, to the centimetre.
        const double d = std::hypot(m.objectAfter->xyz[0] - m.objectBefore->xyz[0],
                                    m.objectAfter->xyz[1] - m.objectBefore->xyz[1]);
        EXPECT_TRUE(contains(w.text, " " + lengthText(d) + " towards "));
    }
    if (m.kind == "move" && next && next->motion && next->motion->kind == "pick" &&
        !contains(w.text, "back to the start")) {
        EXPECT_EQ(w.text, "Move to grasp " + next->motion->object);
    }
    if (m.kind == "move_holding" && next && next->motion && next->motion->kind == "stack") {
        EXPECT_EQ(w.text, "Carry " + m.held->object + " over " + next->motion->base);
    }
    return m.kind;
}

// The last action that leaves `object` somewhere (place, push).
const ActionWords* lastPlacing(const PlanFile& plan, const std::vector<ActionWords>& words,
                               const std::string& object) {
    const ActionWords* last = nullptr;
    for (std::size_t i = 0; i < plan.actions.size(); ++i) {
        const PlanMotion& m = *plan.actions[i].motion;
        if ((m.kind == "place" || m.kind == "push") && m.object == object) last = &words[i];
    }
    return last;
}

}  // namespace

TEST(ActionWords, EveryTabletopKindOfThePaperScenesReadsAsWords) {
    const std::vector<std::string> scenes = {
        "scenes/paper/p1_push.json",    "scenes/paper/p2_distractors.json",
        "scenes/paper/p3_regrasp.json", "scenes/paper/p4_stacking.json",
        "scenes/paper/p5_crowded.json", "scenes/paper/p6_separate.json",
        "scenes/examples/kitchen.json", "scenes/examples/push_cabinet.json"};
    std::set<std::string> kinds;
    for (const std::string& scene : scenes) {
        for (std::uint64_t seed : kSeeds) {
            const Solved s = solve(scene, seed);
            const std::vector<ActionWords> words = describePlan(s.plan, s.scene.world());
            ASSERT_EQ(words.size(), s.plan.actions.size());
            ASSERT_FALSE(words.empty()) << scene;
            const std::string where = scene + " seed " + std::to_string(seed);
            for (std::size_t i = 0; i < words.size(); ++i) {
                const PlanAction* next = i + 1 < words.size() ? &s.plan.actions[i + 1] : nullptr;
                kinds.insert(checkTabletopAction(s.plan.actions[i], words[i], next, where));
            }
            // Where a goal puts an object in a region, the plan's last placing of it names it.
            for (const scene::GoalConstraint& g : s.scene.world()->scene().goal) {
                if (g.type != scene::GoalConstraint::Type::InRegion) continue;
                const ActionWords* last = lastPlacing(s.plan, words, g.object);
                ASSERT_NE(last, nullptr) << where << ": nothing places " << g.object;
                EXPECT_TRUE(contains(last->text, "in " + g.region) ||
                            contains(last->text, "into " + g.region))
                    << where << ": " << last->text;
            }
        }
    }
    EXPECT_EQ(kinds, (std::set<std::string>{"move", "move_holding", "pick", "place", "push",
                                            "stack", "clean", "cook"}));
}

TEST(ActionWords, BlocksWorldActionsReadAsWords) {
    const std::map<std::string, std::regex> expected = {
        {"pick", std::regex("^Pick up \\w+ from the table$")},
        {"place", std::regex("^Put \\w+ down on the table$")},
        {"unstack", std::regex("^Unstack \\w+ from \\w+$")},
        {"stack", std::regex("^Stack \\w+ on \\w+$")}};
    std::set<std::string> seen;
    for (const char* scene :
         {"scenes/blocksworld/sussman.json", "scenes/blocksworld/restack-10-5.json"}) {
        for (std::uint64_t seed : kSeeds) {
            const Solved s = solve(scene, seed);
            const std::vector<ActionWords> words = describePlan(s.plan);
            ASSERT_EQ(words.size(), s.plan.actions.size());
            for (std::size_t i = 0; i < words.size(); ++i) {
                const PlanAction& a = s.plan.actions[i];
                const std::string f = a.name.substr(0, a.name.find('('));
                ASSERT_TRUE(expected.count(f)) << a.name;
                EXPECT_TRUE(std::regex_match(words[i].text, expected.at(f))) << words[i].text;
                EXPECT_TRUE(startsWith(words[i].details, a.name + "\n"));
                EXPECT_TRUE(contains(words[i].details, " := ")) << words[i].details;  // effects
                seen.insert(f);
            }
        }
    }
    EXPECT_EQ(seen.size(), expected.size());
}

TEST(ActionWords, DirectionsAndLengths) {
    EXPECT_EQ(planeDirection(1, 0), "+x");
    EXPECT_EQ(planeDirection(1, 1), "+x+y");
    EXPECT_EQ(planeDirection(0, 2), "+y");
    EXPECT_EQ(planeDirection(-1, 1), "-x+y");
    EXPECT_EQ(planeDirection(-1, 0), "-x");
    EXPECT_EQ(planeDirection(-1, -1e-3), "-x");
    EXPECT_EQ(planeDirection(-1, -1), "-x-y");
    EXPECT_EQ(planeDirection(0, -1), "-y");
    EXPECT_EQ(planeDirection(1, -1), "+x-y");
    EXPECT_EQ(planeDirection(1, 0.3), "+x");  // within 22.5 degrees of +x
    EXPECT_EQ(lengthText(0.18), "18 cm");
    EXPECT_EQ(lengthText(0.004), "4 mm");
    EXPECT_EQ(lengthText(1.25), "1.25 m");
}

namespace {

PlanPose pose(double x, double y, double z,
              const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
    PlanPose p;
    p.xyz = {x, y, z};
    p.quat = {q.w(), q.x(), q.y(), q.z()};
    return p;
}

// An action of a tabletop plan: its planner name and the kind and object of its motion.
PlanAction motionAction(const std::string& name, const std::string& kind,
                        const std::string& object = {}) {
    PlanAction a;
    a.name = name;
    a.motion = PlanMotion{};
    a.motion->kind = kind;
    a.motion->object = object;
    return a;
}

// A pick of A at the origin, the tool's approach axis (its z) along `axis` in the world.
PlanAction pickWithAxis(const Eigen::Vector3d& axis) {
    PlanAction a = motionAction("Pick(q1, A, A/g0)", "pick", "A");
    a.motion->objectBefore = pose(0, 0, 0);
    const Eigen::Quaterniond tool =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
    // grasp = the object in the tool frame = inverse(tool pose), the object being at the origin
    a.motion->held = PlanGrasp{"A", pose(0, 0, 0, tool.inverse())};
    a.motion->path = {{0.0}};
    return a;
}

}  // namespace

TEST(ActionWords, GraspKindFollowsTheApproachAxis) {
    PlanFile plan;
    plan.actions = {pickWithAxis(-Eigen::Vector3d::UnitZ()), pickWithAxis(Eigen::Vector3d::UnitY()),
                    pickWithAxis(Eigen::Vector3d(-1, 0, -1).normalized())};
    const std::vector<ActionWords> w = describePlan(plan);
    ASSERT_EQ(w.size(), 3u);
    EXPECT_EQ(w[0].text, "Pick A (top grasp)");
    EXPECT_EQ(w[1].text, "Pick A (side grasp from -y)");  // pointing +y: the hand comes from -y
    EXPECT_EQ(w[2].text, "Pick A (diagonal grasp from +x)");
}

TEST(ActionWords, PushAndPlacesWithoutAWorldAreCoordinates) {
    PlanFile plan;
    PlanAction push = motionAction("Push(q1, q2, B, p1, p2)", "push", "B");
    push.motion->objectBefore = pose(0.4, 0.1, 0.75);
    push.motion->objectAfter =
        pose(0.4, 0.28, 0.75, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
    push.motion->path = {{0.0}, {1.0}};
    PlanAction carry = motionAction("MoveHolding(q2, q3, B, B/g0)", "move_holding");
    carry.motion->held = PlanGrasp{"B", pose(0, 0, 0)};
    carry.motion->path = {{1.0}, {0.0}};
    PlanAction place = motionAction("Place(q3, B, B/g0)", "place", "B");
    place.motion->objectAfter = pose(-0.25, 0.5, 0.75);
    place.motion->held = PlanGrasp{"B", pose(0, 0, 0)};
    place.motion->path = {{0.0}};
    const PlanAction unknown = motionAction("Open(D)", "open");
    plan.actions = {push, carry, place, unknown};
    const std::vector<ActionWords> w = describePlan(plan);
    ASSERT_EQ(w.size(), 4u);
    EXPECT_EQ(w[0].text, "Push B 18 cm towards +y, turning it 29°");
    EXPECT_EQ(w[1].text, "Carry B to (-0.25, 0.50)");
    EXPECT_EQ(w[2].text, "Place B at (-0.25, 0.50)");
    EXPECT_EQ(w[3].text, "Open(D)");  // a kind the describer does not know keeps its name
    EXPECT_TRUE(contains(w[0].details, "object before: (0.400, 0.100, 0.750) m, yaw 0°"));
    EXPECT_TRUE(contains(w[0].details, "object after: (0.400, 0.280, 0.750) m, yaw 29°"));
    EXPECT_TRUE(contains(w[0].details, "path: 2 configuration(s)"));
}

TEST(ActionWords, AMoveThatEndsWhereThePlanBeganGoesBackToTheStart) {
    PlanFile plan;
    for (const std::vector<std::vector<double>>& path :
         std::vector<std::vector<std::vector<double>>>{{{0.0, 0.0}, {1.0, 0.5}},
                                                       {{1.0, 0.5}, {0.0, 0.0}}}) {
        PlanAction m = motionAction("Move", "move");
        m.motion->path = path;
        plan.actions.push_back(m);
    }
    const std::vector<ActionWords> w = describePlan(plan);
    EXPECT_EQ(w[0].text, "Move");
    EXPECT_EQ(w[1].text, "Move back to the start");
}
