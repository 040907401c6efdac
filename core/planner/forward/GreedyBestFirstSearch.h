#pragma once

#include "planner/forward/ForwardSearch.h"

namespace hbf::planner {

// Deferred greedy best-first search (the author's deferred_best_first_search, the configuration of
// the reference numbers): successors are queued with their parent's h and evaluated only when
// popped; ties are FIFO, so the longest macro-action (proposed first) goes first. After its
// successors, an expanded state is queued again so that it is regenerated (with more samples) if
// the search comes back to it: after its k-th expansion with h + k * search.regeneration_penalty,
// and the non-helpful successors of a regeneration with the same priority, just ahead of it
// (docs/algorithm.md, choice 15: a regeneration is exploration, it must not starve an uphill
// step). A state whose goal was unreachable but whose samplers are not exhausted is queued again
// with priority infinity.
class GreedyBestFirstSearch final : public ForwardSearch {
  public:
    SearchRun run(SearchCore& core) override;
};

}  // namespace hbf::planner
