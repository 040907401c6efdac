#include "manipulation/ManipulationParams.h"

#include "util/Params.h"

#include <type_traits>

namespace hbf::manipulation {

namespace {

using P = ManipulationParams;

std::vector<ManipulationParamSpec> declare() {
    return {
        {"manip.motion.resolution", "m|rad", 0.001, 0.5,
         "joint-space distance between the motion planner's collision checks",
         &P::motionResolution},
        {"manip.motion.rrt_check_budget", "checks", 1, 1e9,
         "collision checks per RRT-Connect query (a count, not a clock: deterministic)",
         &P::rrtCheckBudget},
        {"manip.motion.per_pair", "motions", 1, 100,
         "motions searched between two configuration values in one hand context",
         &P::motionsPerPair},
        {"manip.motion.lift_height", "m", 0, 2,
         "how far the lift strategy raises vertical prismatic joints above the higher end",
         &P::liftHeight},
        {"manip.motion.via_spread", "", 0, 1,
         "a random via point moves each joint by up to this fraction of its range", &P::viaSpread},
        {"manip.motion.via_range_cap", "m|rad", 0.1, 100,
         "the joint range a via point's spread is taken of, at most", &P::viaRangeCap},
        {"manip.motion.retreat_via_tries", "tries", 0, 100,
         "random via points tried between two raised retreats", &P::retreatViaTries},
        {"manip.motion.via_tries", "tries", 0, 100, "random via points tried between two ends",
         &P::viaTries},
        {"manip.ik.restarts", "restarts", 1, 1000,
         "IK restarts for a pick, an exact placement or a push (the first from home)",
         &P::ikRestarts},
        {"manip.ik.position_only_restarts", "restarts", 1, 1000,
         "IK restarts of a robot that cannot grasp (position-only IK)", &P::ikPositionOnlyRestarts},
        {"manip.ik.place_restarts", "restarts", 1, 1000,
         "IK restarts for a placement drawn at random (another draw replaces a failure)",
         &P::ikPlaceRestarts},
        {"manip.ik.iterations", "iterations", 1, 10000,
         "damped least squares iterations per IK restart", &P::ikIterations},
        {"manip.ik.tolerance", "m|rad", 1e-9, 1e-2,
         "IK position and orientation tolerance (a placed object must land on its pose)",
         &P::ikTolerance},
        {"manip.ik.max_joint_step", "rad|m", 0.01, 3.2,
         "largest joint change between neighbouring IK steps of a retreat or a hand push",
         &P::ikMaxJointStep},
        {"manip.grasp.depth", "m", 0, 0.2,
         "how far the fingertips reach below an object's top or into its side", &P::graspDepth},
        {"manip.grasp.top_yaw_step", "rad", 0.01, 3.15,
         "angular step between the yaws of a box's top grasps over a half turn",
         &P::topGraspYawStep},
        {"manip.grasp.round_yaw_step", "rad", 0.01, 3.15,
         "angular step between the yaws of a round object's top grasps over a half turn",
         &P::roundGraspYawStep},
        {"manip.grasp.side_yaw_step", "rad", 0.01, 6.29,
         "angular step between side (and diagonal) grasp directions around the object",
         &P::sideGraspYawStep},
        {"manip.grasp.diagonal_tilt", "rad", 0.1, 1.5,
         "how far a diagonal grasp's approach axis tilts down from the horizontal",
         &P::diagonalGraspTilt},
        {"manip.grasp.finger_clearance", "m", 0, 0.05,
         "room kept between an object and the fingers closing around it", &P::fingerClearance},
        {"manip.retreat.back", "m", 0, 0.5,
         "how far the tool backs out of a grasp along its approach axis", &P::retreatBack},
        {"manip.retreat.lift", "m", 0, 0.5, "how far the tool rises after backing out",
         &P::retreatLift},
        {"manip.retreat.step", "m", 0.001, 0.1, "largest IK step of a retreat", &P::retreatStep},
        {"manip.retreat.tolerance", "m|rad", 1e-9, 1e-2, "IK tolerance of a retreat step",
         &P::retreatTolerance},
        {"manip.pick.lift_check", "m", 0.001, 0.1,
         "how far an object being picked is raised to find what rests on it", &P::pickLiftCheck},
        {"manip.samples.per_batch", "values", 1, 1e6, "new values accepted per fresh sampler call",
         &P::samplesPerBatch},
        {"manip.samples.tries_per_sample", "tries", 1, 1e4, "candidates drawn per accepted value",
         &P::triesPerSample},
        {"manip.placement.relocation_radius", "m", 0.01, 10,
         "how far a cleared-away, put-down or regrasped object is drawn from where it is",
         &P::relocationRadius},
        {"manip.placement.min_base_distance", "m", 0, 2,
         "free placements keep this far from an articulated arm's base", &P::minBaseDistance},
        {"manip.placement.axis_aligned_share", "", 0, 1,
         "the share of placements drawn axis-aligned", &P::axisAlignedShare},
        {"manip.placement.stack_area", "", 0, 0.5,
         "a stacked object's centre is drawn within this fraction of the base's size",
         &P::stackArea},
        {"manip.placement.known_poses", "values", 0, 100,
         "known pose values a relocation offers before drawing new ones", &P::knownPoses},
        {"manip.regrasp.known_poses", "values", 0, 100,
         "known pose values a regrasp offers before drawing new ones", &P::regraspKnownPoses},
        {"manip.placement.other_sweeps", "sweeps", 0, 100,
         "other sweeps (asked in the same state) a relocation prefers to clear too",
         &P::otherSweeps},
        {"manip.placement.pool", "candidates", 1, 100,
         "placements drawn and scored per relocation before the best is tried first",
         &P::placementPool},
        {"manip.placement.reach_weight", "1/m", 0, 10,
         "score per metre of a placement's horizontal distance from an arm's base",
         &P::reachWeight},
        {"manip.placement.clearance_weight", "1/m", 0, 100,
         "score taken off per metre of a placement's clearance from the other objects",
         &P::clearanceWeight},
        {"manip.placement.clearance_cap", "m", 0, 1,
         "clearance beyond this earns a placement no more score", &P::clearanceCap},
        {"manip.push.standoff", "m", 0, 0.2, "gap between the pusher and the object before a push",
         &P::pushStandoff},
        {"manip.push.contact_gap", "m", 0, 0.01,
         "gap kept at contact: touching without interpenetration", &P::pushContactGap},
        {"manip.push.hand_clearance", "m", 0, 0.1,
         "a hand push keeps the hand's lowest point this far above the object's bottom",
         &P::handPushClearance},
        {"manip.push.hand_step", "m", 0.001, 0.2, "distance between a hand push's IK waypoints",
         &P::handPushStep},
    };
}

}  // namespace

const std::vector<ManipulationParamSpec>& manipulationParamSpecs() {
    static const std::vector<ManipulationParamSpec> specs = declare();
    return specs;
}

void declareManipulationParams(ParamSet& params) {
    const ManipulationParams defaults;
    for (const ManipulationParamSpec& s : manipulationParamSpecs()) {
        const bool real = std::holds_alternative<double ManipulationParams::*>(s.field);
        const double value = std::visit(
            [&defaults](auto field) { return static_cast<double>(defaults.*field); }, s.field);
        params.declare(ParamSpec{s.name, real ? ParamType::Real : ParamType::Integer, s.unit, s.min,
                                 s.max, value, s.description});
    }
}

ManipulationParams manipulationParamsFrom(const ParamSet& params) {
    ManipulationParams out;
    for (const ManipulationParamSpec& s : manipulationParamSpecs()) {
        if (!params.find(s.name)) continue;
        std::visit(
            [&](auto field) {
                using T = std::remove_reference_t<decltype(out.*field)>;
                if constexpr (std::is_same_v<T, double>)
                    out.*field = params.real(s.name);
                else
                    out.*field = static_cast<T>(params.integer(s.name));
            },
            s.field);
    }
    return out;
}

}  // namespace hbf::manipulation
