#pragma once

// The numbers that tune inverse kinematics, in one place: each with its unit and why it has its
// value. IkOptions takes its defaults from here; the rest are the damped least-squares schedule.

namespace hbf::robot::tuning {

// A solution is reached when the tool is this close to the target (m) ...
inline constexpr double kIkPositionTolerance = 1e-3;
// ... and the residual rotation's angle is at most this (rad): a millimetre and a milliradian are
// well inside what a grasp tolerates.
inline constexpr double kIkOrientationTolerance = 1e-3;
// Damped least-squares iterations per attempt (iterations). Convergence from a good start takes a
// handful; more iterations rarely rescue a bad start, a restart does.
inline constexpr int kIkMaxIterations = 30;
// Attempts per solve: the seed first, then uniform random restarts (attempts).
inline constexpr int kIkMaxAttempts = 30;
// Damping of the least-squares step at the start of an attempt (dimensionless). Small, so the
// solver starts as Gauss-Newton; it grows near singularities.
inline constexpr double kIkInitialDamping = 1e-3;
// An attempt gives up when no step lowers the cost with damping up to this (dimensionless): the
// step is then a vanishing gradient step.
inline constexpr double kIkMaxDamping = 10.0;
// The damping is multiplied by this after a failed step (dimensionless) ...
inline constexpr double kIkDampingIncrease = 4.0;
// ... and by this after a successful one (dimensionless), not below kIkMinDamping.
inline constexpr double kIkDampingDecrease = 0.3;
inline constexpr double kIkMinDamping = 1e-6;
// Largest change of one joint per iteration (rad or m): keeps a linearised step within the range
// where the linearisation holds.
inline constexpr double kIkMaxStep = 0.5;
// Orientation error is weighted by this length in the least-squares step (m per rad), so that a
// radian counts like the reach of a hand, not like a metre.
inline constexpr double kIkOrientationWeight = 0.3;
// A step that lowers the cost by less than this fraction of it counts as a stall (fraction) ...
inline constexpr double kIkStallGain = 1e-3;
// ... and this many stalls in a row end the attempt (steps): a local minimum or a joint limit,
// where a restart does better.
inline constexpr int kIkMaxStalls = 5;

}  // namespace hbf::robot::tuning
