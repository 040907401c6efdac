#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hbf::planner {

enum class HeuristicKind { Zero, Ff, Add, Max };
enum class SearchKind { HillClimbing, GreedyBestFirst };

struct PlannerOptions {
    HeuristicKind heuristic = HeuristicKind::Ff;
    SearchKind search = SearchKind::GreedyBestFirst;
    std::uint64_t seed = 1;
    // Stop growing the relaxed graph as soon as the goal is reachable from the state (the author's
    // `greedy=True`) in a state's first expansion; its regenerations grow the whole backward cone
    // with `regrowthCallsPerExpansion`. Unset: the problem's preference
    // (Problem::prefersGreedyGrowth: off for the discrete domains, as in the author's released
    // configuration, where the graph is grown until the constraint queue empties or the
    // per-expansion budget below is used; on for the tabletop, docs/algorithm.md choice 6).
    std::optional<bool> greedyGrowth;
    // Resampling schedule: the k-th expansion of a state may make up to k *
    // samplerCallsPerExpansion working sampler calls (docs/algorithm.md, choice 3 and item 14).
    // <= 0: no limit (only for samplers that exhaust).
    std::int64_t samplerCallsPerExpansion = 1000;
    // Greedy growth only: the k-th expansion (k >= 2) of a state makes up to (k - 1) *
    // regrowthCallsPerExpansion working sampler calls (idle calls do not count, docs/algorithm.md
    // item 14) over the whole cone (reached constraints included, the longest-waiting samplers
    // first), so that a regeneration draws new samples although the goal is already reachable.
    std::int64_t regrowthCallsPerExpansion = 3;
    // Greedy best-first only: after its k-th expansion a state is queued again with priority
    // h + k * regenerationPenalty, and the non-helpful successors of that regeneration with the
    // same priority (docs/algorithm.md, choice 15). 0: the author's plain re-push with h.
    double regenerationPenalty = 1.0;
    // Chain helpful actions into macro-actions (the author's ha_achieving_macro_sorted).
    bool macroActions = true;
};

const char* toString(HeuristicKind kind);
const char* toString(SearchKind kind);
std::optional<HeuristicKind> parseHeuristic(std::string_view name);  // zero|ff|add|max
std::optional<SearchKind> parseSearch(std::string_view name);        // hill|gbfs

}  // namespace hbf::planner
