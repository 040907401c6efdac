#pragma once

#include "planner/forward/SearchCore.h"

#include <memory>
#include <optional>

namespace hbf::planner {

enum class SearchOutcome { Solved, Exhausted, Cancelled, TimeLimit, IterationLimit };

struct SearchRun {
    SearchOutcome outcome = SearchOutcome::Exhausted;
    StateId goal = kNoId;
};

// A forward state-space search over SearchCore's expansions (§3). Goal test when a state is taken
// from the open list; one expansion per iteration, behind the control's expansion gate.
class ForwardSearch {
  public:
    virtual ~ForwardSearch() = default;
    virtual SearchRun run(SearchCore& core) = 0;

    static std::unique_ptr<ForwardSearch> create(SearchKind kind);

  protected:
    // The budget checks and the pause/step gate before an expansion; a value means "stop".
    static std::optional<SearchOutcome> beforeExpansion(SearchCore& core);
};

}  // namespace hbf::planner
