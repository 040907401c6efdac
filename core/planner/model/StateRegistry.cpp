#include "planner/model/StateRegistry.h"

namespace hbf::planner {

std::pair<StateId, bool> StateRegistry::insert(const State& state) {
    const std::uint64_t h = state.hash();
    auto range = byHash_.equal_range(h);
    for (auto it = range.first; it != range.second; ++it) {
        if (states_[static_cast<size_t>(it->second)] == state) return {it->second, false};
    }
    const auto id = static_cast<StateId>(states_.size());
    states_.push_back(state);
    byHash_.emplace(h, id);
    return {id, true};
}

StateId StateRegistry::find(const State& state) const {
    auto range = byHash_.equal_range(state.hash());
    for (auto it = range.first; it != range.second; ++it) {
        if (states_[static_cast<size_t>(it->second)] == state) return it->second;
    }
    return kNoId;
}

}  // namespace hbf::planner
