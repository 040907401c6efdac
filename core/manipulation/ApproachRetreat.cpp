#include "manipulation/ApproachRetreat.h"

#include "manipulation/DomainCounters.h"
#include "manipulation/ManipulationWorld.h"
#include "planner/Control.h"
#include "util/Random.h"

#include <optional>

namespace hbf::manipulation {

ApproachRetreat::ApproachRetreat(std::shared_ptr<const ManipulationWorld> world,
                                 std::shared_ptr<DomainCounters> counters)
    : world_(std::move(world)), counters_(std::move(counters)) {}

const std::vector<Eigen::VectorXd>& ApproachRetreat::of(const Eigen::VectorXd& q,
                                                        const planner::Control& control) {
    std::vector<double> key(q.data(), q.data() + q.size());
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    const ManipulationWorld& w = *world_;
    robot::IkOptions o = w.ik().options();
    o.maxAttempts = 1;  // from the seed only: no random restarts, no use of the run's generator
    o.positionTolerance = o.orientationTolerance = 1e-4;
    o.cancel = [&control] { return control.shouldStop(); };
    const robot::InverseKinematics solver(w.robot(), o);
    Rng unused(0);
    bool cancelled = false;
    auto solveNear = [&](const geometry::Pose& t,
                         const Eigen::VectorXd& seed) -> std::optional<Eigen::VectorXd> {
        counters_->add(counters_->ikCalls);
        const robot::IkResult r =
            solver.solve(robot::IkTarget::fullPose(t), w.base(), seed, unused);
        if (r.status == robot::IkResult::Status::Cancelled) cancelled = true;
        if (!r.solved()) return std::nullopt;
        return r.q;
    };
    // A joint that jumps more than this between neighbouring steps means another IK branch.
    constexpr double kRetreatMaxJointStep = 0.3;
    std::vector<Eigen::VectorXd> out;
    Eigen::VectorXd at = q;
    auto move = [&](const Eigen::Vector3d& by, int steps) {
        geometry::Pose t = w.toolPose(at);
        for (int k = 0; k < steps; ++k) {
            t.translation() += by / steps;
            const auto next = solveNear(t, at);
            if (!next || (*next - at).cwiseAbs().maxCoeff() > kRetreatMaxJointStep) return false;
            at = *next;
        }
        return true;
    };
    const Eigen::Vector3d back = -0.08 * w.toolPose(q).linear().col(2);
    if (move(back, 4)) {
        const Eigen::VectorXd backedOut = at;
        if (move(Eigen::Vector3d(0, 0, 0.05), 3)) out = {backedOut, at};
    }
    static const std::vector<Eigen::VectorXd> kNone;
    if (cancelled) return kNone;  // not memoised: the next call tries again
    return memo_.emplace(std::move(key), std::move(out)).first->second;
}

}  // namespace hbf::manipulation
