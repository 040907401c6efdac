#pragma once

#include "planner/forward/ForwardSearch.h"

namespace hbf::planner {

// The paper's hill climbing (§3): a FIFO queue and h_min. When an expanded state has a strictly
// better h than h_min, the queue is emptied except for the initial and the current state (the
// dead-end escape) and the state's successors go first: queue = successors, current, initial.
// Otherwise its new successors are appended and the state is re-appended, so that it is regenerated
// with more samples. States dropped from the queue are kept in reserve and requeued if the queue
// empties, so that the search only gives up when nothing anywhere can change.
class HillClimbingSearch final : public ForwardSearch {
  public:
    SearchRun run(SearchCore& core) override;
};

}  // namespace hbf::planner
