#include "manipulation/TabletopPlanningProblem.h"

#include "manipulation/ManipulationWorld.h"

namespace hbf::manipulation {

void TabletopPlanningProblem::attach(std::shared_ptr<const ManipulationWorld> world,
                                     std::shared_ptr<const DomainCounters> counters) {
    world_ = std::move(world);
    counters_ = std::move(counters);
}

std::vector<std::pair<std::string, double>> TabletopPlanningProblem::domainStatistics() const {
    if (!world_ || !counters_) return {};
    const auto get = [](const std::atomic<std::int64_t>& c) {
        return static_cast<double>(DomainCounters::get(c));
    };
    return {
        {"collision_checks", static_cast<double>(world_->collision().queryCount())},
        {"motion_planning_s", get(counters_->motionNanoseconds) * 1e-9},
        {"ik_calls", get(counters_->ikCalls)},
        {"motion_queries", get(counters_->motionQueries)},
        {"rrt_queries", get(counters_->rrtQueries)},
    };
}

}  // namespace hbf::manipulation
