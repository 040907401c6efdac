#include "PlanHelpers.h"

#include "collision/SweptVolume.h"
#include "manipulation/CollisionFreeConstraint.h"
#include "manipulation/InRegionConstraint.h"
#include "manipulation/LazySweep.h"
#include "manipulation/ManipulationPayload.h"
#include "motion/Trajectory.h"
#include "planner/model/Control.h"
#include "util/Random.h"

#include <algorithm>
#include <optional>
#include <set>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

// Calls every sampler registered for constraint c `calls` times from state s and returns the
// actions they yielded, and their merged statistics. `slot`: the state's slot, as a search keeps
// one per state across calls (none: each call has its own).
std::vector<planner::Action> sample(TabletopProblem& tp, planner::ConstraintId c,
                                    const planner::State& s, int calls,
                                    planner::SamplerStats* stats = nullptr,
                                    std::uint64_t seed = 7, planner::StateSlot* slot = nullptr) {
    planner::Problem& p = *tp.problem;
    auto samplers = p.samplers().create(c, p.constraints().get(c), p);
    EXPECT_FALSE(samplers.empty()) << p.describe(c);
    Rng rng(seed);
    planner::Control control;
    std::vector<planner::Action> out;
    for (auto& sampler : samplers) {
        for (int k = 0; k < calls; ++k) {
            planner::SamplerContext ctx{p, s, 0, rng, control, slot};
            planner::SampleBatch b = sampler->next(ctx);
            if (stats) stats->merge(b.stats);
            for (auto& a : b.actions) out.push_back(std::move(a));
            if (b.exhausted()) break;
        }
    }
    return out;
}

const ManipulationPayload& payloadOf(const planner::Action& a) {
    const auto* p = dynamic_cast<const ManipulationPayload*>(a.payload.get());
    if (!p) throw std::runtime_error("action without payload: " + a.name);
    return *p;
}

bool achieves(const planner::Problem& p, const planner::Action& a, planner::ConstraintId c,
              const planner::State& s) {
    return p.constraints().holds(c, s.apply(a.effects));
}

// Every configuration of the path is inside the limits and clear of the fixtures (and itself).
bool pathClearOfFixtures(const ManipulationWorld& w, const std::vector<Eigen::VectorXd>& path,
                         const std::optional<collision::Attachment>& held) {
    for (const auto& q :
         motion::Trajectory(path).densify(w.motionPlanner().certifiedResolution() / 4)) {
        if (!w.robot().withinLimits(q, 1e-9) || w.collision().robotCollidesWithFixtures(q, held))
            return false;
    }
    return true;
}

// The first Place the sampler of the goal's first constraint offers from the initial state (the
// pick-and-place scenes: the object into its region), with its configuration, object and grasp;
// or nothing.
struct GoalPlace {
    planner::Action action;
    planner::ValueId q;
    int object;
    planner::ValueId g;
};
std::optional<GoalPlace> firstGoalPlace(TabletopProblem& tp) {
    const auto places = sample(tp, tp.problem->goal().front(), tp.problem->initialState(), 3);
    if (places.empty() || places.front().actionTemplate != tp.domain->layout().place)
        return std::nullopt;
    const planner::Action& a = places.front();
    return GoalPlace{a, static_cast<planner::ValueId>(a.args[0]), static_cast<int>(a.args[1]),
                     static_cast<planner::ValueId>(a.args[2])};
}

}  // namespace

TEST(ManipulationSampler, PlaceInRegionYieldsPlacesThatAchieveItClearOfFixtures) {
    TabletopProblem tp =
        buildTabletopProblem(loadExample("scenes/examples/pick_place_gripper.json"));
    const ManipulationDomain& d = *tp.domain;
    const ManipulationWorld& w = d.world();
    // A state where A is already held, so the Place actions apply once the robot is there.
    planner::State s = tp.problem->initialState();
    const planner::ConstraintId goal = tp.problem->goal().front();
    const auto actions = sample(tp, goal, s, 20);
    ASSERT_GE(actions.size(), 2u);
    for (const planner::Action& a : actions) {
        ASSERT_EQ(a.actionTemplate, d.layout().place) << a.name;
        EXPECT_TRUE(achieves(*tp.problem, a, goal, s)) << a.name;
        const ManipulationPayload& p = payloadOf(a);
        ASSERT_TRUE(p.held.has_value());
        EXPECT_TRUE(geometry::approxEqual(w.toolPose(p.path.front()) * p.held->grasp, p.objectAfter,
                                          1e-5, 1e-5))
            << a.name;
        EXPECT_TRUE(pathClearOfFixtures(w, p.path, p.held)) << a.name;
        EXPECT_TRUE(w.collision().objectContacts(p.object, p.objectAfter, {}, true).empty())
            << a.name;
        EXPECT_GE(w.supportUnder(p.object, p.objectAfter), 0)
            << a.name << " does not rest on the table";
    }
}

TEST(ManipulationSampler, PushIntoCabinetYieldsStraightPushesClearOfTheWalls) {
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/examples/push_cabinet.json"));
    const ManipulationDomain& d = *tp.domain;
    const ManipulationWorld& w = d.world();
    const planner::State s = tp.problem->initialState();
    const planner::ConstraintId goal = tp.problem->goal().front();
    const auto actions = sample(tp, goal, s, 20);
    ASSERT_GE(actions.size(), 1u);
    for (const planner::Action& a : actions) {
        ASSERT_EQ(a.actionTemplate, d.layout().push) << a.name;
        EXPECT_TRUE(achieves(*tp.problem, a, goal, s)) << a.name;
        const ManipulationPayload& p = payloadOf(a);
        ASSERT_EQ(p.path.size(), 3u);
        EXPECT_TRUE(pathClearOfFixtures(w, {p.path[0], p.path[1]}, std::nullopt)) << a.name;
        const collision::Attachment att{p.object, w.toolPose(p.path[1]).inverse() * p.objectBefore};
        EXPECT_TRUE(pathClearOfFixtures(w, {p.path[1], p.path[2]}, att)) << a.name;
        // A straight push: the object moves along the line the disk moves along, keeping its yaw.
        const Eigen::Vector3d disk =
            w.toolPose(p.path[2]).translation() - w.toolPose(p.path[1]).translation();
        const Eigen::Vector3d obj = p.objectAfter.translation() - p.objectBefore.translation();
        EXPECT_LT((disk - obj).norm(), 1e-9);
        EXPECT_NEAR(geometry::yawOf(p.objectAfter), geometry::yawOf(p.objectBefore), 1e-9);
        // B blocks the way into the cabinet: a push of A names B's CollisionFree precondition.
        bool namesB = false;
        for (planner::ConstraintId c : a.preconditions) {
            const auto* cf =
                dynamic_cast<const CollisionFreeConstraint*>(&tp.problem->constraints().get(c));
            namesB = namesB || (cf && cf->object() == w.objectIndex("B"));
        }
        EXPECT_TRUE(namesB) << a.name;
    }
}

TEST(ManipulationSampler, PickAndMoveYieldGraspsAtTheObjectAndCollisionFreeMotions) {
    TabletopProblem tp =
        buildTabletopProblem(loadExample("scenes/examples/pick_place_gripper.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationWorld& w = d.world();
    const planner::State s = tp.problem->initialState();
    const int a = w.objectIndex("A");
    const planner::ConstraintId holdA = d.holding(a);
    const auto picks = sample(tp, holdA, s, 4);
    ASSERT_EQ(picks.size(), d.graspsOf(a).size());
    for (const planner::Action& pick : picks) {
        EXPECT_TRUE(achieves(*tp.problem, pick, holdA, s)) << pick.name;
        const ManipulationPayload& p = payloadOf(pick);
        EXPECT_TRUE(geometry::approxEqual(w.toolPose(p.path.front()) * p.held->grasp,
                                          w.initialPose(a), 1e-5, 1e-5));
        EXPECT_TRUE(pathClearOfFixtures(w, p.path, std::nullopt)) << pick.name;
        // The Move to the pick configuration starts where the robot is and avoids the post.
        const planner::ConstraintId at = pick.preconditions.front();
        const auto moves = sample(tp, at, s, 1);
        ASSERT_EQ(moves.size(), 1u);
        const planner::Action& move = moves.front();
        EXPECT_EQ(move.actionTemplate, d.layout().move);
        EXPECT_TRUE(achieves(*tp.problem, move, at, s));
        const ManipulationPayload& mp = payloadOf(move);
        EXPECT_LT((mp.path.front() - w.initialConfiguration()).norm(), 1e-12);
        EXPECT_LT((mp.path.back() - p.path.front()).norm(), 1e-12);
        EXPECT_TRUE(pathClearOfFixtures(w, mp.path, std::nullopt)) << move.name;
        for (planner::ConstraintId c : move.preconditions)
            EXPECT_TRUE(tp.problem->constraints().holds(c, s)) << tp.problem->describe(c);
    }
}

TEST(ManipulationSampler, CollisionFreeSamplerMovesTheBlockerOutOfTheSweep) {
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/examples/push_cabinet.json"));
    const ManipulationWorld& w = tp.domain->world();
    const planner::State s = tp.problem->initialState();
    const auto pushes = sample(tp, tp.problem->goal().front(), s, 1);
    ASSERT_FALSE(pushes.empty());
    planner::ConstraintId blocked = planner::kNoId;
    for (planner::ConstraintId c : pushes.front().preconditions) {
        if (!tp.problem->constraints().holds(c, s)) blocked = c;
    }
    ASSERT_NE(blocked, planner::kNoId) << "B should block the push of A";
    const auto& cf =
        dynamic_cast<const CollisionFreeConstraint&>(tp.problem->constraints().get(blocked));
    EXPECT_EQ(cf.object(), w.objectIndex("B"));
    planner::SamplerStats stats;
    const auto clear = sample(tp, blocked, s, 20, &stats);
    ASSERT_FALSE(clear.empty());
    for (const planner::Action& a : clear) {
        EXPECT_EQ(payloadOf(a).object, w.objectIndex("B"));
        EXPECT_TRUE(achieves(*tp.problem, a, blocked, s)) << a.name;
    }
    EXPECT_EQ(stats.accepted, static_cast<std::int64_t>(clear.size()));
}

TEST(ManipulationSampler, CleanAndCookNeedTheirRegions) {
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/examples/kitchen.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationWorld& w = d.world();
    const int cabbage = w.objectIndex("cabbage");
    const planner::State s = tp.problem->initialState();
    const auto cook = sample(tp, d.attribute(d.layout().cooked, cabbage), s, 3);
    ASSERT_EQ(cook.size(), 1u);
    EXPECT_EQ(cook[0].actionTemplate, d.layout().cook);
    const auto& stove = dynamic_cast<const InRegionConstraint&>(
        tp.problem->constraints().get(cook[0].preconditions[0]));
    EXPECT_EQ(w.region(stove.region()).role, scene::RegionRole::Stove);
    EXPECT_EQ(cook[0].preconditions[1], d.attribute(d.layout().cleaned, cabbage));
    const auto clean = sample(tp, d.attribute(d.layout().cleaned, cabbage), s, 3);
    ASSERT_EQ(clean.size(), 1u);
    const auto& sink = dynamic_cast<const InRegionConstraint&>(
        tp.problem->constraints().get(clean[0].preconditions[0]));
    EXPECT_EQ(w.region(sink.region()).role, scene::RegionRole::Sink);
}

TEST(ManipulationSampler, RejectionsNameTheirReason) {
    // A region out of the gripper's reach and one on the post: the stats say why nothing came out.
    scene::Scene scene = loadExample("scenes/examples/pick_place_gripper.json");
    scene.regions[0].min = Eigen::Vector3d(-0.03, -0.03, 0);
    scene.regions[0].max = Eigen::Vector3d(0.03, 0.03, 0);
    TabletopProblem tp = buildTabletopProblem(scene);
    planner::SamplerStats stats;
    const auto actions =
        sample(tp, tp.problem->goal().front(), tp.problem->initialState(), 20, &stats);
    EXPECT_TRUE(actions.empty());
    ASSERT_FALSE(stats.rejected.empty());
    EXPECT_EQ(stats.rejected.front().first, "in collision with post");
}

TEST(ManipulationSampler, LazySweepAgreesWithTheExactSweptVolume) {
    // The CollisionFree test (ball prefilter, then robot-versus-object at the near samples) must
    // answer exactly like collision::SweptVolume over the same samples.
    scene::Scene scene = loadExample("scenes/examples/pick_place_panda.json");
    scene.objects.push_back(scene.objects.front());
    scene.objects.back().id = "other";
    TabletopProblem tp = buildTabletopProblem(scene);
    const ManipulationWorld& w = tp.domain->world();
    const Eigen::VectorXd a = w.homeConfiguration();
    Eigen::VectorXd b = a;
    b[0] += 1.2;
    b[1] += 0.5;
    b[3] += 0.6;
    const auto samples =
        motion::Trajectory({a, b}).densify(w.motionPlanner().certifiedResolution());
    const collision::Attachment held{0, geometry::makePose(0, 0, 0.03, 0.3)};
    for (const std::optional<collision::Attachment>& h :
         {std::optional<collision::Attachment>{}, std::optional(held)}) {
        const LazySweep lazy(tp.domain->worldPtr(), samples, h);
        // The same sweep from its path: the samples are computed, not stored.
        const Eigen::VectorXd mid = 0.5 * (a + b) + Eigen::VectorXd::Constant(a.size(), 0.1);
        const std::vector<Eigen::VectorXd> path{a, mid, b};
        const LazySweep fromPath(tp.domain->worldPtr(), path,
                                 w.motionPlanner().certifiedResolution(), h);
        const auto pathSamples =
            motion::Trajectory(path).densify(w.motionPlanner().certifiedResolution());
        ASSERT_EQ(fromPath.sampleCount(), static_cast<int>(pathSamples.size()));
        Eigen::VectorXd q;
        for (int k = 0; k < fromPath.sampleCount(); ++k) {
            fromPath.sample(k, q);
            ASSERT_EQ(q, pathSamples[static_cast<size_t>(k)]) << "sample " << k;
        }
        const LazySweep lazyPath(tp.domain->worldPtr(), pathSamples, h);
        const collision::SweptVolume exact(w.collision(), samples, h);
        Rng rng(3);
        int hits = 0;
        const int object = 1;
        for (int k = 0; k < 3000; ++k) {
            const geometry::Pose p =
                geometry::makePose(rng.uniform(-0.2, 0.8), rng.uniform(-0.8, 0.8),
                                   rng.uniform(0.74, 1.4), rng.uniform(-3, 3));
            const bool e = exact.collides(object, p);
            hits += e;
            ASSERT_EQ(lazy.collides(object, p), e) << "pose " << p.translation().transpose();
            ASSERT_EQ(fromPath.collides(object, p), lazyPath.collides(object, p));
        }
        EXPECT_GT(hits, 50);
    }
}

TEST(ManipulationSampler, ImpossibleGraspWhereTheObjectStandsOffersPicksElsewhere) {
    // Under the roof T cannot be taken from above: asking for a top grasp yields picks from other
    // poses (the regrasp's intermediate placement), each asking for T to be put there first.
    TabletopProblem tp = buildTabletopProblem(scene::loadScene(
        std::string(HBF_SOURCE_DIR) + "/tests/core/manipulation/data/regrasp_panda.json"));
    ManipulationDomain& d = *tp.domain;
    const planner::State s = tp.problem->initialState();
    const planner::ValueId top = d.graspsOf(0).front();
    planner::SamplerStats stats;
    const auto picks = sample(tp, d.graspIs(top), s, 1, &stats);
    ASSERT_FALSE(picks.empty());
    EXPECT_EQ(stats.rejected.front().first, "in collision with roof");
    for (const planner::Action& a : picks) {
        EXPECT_EQ(a.actionTemplate, d.layout().pick);
        const planner::ConstraintId at = a.preconditions[2];
        ASSERT_TRUE(tp.problem->constraints().isEquality(at));
        EXPECT_EQ(tp.problem->constraints().eqVar(at), d.layout().pose[0]);
        EXPECT_NE(tp.problem->constraints().eqValue(at), s[d.layout().pose[0]]);
    }
}

TEST(ManipulationSampler, CrowdedMotionsCarryConditionsOnlyForTheirBlockers) {
    // The paper's P5: 28 cylinders. A motion gets one CollisionFree(o, τ) per object it sweeps
    // through where the objects stand (red's neighbours for the Move to a red grasp) and one
    // SweepClear(τ) for all the others, not 28 conditions: the backward graph stays small.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/paper/p5_crowded.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationWorld& w = d.world();
    ASSERT_EQ(w.objectCount(), 28);
    const planner::State s = tp.problem->initialState();
    const int red = w.objectIndex("red");
    const auto picks = sample(tp, d.holding(red), s, 1);
    ASSERT_FALSE(picks.empty());
    int blockedMoves = 0;
    for (const planner::Action& pick : picks) {
        const auto moves = sample(tp, pick.preconditions.front(), s, 1);
        ASSERT_EQ(moves.size(), 1u) << pick.name;
        const planner::Action& move = moves.front();
        int collisionFree = 0, sweepClear = 0, unsatisfied = 0;
        for (planner::ConstraintId c : move.preconditions) {
            const planner::Constraint& k = tp.problem->constraints().get(c);
            if (dynamic_cast<const CollisionFreeConstraint*>(&k)) {
                ++collisionFree;
                // A blocker: in the way where it stands, hence unsatisfied in s.
                EXPECT_FALSE(k.holds(s)) << k.describe(*tp.problem);
            }
            if (const auto* sc = dynamic_cast<const SweepClearConstraint*>(&k)) {
                ++sweepClear;
                EXPECT_TRUE(k.holds(s));
                // Every object (red included: the hand is empty) is covered by one or the other.
                EXPECT_EQ(sc->objects().size() + collisionFree, 28u);
            }
            if (!k.holds(s)) ++unsatisfied;
        }
        EXPECT_EQ(sweepClear, 1) << move.name;
        EXPECT_LE(collisionFree, 9) << move.name;  // at most the cluster's members
        EXPECT_LE(move.preconditions.size(), 12u) << move.name;
        EXPECT_EQ(unsatisfied, collisionFree);
        blockedMoves += collisionFree > 0;
    }
    EXPECT_EQ(blockedMoves, static_cast<int>(picks.size())) << "every grasp of red is blocked";
}

TEST(ManipulationSampler, SweepClearFailsWhenACoveredObjectStandsInTheSweep) {
    // Soundness of the one condition for all the others: put a covered object into the motion's
    // sweep and SweepClear no longer holds (so the action is not applicable there); its sampler
    // then moves that object out of the sweep.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/paper/p5_crowded.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationWorld& w = d.world();
    planner::State s = tp.problem->initialState();
    const int red = w.objectIndex("red");
    const auto picks = sample(tp, d.holding(red), s, 1);
    ASSERT_FALSE(picks.empty());
    const auto moves = sample(tp, picks.front().preconditions.front(), s, 1);
    ASSERT_EQ(moves.size(), 1u);
    const SweepClearConstraint* clear = nullptr;
    planner::ConstraintId clearId = planner::kNoId;
    for (planner::ConstraintId c : moves.front().preconditions) {
        if (auto* k =
                dynamic_cast<const SweepClearConstraint*>(&tp.problem->constraints().get(c))) {
            clear = k;
            clearId = c;
        }
    }
    ASSERT_NE(clear, nullptr);
    // Swap a blocker (in the way where it stands) with a covered cylinder: the covered one is now
    // in the way, the blocker out of it (the cylinders have one shape).
    int blocker = -1;
    for (planner::ConstraintId c : moves.front().preconditions) {
        if (auto* k =
                dynamic_cast<const CollisionFreeConstraint*>(&tp.problem->constraints().get(c)))
            blocker = k->object();
    }
    ASSERT_GE(blocker, 0);
    const int far = clear->objects().back();
    ASSERT_NE(far, blocker);
    const auto pv = [&](int o) { return d.layout().pose[static_cast<size_t>(o)]; };
    const planner::ValueId blockerPose = s[pv(blocker)], farPose = s[pv(far)];
    EXPECT_TRUE(clear->holds(s));
    s = s.apply({{pv(far), d.addPose(far, *d.pose(blocker, blockerPose))},
                 {pv(blocker), d.addPose(blocker, *d.pose(far, farPose))}});
    EXPECT_FALSE(clear->holds(s));
    EXPECT_EQ(clear->blockersIn(s), std::vector<int>{far});
    const auto away = sample(tp, clearId, s, 1);
    ASSERT_FALSE(away.empty());
    for (const planner::Action& a : away) {
        EXPECT_EQ(payloadOf(a).object, far) << a.name;
        EXPECT_TRUE(d.poseClearOf(clear->motion(), far, a.effects.back().value)) << a.name;
    }
}

TEST(ManipulationSampler, APlaceConfigurationIsItsOwnValueAndPicksFromThere) {
    // A Place configuration is not the value of the same joints with the hand empty (so no
    // empty-handed Move reaches it), and the object it put down can be picked again from it.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/examples/pick_place_panda.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationLayout& l = d.layout();
    const planner::State s = tp.problem->initialState();
    const auto first = firstGoalPlace(tp);
    ASSERT_TRUE(first.has_value());
    const auto& [place, q, object, g] = *first;
    ASSERT_EQ(d.tagsOf(q).size(), 1u);
    EXPECT_EQ(d.tagsOf(q).front().held, object);
    // After the Place, robot at q, hand empty, the object where the Place put it.
    planner::State after = s.apply({{l.config, q}});
    after = after.apply(place.effects);
    bool fromThere = false, emptyHanded = false;
    for (const planner::Action& pick : sample(tp, d.graspIs(g), after, 1)) {
        EXPECT_EQ(pick.actionTemplate, l.pick);
        fromThere = fromThere || pick.args[0] == q;
        emptyHanded = emptyHanded ||
                      (pick.args[0] != q && (d.config(pick.args[0]) - d.config(q)).norm() < 1e-12);
    }
    EXPECT_TRUE(fromThere);
    EXPECT_TRUE(emptyHanded);  // the same joints, hand-empty value: reached by Move
}

TEST(ManipulationSampler, MotionsInAnotherHandContextAreEstimates) {
    // A Place configuration of A, reached from a state with the hand empty: the MoveHolding there
    // cannot start in that state, so the sampler offers an estimate (docs/algorithm.md, choice
    // 17); from a state holding A with the Place's grasp it plans the real motion.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/examples/pick_place_panda.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationLayout& l = d.layout();
    const planner::Problem& p = *tp.problem;
    const planner::State s = p.initialState();
    const auto first = firstGoalPlace(tp);
    ASSERT_TRUE(first.has_value());
    const auto& [place, q, object, g] = *first;
    const planner::ConstraintId atQ = d.atConfig(q);

    const auto estimates = sample(tp, atQ, s, 1);
    ASSERT_EQ(estimates.size(), 1u);
    const planner::Action& e = estimates.front();
    EXPECT_TRUE(e.estimate);
    EXPECT_EQ(e.actionTemplate, l.moveHolding);
    EXPECT_NE(e.name.find("[estimate]"), std::string::npos) << e.name;
    EXPECT_TRUE(achieves(p, e, atQ, s));
    const planner::ConstraintId notIn = d.handNotIn(object, g);
    EXPECT_NE(std::find(e.preconditions.begin(), e.preconditions.end(), notIn),
              e.preconditions.end());
    for (planner::ConstraintId c : e.preconditions)
        EXPECT_FALSE(c == d.atConfig(s[l.config])) << "an estimate starts anywhere";
    // Its path is q's approach: it ends at q.
    EXPECT_LT((payloadOf(e).path.back() - d.config(q)).norm(), 1e-12);
    EXPECT_TRUE(p.constraints().holds(notIn, s));
    EXPECT_TRUE(p.constraints().holds(d.handNotIn(-1, planner::kNoId), s) == false);

    // Holding A with g where the robot is: the real motion from here.
    planner::State holding = s.apply({{l.holding, l.holdingObject[static_cast<size_t>(object)]},
                                      {l.grasp, g},
                                      {l.pose[static_cast<size_t>(object)],
                                       l.poseHeld[static_cast<size_t>(object)]}});
    EXPECT_FALSE(p.constraints().holds(notIn, holding));
    const auto real = sample(tp, atQ, holding, 1);
    ASSERT_EQ(real.size(), 1u);
    EXPECT_FALSE(real.front().estimate);
    EXPECT_EQ(real.front().actionTemplate, l.moveHolding);
    EXPECT_LT((payloadOf(real.front()).path.front() - d.config(s[l.config])).norm(), 1e-12);
    EXPECT_LT((payloadOf(real.front()).path.back() - d.config(q)).norm(), 1e-12);
    EXPECT_TRUE(pathClearOfFixtures(d.world(), payloadOf(real.front()).path,
                                    d.grasp(g).attachment()));
}

TEST(ManipulationSampler, RetreatsStayOnOneIkBranch) {
    // A retreat whose IK jumps to another branch (here joint 5 by 1.8 rad, from a side-grasp
    // placement in p3) swings the hand through the block just placed on every motion out of it.
    // A retreat moves no joint more than 0.3 rad per 2 cm step, or there is none.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/paper/p3_regrasp.json"));
    ManipulationDomain& d = *tp.domain;
    planner::Control control;
    Eigen::VectorXd trap(7);
    trap << 0.531538, 1.6127, -0.992968, -2.2209, -2.87, 1.27241, -1.22764;
    const auto& r = d.retreat(trap, control);
    if (!r.empty()) {
        EXPECT_LE((r[0] - trap).cwiseAbs().maxCoeff(), 4 * 0.3 + 1e-9);
        EXPECT_LE((r[1] - r[0]).cwiseAbs().maxCoeff(), 3 * 0.3 + 1e-9);
    }
    // Retreats of ordinary grasps exist and back the tool out 8 cm, then raise it 5 cm.
    int found = 0;
    const ManipulationWorld& w = d.world();
    const planner::State s = tp.problem->initialState();
    for (int o = 0; o < w.objectCount(); ++o) {
        for (const planner::Action& pick : sample(tp, d.holding(o), s, 1)) {
            const Eigen::VectorXd q = d.config(pick.args[0]);
            const auto& rq = d.retreat(q, control);
            if (rq.empty()) continue;
            ++found;
            const geometry::Pose t = w.toolPose(q), back = w.toolPose(rq[0]), up = w.toolPose(rq[1]);
            EXPECT_NEAR((back.translation() - t.translation()).norm(), 0.08, 1e-3) << pick.name;
            EXPECT_NEAR((up.translation() - back.translation()).z(), 0.05, 1e-3) << pick.name;
            // The same answer the second time (memoised, and deterministic in q).
            EXPECT_EQ(&d.retreat(q, control), &rq);
        }
    }
    EXPECT_GT(found, 0);
}

TEST(ManipulationSampler, APoseOnAnotherObjectIsNeverAPlaceTarget) {
    // p4: red starts on black. Putting red back at that pose is a Stack on black (with black's
    // pose as a condition), never a Place: a Place has no condition on the object below, so a
    // plan could put an object down on another's first pose after that one had moved, in mid-air.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/paper/p4_stacking.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationLayout& l = d.layout();
    const ManipulationWorld& w = d.world();
    const int red = w.objectIndex("red");
    const planner::State s = tp.problem->initialState();
    const planner::ValueId onBlack = s[l.pose[static_cast<size_t>(red)]];
    ASSERT_LT(w.supportUnder(red, *d.pose(red, onBlack)), 0);
    const planner::State holding =
        s.apply({{l.holding, l.holdingObject[static_cast<size_t>(red)]},
                 {l.grasp, d.graspsOf(red).front()},
                 {l.pose[static_cast<size_t>(red)], l.poseHeld[static_cast<size_t>(red)]}});
    const auto actions = sample(tp, d.poseIs(red, onBlack), holding, 3);
    for (const planner::Action& a : actions)
        EXPECT_NE(a.actionTemplate, l.place) << a.name << " puts red on black's pose as a Place";
}

TEST(ManipulationSampler, AnIkFailureIsRetriedOnlyWithMoreAttempts) {
    // Placements drawn at random get fewer IK restarts than picks; a target that failed with
    // few is solved again when a caller asks for more, never again with as many or fewer.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/paper/p3_regrasp.json"));
    ManipulationDomain& d = *tp.domain;
    const DomainCounters& c = d.counters();
    Rng rng(3);
    planner::Control control;
    geometry::Pose far = geometry::Pose::Identity();
    far.translation() = d.world().base().translation() + Eigen::Vector3d(3.0, 0.0, 0.5);
    const auto calls = [&] { return DomainCounters::get(c.ikCalls); };
    const auto before = calls();
    EXPECT_FALSE(d.solveIk(far, rng, control, 2).has_value());
    EXPECT_EQ(calls(), before + 1);
    EXPECT_FALSE(d.solveIk(far, rng, control, 2).has_value());  // cached
    EXPECT_FALSE(d.solveIk(far, rng, control, 1).has_value());  // cached, fewer asked
    EXPECT_EQ(calls(), before + 1);
    EXPECT_FALSE(d.solveIk(far, rng, control).has_value());  // all restarts: solved again
    EXPECT_EQ(calls(), before + 2);
    EXPECT_FALSE(d.solveIk(far, rng, control, 6).has_value());  // cached with 12
    EXPECT_EQ(calls(), before + 2);
    // A solution is cached whatever the attempts.
    const auto q = d.solveIk(d.world().toolPose(d.world().homeConfiguration()), rng, control, 1);
    ASSERT_TRUE(q.has_value());
    const auto n = calls();
    EXPECT_TRUE(d.solveIk(d.world().toolPose(d.world().homeConfiguration()), rng, control).has_value());
    EXPECT_EQ(calls(), n);
}

TEST(ManipulationSampler, PaperP3RegraspStepsAreEachFeasible) {
    // scenes/paper/p3_regrasp.json: green under a roof (side grasps only), its goal a walled bin
    // (top grasps only), blue in front of the slot. Each step of the regrasp has a sample.
    TabletopProblem tp = buildTabletopProblem(loadExample("scenes/paper/p3_regrasp.json"));
    ManipulationDomain& d = *tp.domain;
    const ManipulationWorld& w = d.world();
    const planner::State s = tp.problem->initialState();
    const int green = w.objectIndex("green");
    const auto isTop = [&](planner::ValueId g) {
        return d.grasp(g).toolInObject.linear().col(2).z() < -0.99;  // tool z points down
    };
    // 1. Where green stands only side grasps work, and blue blocks each of them (the Move there
    //    has blue as a blocker, or the pick's hand touches it).
    const auto picks = sample(tp, d.holding(green), s, 1);
    ASSERT_FALSE(picks.empty());
    for (const planner::Action& a : picks) EXPECT_FALSE(isTop(a.args[2])) << a.name;
    // 2. Into the bin only top grasps place it.
    planner::SamplerStats stats;
    const auto places = sample(tp, tp.problem->goal().front(), s, 40, &stats);
    ASSERT_FALSE(places.empty()) << "no place into the bin";
    for (const planner::Action& a : places) EXPECT_TRUE(isTop(a.args[2])) << a.name;
    // 3. A top grasp asked for where green stands yields picks from other poses (the regrasp's
    //    intermediate placement), each reachable by a grasp that works where green stands.
    planner::ValueId top = planner::kNoId;
    for (planner::ValueId g : d.graspsOf(green))
        if (isTop(g)) top = g;
    ASSERT_NE(top, planner::kNoId);
    const auto regrasps = sample(tp, d.graspIs(top), s, 3);
    ASSERT_FALSE(regrasps.empty()) << "no regrasp placement";
    for (const planner::Action& a : regrasps) {
        EXPECT_EQ(a.args[2], top);
        EXPECT_NE(a.args[3], s[d.layout().pose[static_cast<size_t>(green)]]) << a.name;
        // Not folded up against the arm's base (docs/manipulation.md, "Samplers").
        const auto p = d.pose(green, a.args[3]);
        ASSERT_TRUE(p.has_value());
        EXPECT_GE((p->translation() - w.base().translation()).head<2>().norm(), 0.3) << a.name;
    }
}

namespace {

// p3 at its start: green in its slot under the roof, blue in front of it. Green's Pick (the side
// grasp, the only one the roof leaves) and a configuration sampled for holding green with that
// grasp (a Place's: here the raised end of the Pick's retreat, out in the open).
struct RegraspStart {
    explicit RegraspStart(TabletopProblem p) : tp(std::move(p)) {}
    TabletopProblem tp;
    int green = -1, blue = -1;
    planner::Action pick;
    planner::ValueId placeConfig = planner::kNoId;
};

RegraspStart regraspStart() {
    RegraspStart r(buildTabletopProblem(loadExample("scenes/paper/p3_regrasp.json")));
    ManipulationDomain& d = *r.tp.domain;
    r.green = d.world().objectIndex("green");
    r.blue = d.world().objectIndex("blue");
    const planner::State s = r.tp.problem->initialState();
    const auto picks = sample(r.tp, d.holding(r.green), s, 1);
    if (picks.empty()) return r;
    r.pick = picks.front();
    planner::Control control;
    const auto& retreat = d.retreat(d.config(static_cast<planner::ValueId>(r.pick.args[0])), control);
    if (retreat.empty()) return r;
    r.placeConfig = d.addConfig(
        retreat.back(), ConfigTag{r.green, static_cast<planner::ValueId>(r.pick.args[2])});
    return r;
}

std::vector<planner::ConstraintId> collisionFreeOf(const planner::Problem& p,
                                                   const planner::Action& a, int object) {
    std::vector<planner::ConstraintId> out;
    for (planner::ConstraintId c : a.preconditions) {
        const auto* k = dynamic_cast<const CollisionFreeConstraint*>(&p.constraints().get(c));
        if (k && k->object() == object) out.push_back(c);
    }
    return out;
}

}  // namespace

TEST(ManipulationSampler, AnEstimateCarryingAnObjectStartsWithItsPick) {
    // An object set down out of the way of the hand coming in to a grasp but in the way of the
    // grasped object coming out blocks every motion once that object is picked, and cannot be
    // moved any more. So in a state that does not hold green, the estimate of a MoveHolding with green starts at
    // green's Pick where green stands and begins with that Pick's retreat, carrying green: blue,
    // in front of the slot, must be out of the way before the Pick.
    RegraspStart r = regraspStart();
    ASSERT_NE(r.pick.name, "");
    ASSERT_NE(r.placeConfig, planner::kNoId) << "no Place configuration with the side grasp";
    ManipulationDomain& d = *r.tp.domain;
    const planner::Problem& p = *r.tp.problem;
    const planner::State s = p.initialState();
    const auto estimates = sample(r.tp, d.atConfig(r.placeConfig), s, 1);
    ASSERT_EQ(estimates.size(), 1u);
    const planner::Action& e = estimates.front();
    EXPECT_TRUE(e.estimate);
    const planner::ValueId pickConfig = static_cast<planner::ValueId>(r.pick.args[0]);
    EXPECT_NE(std::find(e.preconditions.begin(), e.preconditions.end(), d.atConfig(pickConfig)),
              e.preconditions.end())
        << e.name;
    EXPECT_LT((payloadOf(e).path.front() - d.config(pickConfig)).norm(), 1e-12);
    EXPECT_LT((payloadOf(e).path.back() - d.config(r.placeConfig)).norm(), 1e-12);
    EXPECT_FALSE(collisionFreeOf(p, e, r.blue).empty()) << "blue is in green's way out";

    // The goal's Place (the top grasp, which the roof rules out where green stands) has no Pick
    // there: its estimate starts anywhere.
    const auto goal = firstGoalPlace(r.tp);
    ASSERT_TRUE(goal.has_value());
    ASSERT_EQ(goal->object, r.green);
    const auto fromAnywhere = sample(r.tp, d.atConfig(goal->q), s, 1);
    ASSERT_EQ(fromAnywhere.size(), 1u);
    EXPECT_NE(fromAnywhere.front().name.find("(*,"), std::string::npos) << fromAnywhere.front().name;
}

TEST(ManipulationSampler, ARelocationOutOfASweepUsesAGraspThatPicksTheObjectWhereItStands) {
    // A relocation whose placement uses a grasp that does not pick the object where it stands
    // makes every relaxed plan move the object twice (once to change the grasp): p3's blue, out
    // of green's sweeps, is placed only with grasps that pick it where it stands.
    RegraspStart r = regraspStart();
    ASSERT_NE(r.pick.name, "");
    ManipulationDomain& d = *r.tp.domain;
    const planner::Problem& p = *r.tp.problem;
    const planner::State s = p.initialState();
    const auto blocked = collisionFreeOf(p, r.pick, r.blue);
    ASSERT_FALSE(blocked.empty()) << "blue is in the way of green's Pick";
    std::set<std::int64_t> pickable;
    for (const planner::Action& a : sample(r.tp, d.holding(r.blue), s, 1))
        pickable.insert(a.args[2]);
    ASSERT_FALSE(pickable.empty());
    ASSERT_LT(pickable.size(), d.graspsOf(r.blue).size()) << "the test needs a grasp that fails";
    const auto places = sample(r.tp, blocked.front(), s, 3);
    ASSERT_FALSE(places.empty());
    for (const planner::Action& a : places) {
        EXPECT_EQ(a.actionTemplate, d.layout().place);
        EXPECT_TRUE(pickable.count(a.args[2])) << a.name;
        EXPECT_TRUE(achieves(p, a, blocked.front(), s)) << a.name;
    }
}

TEST(ManipulationSampler, ARelocationPrefersPosesClearOfTheOtherSweepsItMustClear) {
    // An object asked to clear several sweeps in one state (p3: blue, of the hand coming in to
    // green, the palm at green's grasp and green's way out) is placed out of all of them where it
    // can be: one move serves every condition. Here blue is asked to clear green's way out, then
    // to keep off the spot that first relocation chose (a sweep of a block held where that Place
    // leaves blue); asked for green's way out again, the relocation offers a new placement clear of
    // both instead of only the known one.
    RegraspStart r = regraspStart();
    ASSERT_NE(r.pick.name, "");
    ASSERT_NE(r.placeConfig, planner::kNoId);
    ManipulationDomain& d = *r.tp.domain;
    const planner::Problem& p = *r.tp.problem;
    const planner::State s = p.initialState();
    planner::StateSlot slot;  // the state's, across the calls
    const auto asked = [&] { return slot.get<StateNotes>().clearRequests[r.blue]; };
    const auto estimates = sample(r.tp, d.atConfig(r.placeConfig), s, 1, nullptr, 7, &slot);
    ASSERT_EQ(estimates.size(), 1u);
    const auto exit = collisionFreeOf(p, estimates.front(), r.blue);
    ASSERT_FALSE(exit.empty());
    const auto first = sample(r.tp, exit.front(), s, 1, nullptr, 7, &slot);
    ASSERT_FALSE(first.empty());
    const planner::Action& placed = first.front();
    ASSERT_EQ(placed.actionTemplate, d.layout().place);
    EXPECT_TRUE(achieves(p, placed, exit.front(), s));
    EXPECT_EQ(asked(),
              std::vector<int>{static_cast<const CollisionFreeConstraint&>(
                                   p.constraints().get(exit.front()))
                                   .motion()});

    MotionRecord spot;
    spot.path = {d.config(static_cast<planner::ValueId>(placed.args[0]))};
    // (green's shape in blue's place: a sweep never collides with the object it carries)
    spot.held = collision::Attachment{
        r.green, d.grasp(static_cast<planner::ValueId>(placed.args[2])).attachment().grasp};
    spot.sweeps.push_back(std::make_shared<const LazySweep>(d.worldPtr(), spot.path, spot.held));
    const int m = d.addMotion(std::move(spot), s);
    const planner::ConstraintId off = d.collisionFree(r.blue, m);
    EXPECT_FALSE(achieves(p, placed, off, s));
    sample(r.tp, off, s, 1, nullptr, 7, &slot);
    ASSERT_EQ(asked().size(), 2u);

    // The placements known by now (the first one, those out of the spot) are offered again,
    // those clear of both first.
    const auto again = sample(r.tp, exit.front(), s, 1, nullptr, 7, &slot);
    ASSERT_FALSE(again.empty());
    for (const planner::Action& a : again) EXPECT_TRUE(achieves(p, a, exit.front(), s)) << a.name;
    EXPECT_TRUE(achieves(p, again.front(), off, s)) << again.front().name;
}
