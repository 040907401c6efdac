#include "planner/model/ActionTable.h"

#include <algorithm>

namespace hbf::planner {
namespace {

void mix(std::uint64_t& h, std::uint64_t x) {
    h ^= x + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
}

std::uint64_t hashOf(const Action& a) {
    std::uint64_t h = static_cast<std::uint64_t>(a.actionTemplate);
    mix(h, a.estimate ? 1u : 0u);
    for (auto x : a.args) mix(h, static_cast<std::uint64_t>(x));
    mix(h, 0xABCDu);
    for (auto c : a.preconditions) mix(h, static_cast<std::uint64_t>(c));
    mix(h, 0x1234u);
    for (const auto& e : a.effects)
        mix(h, (static_cast<std::uint64_t>(e.var) << 32) ^ static_cast<std::uint32_t>(e.value));
    return h;
}

bool sameAction(const Action& a, const Action& b) {
    return a.actionTemplate == b.actionTemplate && a.estimate == b.estimate && a.args == b.args &&
           a.preconditions == b.preconditions && a.effects == b.effects;
}

}  // namespace

std::pair<ActionId, bool> ActionTable::add(Action action) {
    std::vector<ConstraintId> unique;
    unique.reserve(action.preconditions.size());
    for (ConstraintId c : action.preconditions) {
        if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
    }
    action.preconditions = std::move(unique);
    const std::uint64_t h = hashOf(action);
    auto range = byHash_.equal_range(h);
    for (auto it = range.first; it != range.second; ++it) {
        if (sameAction(actions_[static_cast<size_t>(it->second)], action))
            return {it->second, false};
    }
    const auto id = static_cast<ActionId>(actions_.size());
    action.id = id;
    actions_.push_back(std::move(action));
    byHash_.emplace(h, id);
    return {id, true};
}

}  // namespace hbf::planner
