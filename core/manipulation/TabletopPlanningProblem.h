#pragma once

#include "manipulation/DomainCounters.h"
#include "planner/model/Problem.h"

#include <memory>

namespace hbf::manipulation {

class ManipulationWorld;

// The planner's problem for a tabletop scene: a planner::Problem that also reports the domain's
// work counters (collision checks, IK calls, motion searches and the seconds they took) for
// `hbf bench`. buildTabletopProblem makes it and attaches the counters once the domain exists.
class TabletopPlanningProblem final : public planner::Problem {
  public:
    void attach(std::shared_ptr<const ManipulationWorld> world,
                std::shared_ptr<const DomainCounters> counters);

    // collision_checks, motion_planning_s, ik_calls, motion_queries, rrt_queries: totals since the
    // problem was built (a validator run on the same world adds its collision checks).
    std::vector<std::pair<std::string, double>> domainStatistics() const override;

  private:
    std::shared_ptr<const ManipulationWorld> world_;
    std::shared_ptr<const DomainCounters> counters_;
};

}  // namespace hbf::manipulation
