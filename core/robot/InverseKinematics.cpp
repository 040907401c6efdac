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
    const int rows = goal.rotations > 0 ? 6 : 3;
    const Eigen::VectorXd& lower = robot_.lowerLimits();
    const Eigen::VectorXd& upper = robot_.upperLimits();
    const double w = options_.orientationWeight;

    // Scratch, sized once per solve: the iterations allocate nothing.
    std::vector<geometry::Pose> poses;
    RobotModel::Jacobian J(6, n);
    Eigen::MatrixXd A(rows, rows);
    Eigen::VectorXd e(rows), eTry(rows), y(rows), dq(n), q(n), qTry(n);
    Eigen::MatrixXd Jw(rows, n);
    Eigen::LDLT<Eigen::MatrixXd> ldlt(rows);

    IkResult best;
    best.q = robot_.clampToLimits(seed);
    double bestCost = std::numeric_limits<double>::infinity();

    // Residual of a tool pose against the goal rotation `which`; returns the weighted cost.
    auto residual = [&](const geometry::Pose& tool, int which, Eigen::VectorXd& out, double& posErr,
                        double& rotErr) {
        out.head<3>() = goal.position - tool.translation();
        posErr = out.head<3>().norm();
        rotErr = 0.0;
        if (rows == 6) {
            const Eigen::Vector3d r = logMap(goal.rotation[which] * tool.linear().transpose());
            rotErr = r.norm();
            out.tail<3>() = w * r;
        }
        return out.squaredNorm();
    };
    auto converged = [&](double posErr, double rotErr) {
        return posErr <= options_.positionTolerance && rotErr <= options_.orientationTolerance;
    };

    for (int attempt = 0; attempt < options_.maxAttempts; ++attempt) {
        best.attempts = attempt + 1;
        if (attempt == 0) {
            q = best.q;
        } else {
            q = robot_.randomConfiguration(rng);
        }
        // Of the symmetric goal rotations, aim for the one nearer to where this attempt starts.
        int which = 0;
        geometry::Pose tool = robot_.toolPose(q, base);
        if (goal.rotations == 2) {
            const double a0 =
                Eigen::AngleAxisd(goal.rotation[0] * tool.linear().transpose()).angle();
            const double a1 =
                Eigen::AngleAxisd(goal.rotation[1] * tool.linear().transpose()).angle();
            which = a1 < a0 ? 1 : 0;
        }
        double posErr = 0, rotErr = 0;
        double cost = residual(tool, which, e, posErr, rotErr);
        double lambda = options_.initialDamping;
        int stalls = 0;
        // Keeps the lowest-cost configuration seen; true (best = q, Solved) once q has converged.
        const auto keepBest = [&]() {
            if (cost < bestCost || converged(posErr, rotErr)) {
                bestCost = std::min(bestCost, cost);
                best.q = q;
                best.positionError = posErr;
                best.orientationError = rotErr;
            }
            if (!converged(posErr, rotErr)) return false;
            best.status = IkResult::Status::Solved;
            return true;
        };
        for (int it = 0; it < options_.maxIterations; ++it) {
            if (options_.cancel && options_.cancel()) {
                best.status = IkResult::Status::Cancelled;
                return best;
            }
            if (keepBest()) return best;
            ++best.iterations;
            robot_.toolJacobian(q, base, J, poses);
            Jw.topRows<3>() = J.topRows<3>();
            if (rows == 6) Jw.bottomRows<3>() = w * J.bottomRows<3>();
            // Inner loop: raise the damping until a step lowers the cost (or give up on this
            // start).
            bool improved = false;
            while (lambda <= options_.maxDamping) {
                // A joint resting on a limit that the step would push further out is taken out
                // of the Jacobian and the step recomputed: projecting such a step would waste
                // most of it, and near a solution on the boundary stall convergence.
                for (int pass = 0; pass <= n; ++pass) {
                    A.noalias() = Jw * Jw.transpose();
                    A.diagonal().array() += lambda * lambda;
                    ldlt.compute(A);
                    y = ldlt.solve(e);
                    dq.noalias() = Jw.transpose() * y;
                    bool locked = false;
                    for (int i = 0; i < n; ++i) {
                        if (robot_.isContinuous(i) || Jw.col(i).isZero(0.0)) continue;
                        const bool atLower = q[i] <= lower[i] && dq[i] < 0;
                        const bool atUpper = q[i] >= upper[i] && dq[i] > 0;
                        if (atLower || atUpper) {
                            Jw.col(i).setZero();
                            locked = true;
                        }
                    }
                    if (!locked) break;
                }
                const double largest = dq.cwiseAbs().maxCoeff();
                if (largest > options_.maxStep) dq *= options_.maxStep / largest;
                qTry = q + dq;
                robot_.clampToLimitsInPlace(qTry);
                const geometry::Pose toolTry = robot_.toolPose(qTry, base);
                double pe = 0, re = 0;
                const double c = residual(toolTry, which, eTry, pe, re);
                if (c < cost) {
                    const double gain = cost - c;
                    q = qTry;
                    e = eTry;
                    cost = c;
                    posErr = pe;
                    rotErr = re;
                    lambda = std::max(lambda * 0.3, 1e-6);
                    improved = true;
                    // Progress this small for several iterations means a local minimum or a limit.
                    stalls = gain < 1e-3 * cost ? stalls + 1 : 0;
                    break;
                }
                lambda *= 4.0;
            }
            if (!improved || stalls >= 5) break;
        }
        if (keepBest()) return best;
    }
    best.status = IkResult::Status::NotConverged;
    return best;
}

}  // namespace hbf::robot
