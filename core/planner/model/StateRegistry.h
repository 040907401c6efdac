#pragma once

#include "planner/model/State.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace hbf::planner {

// Interns states and hands out dense StateIds (Fast Downward's StateRegistry): duplicate detection
// is exact, and per-state search data is a flat array indexed by id.
class StateRegistry {
  public:
    // Returns {id, true} for a new state, {existing id, false} for a duplicate.
    std::pair<StateId, bool> insert(const State& state);
    StateId find(const State& state) const;  // kNoId when absent
    const State& get(StateId id) const { return states_.at(static_cast<size_t>(id)); }
    int size() const { return static_cast<int>(states_.size()); }

  private:
    std::vector<State> states_;
    std::unordered_multimap<std::uint64_t, StateId> byHash_;
};

}  // namespace hbf::planner
