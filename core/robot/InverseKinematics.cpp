#include "robot/InverseKinematics.h"

#include "util/Random.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace hbf::robot {

namespace {

constexpr double kPi = std::numbers::pi;

// Rotation vector of r (axis times angle), robust near 0 and pi.
Eigen::Vector3d logMap(const Eigen::Matrix3d& r) {
    const Eigen::AngleAxisd aa(r);
    return aa.axis() * aa.angle();
}

struct Goal {
    Eigen::Vector3d position;
    Eigen::Matrix3d rotation[2];
    int rotations = 0;  // 0 for position-only targets
};

}  // namespace

IkTarget IkTarget::fullPose(const geometry::Pose& pose, bool allowHalfTurn) {
    IkTarget t;
    t.kind = Kind::Pose;
    t.pose = pose;
    t.allowHalfTurn = allowHalfTurn;
    return t;
}

IkTarget IkTarget::topDown(const Eigen::Vector3d& position, double yaw, bool allowHalfTurn) {
    IkTarget t;
    t.kind = Kind::TopDown;
    t.pose = geometry::Pose::Identity();
    t.pose.translation() = position;
    t.pose.linear() = topDownRotation(yaw);
    t.yaw = yaw;
    t.allowHalfTurn = allowHalfTurn;
    return t;
}

IkTarget IkTarget::position(const Eigen::Vector3d& position) {
    IkTarget t;
    t.kind = Kind::Position;
    t.pose = geometry::Pose::Identity();
    t.pose.translation() = position;
    return t;
}

Eigen::Matrix3d IkTarget::topDownRotation(double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

const char* toString(IkResult::Status status) {
    switch (status) {
        case IkResult::Status::Solved:
            return "solved";
        case IkResult::Status::NotConverged:
            return "not converged";
        case IkResult::Status::Cancelled:
            return "cancelled";
    }
    return "?";
}

InverseKinematics::InverseKinematics(const RobotModel& robot, IkOptions options)
    : robot_(robot), options_(std::move(options)) {
    if (options_.maxIterations < 1 || options_.maxAttempts < 1) {
        throw std::invalid_argument("IkOptions: maxIterations and maxAttempts must be at least 1");
    }
    if (!(options_.positionTolerance > 0) || !(options_.orientationTolerance > 0)) {
        throw std::invalid_argument("IkOptions: tolerances must be positive");
    }
}

namespace {

// One solve() call: the goal, the scratch sized once (the iterations allocate nothing), the best
// configuration so far, and the damped least-squares attempts that improve it.
class DampedLeastSquares {
  public:
    DampedLeastSquares(const RobotModel& robot, const IkOptions& options, const IkTarget& target,
                       const geometry::Pose& base)
        : robot_(robot),
          options_(options),
          base_(base),
          goal_(goalOf(target)),
          rows_(goal_.rotations > 0 ? 6 : 3),
          n_(robot.dof()),
          J_(6, n_),
          A_(rows_, rows_),
          e_(rows_),
          eTry_(rows_),
          y_(rows_),
          dq_(n_),
          q_(n_),
          qTry_(n_),
          Jw_(rows_, n_),
          ldlt_(rows_) {}

    IkResult solve(const Eigen::VectorXd& seed, Rng& rng) {
        best_.q = robot_.clampToLimits(seed);
        for (int attempt = 0; attempt < options_.maxAttempts; ++attempt) {
            best_.attempts = attempt + 1;
            if (attempt == 0) {
                q_ = best_.q;
            } else {
                q_ = robot_.randomConfiguration(rng);
            }
            if (runAttempt()) return best_;
        }
        best_.status = IkResult::Status::NotConverged;
        return best_;
    }

  private:
    static Goal goalOf(const IkTarget& target) {
        Goal goal;
        goal.position = target.pose.translation();
        if (target.kind != IkTarget::Kind::Position) {
            const Eigen::Matrix3d r = target.kind == IkTarget::Kind::TopDown
                                          ? IkTarget::topDownRotation(target.yaw)
                                          : Eigen::Matrix3d(target.pose.linear());
            goal.rotation[0] = r;
            goal.rotations = 1;
            if (target.allowHalfTurn) {
                goal.rotation[1] =
                    r * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
                goal.rotations = 2;
            }
        }
        return goal;
    }

    // Residual of a tool pose against the goal rotation which_; returns the weighted cost.
    double residual(const geometry::Pose& tool, Eigen::VectorXd& out, double& posErr,
                    double& rotErr) const {
        out.head<3>() = goal_.position - tool.translation();
        posErr = out.head<3>().norm();
        rotErr = 0.0;
        if (rows_ == 6) {
            const Eigen::Vector3d r = logMap(goal_.rotation[which_] * tool.linear().transpose());
            rotErr = r.norm();
            out.tail<3>() = options_.orientationWeight * r;
        }
        return out.squaredNorm();
    }

    bool converged() const {
        return posErr_ <= options_.positionTolerance && rotErr_ <= options_.orientationTolerance;
    }

    // Keeps the lowest-cost configuration seen; true (best = q, Solved) once q has converged.
    bool keepBest() {
        if (cost_ < bestCost_ || converged()) {
            bestCost_ = std::min(bestCost_, cost_);
            best_.q = q_;
            best_.positionError = posErr_;
            best_.orientationError = rotErr_;
        }
        if (!converged()) return false;
        best_.status = IkResult::Status::Solved;
        return true;
    }

    // One attempt from q_; true when the solve is over (solved or cancelled).
    bool runAttempt() {
        // Of the symmetric goal rotations, aim for the one nearer to where this attempt starts.
        which_ = 0;
        const geometry::Pose tool = robot_.toolPose(q_, base_);
        if (goal_.rotations == 2) {
            const double a0 =
                Eigen::AngleAxisd(goal_.rotation[0] * tool.linear().transpose()).angle();
            const double a1 =
                Eigen::AngleAxisd(goal_.rotation[1] * tool.linear().transpose()).angle();
            which_ = a1 < a0 ? 1 : 0;
        }
        cost_ = residual(tool, e_, posErr_, rotErr_);
        lambda_ = options_.initialDamping;
        stalls_ = 0;
        for (int it = 0; it < options_.maxIterations; ++it) {
            if (options_.cancel && options_.cancel()) {
                best_.status = IkResult::Status::Cancelled;
                return true;
            }
            if (keepBest()) return true;
            ++best_.iterations;
            robot_.toolJacobian(q_, base_, J_, poses_);
            Jw_.topRows<3>() = J_.topRows<3>();
            if (rows_ == 6) Jw_.bottomRows<3>() = options_.orientationWeight * J_.bottomRows<3>();
            if (!improve() || stalls_ >= tuning::kIkMaxStalls) break;
        }
        return keepBest();
    }

    // Raises the damping until a step lowers the cost (true) or passes the maximum (false: give
    // up on this start).
    bool improve() {
        while (lambda_ <= options_.maxDamping) {
            stepAvoidingLimits();
            const double largest = dq_.cwiseAbs().maxCoeff();
            if (largest > options_.maxStep) dq_ *= options_.maxStep / largest;
            qTry_ = q_ + dq_;
            robot_.clampToLimitsInPlace(qTry_);
            const geometry::Pose toolTry = robot_.toolPose(qTry_, base_);
            double pe = 0, re = 0;
            const double c = residual(toolTry, eTry_, pe, re);
            if (c < cost_) {
                const double gain = cost_ - c;
                q_ = qTry_;
                e_ = eTry_;
                cost_ = c;
                posErr_ = pe;
                rotErr_ = re;
                lambda_ = std::max(lambda_ * tuning::kIkDampingDecrease, tuning::kIkMinDamping);
                // Progress this small for several iterations means a local minimum or a limit.
                stalls_ = gain < tuning::kIkStallGain * cost_ ? stalls_ + 1 : 0;
                return true;
            }
            lambda_ *= tuning::kIkDampingIncrease;
        }
        return false;
    }

    // The damped least-squares step dq_ at damping lambda_. A joint resting on a limit that the
    // step would push further out is taken out of the Jacobian and the step recomputed:
    // projecting such a step would waste most of it, and near a solution on the boundary stall
    // convergence.
    void stepAvoidingLimits() {
        const Eigen::VectorXd& lower = robot_.lowerLimits();
        const Eigen::VectorXd& upper = robot_.upperLimits();
        for (int pass = 0; pass <= n_; ++pass) {
            A_.noalias() = Jw_ * Jw_.transpose();
            A_.diagonal().array() += lambda_ * lambda_;
            ldlt_.compute(A_);
            y_ = ldlt_.solve(e_);
            dq_.noalias() = Jw_.transpose() * y_;
            bool locked = false;
            for (int i = 0; i < n_; ++i) {
                if (robot_.isContinuous(i) || Jw_.col(i).isZero(0.0)) continue;
                const bool atLower = q_[i] <= lower[i] && dq_[i] < 0;
                const bool atUpper = q_[i] >= upper[i] && dq_[i] > 0;
                if (atLower || atUpper) {
                    Jw_.col(i).setZero();
                    locked = true;
                }
            }
            if (!locked) break;
        }
    }

    const RobotModel& robot_;
    const IkOptions& options_;
    const geometry::Pose& base_;
    const Goal goal_;
    const int rows_;
    const int n_;
    std::vector<geometry::Pose> poses_;
    RobotModel::Jacobian J_;
    Eigen::MatrixXd A_;
    Eigen::VectorXd e_, eTry_, y_, dq_, q_, qTry_;
    Eigen::MatrixXd Jw_;
    Eigen::LDLT<Eigen::MatrixXd> ldlt_;
    IkResult best_;
    double bestCost_ = std::numeric_limits<double>::infinity();
    // The current attempt: the goal rotation aimed for, the cost and errors of q_, the damping
    // and the stalls in a row.
    int which_ = 0;
    double cost_ = 0.0, posErr_ = 0.0, rotErr_ = 0.0;
    double lambda_ = 0.0;
    int stalls_ = 0;
};

}  // namespace

IkResult InverseKinematics::solve(const IkTarget& target, const geometry::Pose& base,
                                  const Eigen::VectorXd& seed, Rng& rng) const {
    const int n = robot_.dof();
    if (seed.size() != n) {
        throw std::invalid_argument("InverseKinematics: seed has " + std::to_string(seed.size()) +
                                    " entries, robot '" + robot_.name() + "' has " +
                                    std::to_string(n) + " joints");
    }
    if (!seed.allFinite()) {
        throw std::invalid_argument("InverseKinematics: seed has a non-finite entry");
    }
    if (!target.pose.matrix().allFinite() || !std::isfinite(target.yaw)) {
        throw std::invalid_argument("InverseKinematics: target has a non-finite entry");
    }
    DampedLeastSquares solver(robot_, options_, target, base);
    return solver.solve(seed, rng);
}

}  // namespace hbf::robot
