#pragma once

#include "planner/model/Ids.h"
#include "planner/model/StateRegistry.h"

#include <cstdint>
#include <vector>

namespace hbf::planner {

// Per-state search record (Fast Downward's SearchNodeInfo): what a search-tree view needs.
struct StateInfo {
    StateId parent = kNoId;
    std::vector<ActionId> creatingActions;  // the (macro-)action from the parent
    double g = 0.0;
    double h = kInfinity;
    int generations = 0;   // how many times the backward search ran for this state
    bool visited = false;  // taken from the open list at least once
    bool goalReachable = false;
    bool exhausted = false;          // at the last expansion
    std::int64_t graphVersion = -1;  // graph version at the end of the last expansion
};

// The forward state space: interned states plus one StateInfo each.
class SearchSpace {
  public:
    std::pair<StateId, bool> insert(const State& s) {
        auto r = registry_.insert(s);
        if (r.second) info_.emplace_back();
        return r;
    }
    const State& state(StateId id) const { return registry_.get(id); }
    StateInfo& info(StateId id) { return info_[static_cast<size_t>(id)]; }
    const StateInfo& info(StateId id) const { return info_[static_cast<size_t>(id)]; }
    int size() const { return registry_.size(); }
    // The actions from the initial state to `id`.
    std::vector<ActionId> path(StateId id) const;

  private:
    StateRegistry registry_;
    std::vector<StateInfo> info_;
};

}  // namespace hbf::planner
