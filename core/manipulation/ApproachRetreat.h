#pragma once

#include <Eigen/Core>

#include <map>
#include <memory>
#include <vector>

namespace hbf::planner {
class Control;
}

namespace hbf::manipulation {

class ManipulationWorld;
struct DomainCounters;

// The approach/retreat stage: how a hand leaves (or, reversed, enters) a grasp. From configuration
// q the tool backs out along its approach axis (manip.retreat.back), then rises
// (manip.retreat.lift), in IK steps each seeded from the one
// before (one attempt each, so deterministic in q), on one IK branch (no joint moves more than a
// bound between steps: the straight joint segment between two solutions on different branches
// swings the hand through what it just released). The result is {backed out, raised}, or empty
// when IK finds no such chain; memoised by q's joint values (every motion from one configuration
// needs the same).
class ApproachRetreat {
  public:
    ApproachRetreat(std::shared_ptr<const ManipulationWorld> world,
                    std::shared_ptr<DomainCounters> counters);

    const std::vector<Eigen::VectorXd>& of(const Eigen::VectorXd& q,
                                           const planner::Control& control);

  private:
    std::shared_ptr<const ManipulationWorld> world_;
    std::shared_ptr<DomainCounters> counters_;
    std::map<std::vector<double>, std::vector<Eigen::VectorXd>> memo_;
};

}  // namespace hbf::manipulation
