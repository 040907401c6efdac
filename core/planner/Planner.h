#pragma once

#include "planner/model/Control.h"
#include "planner/model/PlannerOptions.h"
#include "planner/model/Problem.h"
#include "planner/Result.h"
#include "planner/events/SearchObserver.h"

namespace hbf::planner {

// The HBF planner: forward search (hill climbing or deferred greedy best-first) whose successors
// and heuristic come from a backward search over a shared relaxed connectivity graph (§3). One run
// per solve(); the problem's registries grow during the run. Misconfiguration and sampler bugs
// become a Result with status Error and a message; nothing escapes as an exception.
class Planner {
  public:
    explicit Planner(PlannerOptions options = {}) : options_(options) {}
    void setObserver(SearchObserver* observer) { observer_ = observer; }
    const PlannerOptions& options() const { return options_; }

    Result solve(Problem& problem, Control& control);

  private:
    PlannerOptions options_;
    SearchObserver* observer_ = nullptr;
};

}  // namespace hbf::planner
