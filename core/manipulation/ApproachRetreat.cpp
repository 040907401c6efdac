#include "manipulation/ApproachRetreat.h"

#include "manipulation/DomainCounters.h"
#include "manipulation/ManipulationWorld.h"
#include "planner/model/Control.h"
#include "util/Random.h"

#include <algorithm>
#include <cmath>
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
    const ManipulationParams& pm = w.params();
    o.positionTolerance = o.orientationTolerance = pm.retreatTolerance;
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
    std::vector<Eigen::VectorXd> out;
    Eigen::VectorXd at = q;
    // In steps of at most retreatStep (the round-off of an exact multiple is not a step more).
    auto move = [&](const Eigen::Vector3d& by, double length) {
        const int steps = std::max(1, static_cast<int>(std::ceil(length / pm.retreatStep - 1e-9)));
        geometry::Pose t = w.toolPose(at);
        for (int k = 0; k < steps; ++k) {
            t.translation() += by / steps;
            const auto next = solveNear(t, at);
            if (!next || (*next - at).cwiseAbs().maxCoeff() > pm.ikMaxJointStep) return false;
            at = *next;
        }
        return true;
    };
    const Eigen::Vector3d back = -pm.retreatBack * w.toolPose(q).linear().col(2);
    if (move(back, pm.retreatBack)) {
        const Eigen::VectorXd backedOut = at;
        if (move(Eigen::Vector3d(0, 0, pm.retreatLift), pm.retreatLift)) out = {backedOut, at};
    }
    static const std::vector<Eigen::VectorXd> kNone;
    if (cancelled) return kNone;  // not memoised: the next call tries again
    return memo_.emplace(std::move(key), std::move(out)).first->second;
}

}  // namespace hbf::manipulation
