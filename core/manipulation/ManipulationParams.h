#pragma once

#include <cstdint>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

namespace hbf {
class ParamSet;
}

namespace hbf::manipulation {

// Every tuning number of the tabletop domain, in one place. The defaults are what the tests,
// `hbf plan` and `hbf bench` use; each field says its unit, its range and why it has its value.
// manipulationParamSpecs() declares them (dotted names, `manip.` prefix) and
// declareManipulationParams() puts them into a ParamSet (util/Params.h), through which front ends
// list and set them; a scene's `planner` block sets the two it knows (motion_resolution,
// samples_per_batch).
struct ManipulationParams {
    // --- motions ---
    // Joint-space distance between the motion planner's collision checks, m or rad (0.001..0.5).
    // Accepted paths are certified at a quarter of it; the validator checks 4x denser again.
    double motionResolution = 0.02;
    // Collision checks per RRT-Connect query (1..10^9): a count, not a clock, so the same seed
    // gives the same plan on a loaded machine.
    std::int64_t rrtCheckBudget = 100000;
    // Motions searched between one pair of configuration values in one hand context (1..100):
    // different states may need different detours around the movable objects.
    int motionsPerPair = 3;
    // The lift strategy raises every vertical prismatic joint this far above the higher end, m
    // (0..2): clear of the objects on the table.
    double liftHeight = 0.2;
    // A random via point moves each joint by up to this fraction of its range (0..1), a range
    // counted as at most viaRangeCap (rad or m, 0.1..100) for unbounded joints.
    double viaSpread = 0.25;
    double viaRangeCap = 4.0;
    // Random via points tried between two raised retreats (0..100), and between two ends (0..100).
    int retreatViaTries = 2;
    int viaTries = 3;

    // --- inverse kinematics ---
    // Restarts for a pick, an exact placement, a push (1..1000): the first from home, the others
    // random. Position-only IK (a robot that cannot grasp: the disk) converges from most seeds.
    int ikRestarts = 12;
    int ikPositionOnlyRestarts = 3;
    // Restarts for a placement drawn at random (1..1000): another draw replaces one that fails,
    // and such failures, each costing every restart, can be most of a crowded scene's IK.
    int ikPlaceRestarts = 8;
    // Damped least squares iterations per restart (1..10000).
    int ikIterations = 40;
    // Position (m) and orientation (rad) tolerance (1e-9..1e-2): an object placed at Pose(q, o, g)
    // must land on the sampled stable pose well inside the collision tolerance (0.1 mm).
    double ikTolerance = 1e-6;
    // The largest joint change between neighbouring IK steps of a retreat or a hand push, rad or m
    // (0.01..3.2): a larger one means the IK jumped to another branch, whose straight joint
    // segment would swing the hand through what it just released.
    double ikMaxJointStep = 0.3;

    // --- grasps ---
    // How far the fingertips reach below an object's top (top grasps) or into it from a side
    // (side grasps), m (0..0.2), at most half the object's height: clear of the support.
    double graspDepth = 0.025;
    // Angular step between the yaws of top grasps over a half turn, rad (0.01..3.15): boxes (a
    // quarter turn: along each pair of faces) and round objects (an eighth).
    double topGraspYawStep = std::numbers::pi / 2;
    double roundGraspYawStep = std::numbers::pi / 4;
    // Angular step between the directions of side and diagonal grasps around the object, rad
    // (0.01..6.29): a quarter turn, into each side of a box.
    double sideGraspYawStep = std::numbers::pi / 2;
    // How far a diagonal grasp's approach axis tilts down from the horizontal, rad (0.1..1.5).
    double diagonalGraspTilt = std::numbers::pi / 4;
    // Room kept between an object and the fingers when they close around it, m (0..0.05).
    double fingerClearance = 0.002;

    // --- approach / retreat ---
    // The tool backs out this far along its approach axis, then rises this far, m (0..0.5), in IK
    // steps of at most retreatStep (m, 0.001..0.1): the way a hand leaves a grasp (a side grasp
    // under a roof must slide out before it can rise).
    double retreatBack = 0.08;
    double retreatLift = 0.05;
    double retreatStep = 0.02;
    // IK tolerance of a retreat step, m and rad (1e-9..1e-2): looser than a grasp's, the hand only
    // has to move clear.
    double retreatTolerance = 1e-4;
    // How far the volume of an object being picked is raised to find what rests on it, m
    // (0.001..0.1): every other object must be clear of it.
    double pickLiftCheck = 0.01;

    // --- placements ---
    // New values accepted per fresh sampler call (1..10^6), and candidates drawn per accepted value
    // (1..10^4).
    int samplesPerBatch = 1;
    int triesPerSample = 12;
    // How far an object cleared out of a sweep, put down or regrasped is drawn from where it is, m
    // (0.01..10).
    double relocationRadius = 0.35;
    // Free placements keep this far from an articulated arm's base horizontally, m (0..2): the arm
    // reaches closer poses only folded up, and motions to and from them mostly need RRT-Connect.
    double minBaseDistance = 0.3;
    // The share of placements drawn axis-aligned (0..1): a box at an arbitrary yaw often does not
    // fit a narrow region (a 5 cm cube needs 7 cm at 45 degrees).
    double axisAlignedShare = 0.5;
    // A stacked object's centre is drawn within this fraction of the base's size around the base's
    // centre (0..0.5).
    double stackArea = 0.25;
    // Known pose values offered before new ones are drawn (0..100), per relocation and per regrasp.
    int knownPoses = 3;
    int regraspKnownPoses = 3;
    // A relocation out of a sweep prefers poses clear of up to this many other sweeps the object
    // was asked to clear in the same state (0..100).
    int otherSweeps = 8;
    // Placement scoring (PlacementGenerator::score): a relocation draws this many candidates that
    // pass the checks (1..100) and relocates the best first. A candidate's score is the number of
    // those other sweeps it lies in, plus reachWeight (1/m, 0..10) times its horizontal distance
    // from an articulated arm's base, minus clearanceWeight (1/m, 0..100) times its clearance from
    // the other objects, capped at clearanceCap (m, 0..1); lower is better.
    int placementPool = 6;
    double reachWeight = 0.0;
    double clearanceWeight = 0.0;
    double clearanceCap = 0.05;

    // --- pushes ---
    // Gap between the pusher and the object before a push, m (0..0.2).
    double pushStandoff = 0.01;
    // Gap kept at contact, m (0..0.01): touching without interpenetration (the collision world lets
    // bodies touch up to 0.1 mm).
    double pushContactGap = 0.001;
    // A hand push keeps the hand's lowest point this far above the object's bottom, m (0..0.1), and
    // places its IK waypoints this far apart along the push, m (0.001..0.2).
    double handPushClearance = 0.005;
    double handPushStep = 0.02;
};

// The declaration of one field: its name (dotted lower_snake, `manip.` prefix), unit, range,
// one line on what it does, and where it lives in the struct (its default is the struct's).
struct ManipulationParamSpec {
    std::string name;
    std::string unit;
    double min = 0.0;
    double max = 0.0;
    std::string description;
    std::variant<double ManipulationParams::*, int ManipulationParams::*,
                 std::int64_t ManipulationParams::*>
        field;
};

// Every field of ManipulationParams, declared once, in the struct's order.
const std::vector<ManipulationParamSpec>& manipulationParamSpecs();

// Declares every field into a parameter set, at its default (integer fields as integers).
void declareManipulationParams(ParamSet& params);

// The values of a parameter set that has the declarations (others at their defaults).
ManipulationParams manipulationParamsFrom(const ParamSet& params);

}  // namespace hbf::manipulation
