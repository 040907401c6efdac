#pragma once

#include "geometry/Pose.h"
#include "robot/RobotModel.h"
#include "robot/Tuning.h"

#include <Eigen/Core>

#include <functional>
#include <string>

namespace hbf {
class Rng;
}

namespace hbf::robot {

// What the tool frame must reach, in world coordinates.
struct IkTarget {
    enum class Kind {
        Pose,      // full 6D: position and orientation
        TopDown,   // position, tool z straight down, tool x at `yaw` about world z
        Position,  // position only (e.g. the disk pusher, whose orientation is fixed)
    };
    Kind kind = Kind::Pose;
    geometry::Pose pose =
        geometry::Pose::Identity();  // for TopDown, the rotation is derived from yaw
    double yaw = 0.0;
    // A parallel-jaw grasp is symmetric under a half turn about the approach axis: also accept
    // yaw + pi (TopDown) or the pose turned by pi about its own z (Pose).
    bool allowHalfTurn = false;

    static IkTarget fullPose(const geometry::Pose& pose, bool allowHalfTurn = false);
    static IkTarget topDown(const Eigen::Vector3d& position, double yaw,
                            bool allowHalfTurn = false);
    static IkTarget position(const Eigen::Vector3d& position);

    // The orientation a TopDown target asks for: Rz(yaw) * Rx(pi).
    static Eigen::Matrix3d topDownRotation(double yaw);
};

struct IkOptions {
    double positionTolerance = tuning::kIkPositionTolerance;  // metres
    // Radians, the angle of the residual rotation.
    double orientationTolerance = tuning::kIkOrientationTolerance;
    int maxIterations = tuning::kIkMaxIterations;  // per attempt
    int maxAttempts = tuning::kIkMaxAttempts;      // the seed first, then uniform random restarts
    // Levenberg-Marquardt style damping of the least-squares step: grows when a step fails, shrinks
    // when it succeeds, so the solver is Gauss-Newton far from singularities and gradient descent
    // near them (Nakamura & Hanafusa 1986; Wampler 1986).
    double initialDamping = tuning::kIkInitialDamping;
    double maxDamping = tuning::kIkMaxDamping;
    double maxStep = tuning::kIkMaxStep;  // largest change of one joint per iteration (rad or m)
    // Orientation error is weighted by this length (m per rad) in the least-squares step, so that a
    // radian counts like the reach of a hand, not like a metre.
    double orientationWeight = tuning::kIkOrientationWeight;
    // Polled at every iteration; returning true stops the solve with Status::Cancelled.
    std::function<bool()> cancel;
};

struct IkResult {
    enum class Status { Solved, NotConverged, Cancelled };
    Status status = Status::NotConverged;
    Eigen::VectorXd q;              // the solution, or the best configuration found
    double positionError = 0.0;     // of q
    double orientationError = 0.0;  // of q (0 for Position targets)
    int attempts = 0;
    int iterations = 0;  // summed over attempts

    bool solved() const { return status == Status::Solved; }
};

const char* toString(IkResult::Status status);

// Numerical inverse kinematics by damped least squares with joint limits (steps are projected on
// the limit box) and seeded random restarts. Deterministic: the same seed, target and Rng state
// give the same answer. For the floating gripper (prismatic x, y, z + yaw) and the pusher the same
// solver converges in 3-4 iterations because their kinematics are nearly linear.
class InverseKinematics {
  public:
    // Keeps a reference: `robot` must outlive the solver. solve() is const and may run on several
    // threads at once (each with its own Rng).
    explicit InverseKinematics(const RobotModel& robot, IkOptions options = {});

    // `seed` is tried first (use the current configuration to get a nearby solution); restarts
    // draw from `rng`. Throws std::invalid_argument on a seed of the wrong size or a non-finite
    // seed or target (misuse); every outcome of the search itself is a status.
    IkResult solve(const IkTarget& target, const geometry::Pose& base, const Eigen::VectorXd& seed,
                   Rng& rng) const;

    const IkOptions& options() const { return options_; }
    const RobotModel& robot() const { return robot_; }

  private:
    const RobotModel& robot_;
    IkOptions options_;
};

}  // namespace hbf::robot
