#pragma once

#include "planner/model/Action.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hbf::planner {

// All actions sampled so far, interned by (template, args, preconditions, effects). Append-only.
class ActionTable {
  public:
    // Returns {id, true} for a new action, {existing id, false} for one already known. Duplicate
    // preconditions are removed (the reachability counters count each condition once).
    std::pair<ActionId, bool> add(Action action);
    int size() const { return static_cast<int>(actions_.size()); }
    bool contains(ActionId id) const { return id >= 0 && id < size(); }
    const Action& get(ActionId id) const { return actions_.at(static_cast<size_t>(id)); }

  private:
    std::vector<Action> actions_;
    std::unordered_multimap<std::uint64_t, ActionId> byHash_;
};

}  // namespace hbf::planner
