#pragma once

#include "collision/SweptVolume.h"
#include "manipulation/ApproachRetreat.h"
#include "manipulation/DomainCounters.h"
#include "manipulation/LazySweep.h"
#include "manipulation/ManipulationLayout.h"
#include "manipulation/ManipulationWorld.h"
#include "planner/model/Problem.h"

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <vector>

namespace hbf {
class Rng;
}
namespace hbf::planner {
class Control;
}

namespace hbf::manipulation {

// A grasp of one object: where the tool frame sits in the object's frame. The held object's pose
// is then tool pose * attachment().grasp (Pose(q, o, g) of docs/manipulation.md).
struct GraspInfo {
    int object = -1;
    geometry::Pose toolInObject = geometry::Pose::Identity();
    collision::Attachment attachment() const { return {object, toolInObject.inverse()}; }
};

// The hand context a configuration value was sampled for: a Pick or a push start (hand empty,
// held = -1) or a Place (holding `held` with `grasp`). The motion sampler for `q = v` plans Move or
// MoveHolding accordingly.
struct ConfigTag {
    int held = -1;
    planner::ValueId grasp = planner::kNoId;
    bool operator==(const ConfigTag&) const = default;
};

// A motion found for an action, with the volumes it sweeps (one per phase: a push first closes the
// gap with the hand empty, then carries the object). CollisionFree(o, τ) and SweepClear(τ)
// constraints refer to it.
struct MotionRecord {
    std::vector<Eigen::VectorXd> path;
    std::optional<collision::Attachment> held;
    std::vector<std::shared_ptr<const LazySweep>> sweeps;
    // The object the motion carries or pushes (never its own obstacle); -1 for none.
    int moved = -1;
    // Set by addMotion: the objects the motion sweeps through where they stand in the state it was
    // sampled for. Each gets its own CollisionFree(o, τ) precondition (the backward search learns
    // that o must move); every other object is covered by one SweepClear(τ) (docs/manipulation.md,
    // "Collision conditions").
    std::vector<int> blockers;
};

// The tabletop domain of one problem: it declares the variables and templates into a Problem,
// interns the domain's values and constraints, and holds what the samplers share (grasps, the
// hand context of sampled configurations, motions, an IK cache). One per Problem; the Problem's
// samplers and constraints keep it alive.
// What the domain notes about one forward state, kept in the planner's slot for that state
// (SamplerContext::stateData). clearRequests: per object, the motions it has been asked to keep
// clear of (by CollisionFree(o, m) and SweepClear(m) relocations) in the state's growths, oldest
// first; a relocation drawn for one of them prefers poses clear of the others, so that one
// placement gets the object out of every way at once.
struct StateNotes {
    std::map<int, std::vector<int>> clearRequests;
};

class ManipulationDomain : public std::enable_shared_from_this<ManipulationDomain> {
  public:
    ManipulationDomain(std::shared_ptr<const ManipulationWorld> world, planner::Problem& problem);

    const ManipulationWorld& world() const { return *world_; }
    std::shared_ptr<const ManipulationWorld> worldPtr() const { return world_; }
    const ManipulationLayout& layout() const { return layout_; }
    planner::Problem& problem() { return problem_; }
    const planner::Problem& problem() const { return problem_; }
    // Work counters (IK, motion searches); shared so the problem can report them after a run.
    DomainCounters& counters() const { return *counters_; }
    std::shared_ptr<const DomainCounters> countersPtr() const { return counters_; }

    // --- values ---
    static std::vector<double> poseData(const geometry::Pose& pose);
    static geometry::Pose poseFromData(const std::vector<double>& data);
    planner::ValueId addConfig(const Eigen::VectorXd& q, const ConfigTag& tag);
    Eigen::VectorXd config(planner::ValueId q) const;
    const std::vector<ConfigTag>& tagsOf(planner::ValueId q) const;
    planner::ValueId addPose(int object, const geometry::Pose& pose);
    // nullopt for the "held" value.
    std::optional<geometry::Pose> pose(int object, planner::ValueId value) const;
    const GraspInfo& grasp(planner::ValueId g) const { return grasps_.at(g); }
    const std::vector<planner::ValueId>& graspsOf(int object) const {
        return graspsOf_.at(static_cast<size_t>(object));
    }
    // The object held in a state (-1 when none).
    int heldObject(const planner::State& s) const;

    // --- constraints ---
    planner::ConstraintId atConfig(planner::ValueId q) {
        return problem_.constraints().equality(layout_.config, q);
    }
    planner::ConstraintId handEmpty() {
        return problem_.constraints().equality(layout_.holding, layout_.holdingNone);
    }
    planner::ConstraintId holding(int object);
    planner::ConstraintId graspIs(planner::ValueId g) {
        return problem_.constraints().equality(layout_.grasp, g);
    }
    planner::ConstraintId poseIs(int object, planner::ValueId p);
    planner::ConstraintId inRegion(int object, int region);
    planner::ConstraintId onFixture(int object, int fixture);
    planner::ConstraintId onObject(int object, int base);
    planner::ConstraintId collisionFree(int object, int motion);
    // Every object but the motion's moved one and its blockers is clear of the motion's sweep.
    planner::ConstraintId sweepClear(int motion);
    // The preconditions that make a motion collision-free: CollisionFree(o, τ) for each blocker,
    // then SweepClear(τ) when any other object is left (none for a one-object world).
    std::vector<planner::ConstraintId> clearance(int motion);
    // HandNotIn(object, grasp); object -1: the hand is not empty (HandContextConstraint.h).
    planner::ConstraintId handNotIn(int object, planner::ValueId grasp);
    planner::ConstraintId attribute(const std::vector<planner::VarId>& vars, int object) {
        return problem_.constraints().equality(vars.at(static_cast<size_t>(object)), layout_.yes);
    }

    // --- caches ---
    // Records a motion sampled for state s; its blockers are the objects (but `moved`) whose pose
    // in s touches one of its sweeps.
    // `clearIn`: objects the motion's path was already checked free of where they stand in s, at
    // the sweep's samples (searchMotion's candidates), recorded as clear without testing again.
    int addMotion(MotionRecord record, const planner::State& s, std::span<const int> clearIn = {});
    // Whether object o at pose value v is clear of motion m's sweeps (memoised; the "held" value
    // is clear: a held object moves with the hand).
    bool poseClearOf(int motion, int object, planner::ValueId v) const;
    // The same for a pose that has no value (yet): tested, not memoised.
    bool poseClearOf(int motion, int object, const geometry::Pose& p) const;
    const MotionRecord& motion(int id) const { return motions_.at(static_cast<size_t>(id)); }
    int motionCount() const { return static_cast<int>(motions_.size()); }
    // Motions already found between two configuration values in a hand context (reuse, §3).
    const std::vector<int>& motionsBetween(planner::ValueId from, planner::ValueId to,
                                           const ConfigTag& tag) const;
    void rememberMotion(planner::ValueId from, planner::ValueId to, const ConfigTag& tag,
                        int motion);
    // IK for a tool pose, cached by the pose's exact coordinates: a configuration, or nullopt when
    // none was found (also cached: the same target is not retried with as many attempts or
    // fewer). `attempts` (0: the world's IK setting, manip.ik.restarts) bounds the random restarts;
    // a failure cached with fewer attempts than a later call asks for is solved again.
    std::optional<Eigen::VectorXd> solveIk(const geometry::Pose& tool, Rng& rng,
                                           const planner::Control& control, int attempts = 0);

    // The retreat of configuration q (ApproachRetreat; not for a robot that cannot grasp): the
    // way a hand leaves or enters a grasp; the motion strategies' detours and the motion estimates
    // start or end with it. {backed out, raised}, or empty when IK finds none.
    const std::vector<Eigen::VectorXd>& retreat(const Eigen::VectorXd& q,
                                                const planner::Control& control) {
        return retreat_.of(q, control);
    }

    // The configuration that picks an object at one of its pose values with one grasp, once it
    // has been looked for (ManipulationSamplers' pickConfiguration): config is kNoId and
    // `rejected` says why when there is none. Keyed by (object, pose value, grasp).
    struct PickConfig {
        planner::ValueId config = planner::kNoId;
        std::string rejected;
    };
    std::map<std::tuple<int, planner::ValueId, planner::ValueId>, PickConfig>& pickConfigs() {
        return pickConfigs_;
    }

  private:
    void declare();

    std::shared_ptr<const ManipulationWorld> world_;
    planner::Problem& problem_;
    ManipulationLayout layout_;
    std::map<planner::ValueId, std::vector<ConfigTag>> tags_;
    std::map<planner::ValueId, GraspInfo> grasps_;
    std::vector<std::vector<planner::ValueId>> graspsOf_;
    std::vector<MotionRecord> motions_;
    // poseClearOf's answers, per motion * objectCount + object, per pose value: -1 unknown, 0, 1.
    mutable std::vector<std::vector<std::int8_t>> clearMemo_;
    std::map<std::tuple<planner::ValueId, planner::ValueId, int, planner::ValueId>,
             std::vector<int>>
        motionIndex_;
    struct IkEntry {
        std::optional<Eigen::VectorXd> q;
        int attempts = 0;  // the restarts the answer was found (or not found) with
    };
    std::map<std::vector<double>, IkEntry> ik_;
    std::map<std::tuple<int, planner::ValueId, planner::ValueId>, PickConfig> pickConfigs_;
    std::shared_ptr<DomainCounters> counters_ = std::make_shared<DomainCounters>();
    ApproachRetreat retreat_{world_, counters_};
};

}  // namespace hbf::manipulation
