#pragma once

#include <cstdint>

// The numbers that tune motion planning, in one place: each with its unit and why it has its
// value. MotionOptions takes its defaults from here.

namespace hbf::motion::tuning {

// Joint-space distance between consecutive collision checks along RRT-Connect's tree edges (rad or
// m, the robot's joint units). Coarse enough that an edge costs few checks; the returned path is
// certified at a finer density anyway (kCertifyFactor).
inline constexpr double kResolution = 0.02;

// Returned trajectories are checked kCertifyFactor times denser than kResolution (factor): the
// density at which the plan validator re-checks, so a path the planner returns is one the validator
// accepts.
inline constexpr int kCertifyFactor = 4;

// Work budget of one motion query (collision checks: tree extensions, shortcuts and certification
// together). A count rather than a clock, so a query ends at the same point on an idle and on a
// loaded machine; 200 000 checks are about 0.5-1 s of one core for the Panda, well past the point
// where a query that will succeed usually has.
inline constexpr std::int64_t kCheckBudget = 200000;

// Random shortcut attempts after the vertex-reduction passes (attempts): enough to straighten
// RRT-Connect's detours that vertex reduction leaves, cheap next to the search.
inline constexpr int kShortcutAttempts = 60;

// A joint value this far outside its limits still counts as within them (rad or m): round-off of
// configurations that were clamped to the limits.
inline constexpr double kLimitTolerance = 1e-9;

}  // namespace hbf::motion::tuning
