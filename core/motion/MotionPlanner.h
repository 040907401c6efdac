#pragma once

#include "collision/CollisionWorld.h"
#include "motion/Trajectory.h"
#include "motion/Tuning.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace hbf {
class Rng;
}

namespace hbf::motion {

enum class MotionStatus { Solved, InvalidStart, InvalidGoal, Timeout, Cancelled };

const char* toString(MotionStatus status);

struct MotionOptions {
    // Joint-space (Euclidean) distance between consecutive collision checks along RRT-Connect's
    // tree edges, in the robot's joint units (radians, metres).
    double resolution = tuning::kResolution;
    // Returned trajectories are certified at resolution / certifyFactor — the density at which the
    // plan validator re-checks (4× denser) — since a path checked only at `resolution` can graze an
    // obstacle corner between two samples. Shortcuts are checked at this density too. Build swept
    // volumes at certifiedResolution() so CollisionFree sees the same samples the validator does.
    int certifyFactor = tuning::kCertifyFactor;
    // Work budget for one query, in collision checks (RRT-Connect's tree extensions, shortcuts and
    // certification together); 0: unlimited. A count, not a clock, so a query ends at the same
    // point on an idle and on a loaded machine and the same seed gives the same result
    // (docs/architecture.md, "Determinism"). The default (motion/Tuning.h) is about 0.5-1 s of
    // one core for the Panda.
    std::int64_t checkBudget = tuning::kCheckBudget;
    // Optional wall-clock cap for one query, seconds; 0: none (the default). A cap that is reached
    // makes the result depend on the machine's load — keep it off where determinism matters and
    // stop a query from outside through the cancel callback instead.
    double timeBudget = 0.0;
    // RRT-Connect's extension step in joint-space distance; 0: OMPL's default (a fifth of the
    // joint-space diagonal).
    double range = 0.0;
    // Random shortcut attempts after the vertex-reduction passes; 0 disables shortcutting.
    int shortcutAttempts = tuning::kShortcutAttempts;
    bool simplify = true;
};

struct MotionRequest {
    Eigen::VectorXd start, goal;
    std::optional<collision::Attachment> held;  // hand empty when absent
};

struct MotionStats {
    double seconds = 0.0;          // whole query
    double planSeconds = 0.0;      // RRT-Connect
    double simplifySeconds = 0.0;  // shortcutting
    std::int64_t collisionChecks = 0;
    int attempts = 0;      // RRT-Connect runs (a run whose path fails certification is repeated)
    int rawWaypoints = 0;  // before simplification
    double rawLength = 0.0;
    bool direct = false;  // the straight segment start-goal was valid: no search needed
};

struct MotionResult {
    MotionStatus status = MotionStatus::Timeout;
    Trajectory trajectory;  // start ... goal, when solved
    MotionStats stats;
    std::string message;  // why it failed (names the bodies in collision), empty when solved
    bool solved() const { return status == MotionStatus::Solved; }
};

// Joint-space motion planning with OMPL's RRT-Connect against the world's fixtures (and the
// robot's self-collision), hand empty or holding an object: movable objects are deliberately
// ignored — they enter the search as CollisionFree constraints on the motion's swept volume
// (docs/collision-and-motion.md). Deterministic: every random number comes from the hbf::Rng
// passed to plan() (OMPL's own generators are never drawn from), so the same seed gives the
// same trajectory.
// plan() is const and builds its OMPL problem per call, so queries may run in parallel.
class MotionPlanner {
  public:
    explicit MotionPlanner(const collision::CollisionWorld& world, MotionOptions options = {});

    const MotionOptions& options() const { return options_; }
    double certifiedResolution() const { return options_.resolution / options_.certifyFactor; }
    const collision::CollisionWorld& world() const { return world_; }

    // Plans start -> goal. `cancel` is polled between tree extensions and shortcut checks (it, the
    // check budget and the optional time cap stop a query within a few milliseconds); a cancelled
    // query returns MotionStatus::Cancelled, a query that spent its budget MotionStatus::Timeout.
    // Advances `rng` by one step (fork).
    MotionResult plan(const MotionRequest& request, Rng& rng,
                      const std::function<bool()>& cancel = {}) const;

    // Whether the configuration is collision-free against fixtures and itself.
    bool isValid(const Eigen::VectorXd& q,
                 const std::optional<collision::Attachment>& held = {}) const;
    // Discrete check of a straight joint-space segment at `resolution` (default: the certified
    // resolution), endpoints included.
    bool isSegmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                        const std::optional<collision::Attachment>& held = {},
                        double resolution = 0.0) const;
    bool isTrajectoryValid(const Trajectory& trajectory,
                           const std::optional<collision::Attachment>& held = {},
                           double resolution = 0.0) const;

  private:
    const collision::CollisionWorld& world_;
    MotionOptions options_;
};

}  // namespace hbf::motion
