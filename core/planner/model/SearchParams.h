#pragma once

#include "util/Params.h"

#include <cstdint>

namespace hbf::planner {

// Declares every tuning number of the search, once, as search.* (name, type, unit, range, default,
// one line on what it does). The one place these numbers are written.
void declareParams(ParamSet& params);

// The declared search parameters at their defaults.
ParamSet searchParams();

// The search.* values read once, at the start of a run, into plain fields for the inner loops.
struct SearchParams {
    // Resampling schedule: the k-th expansion of a state may make up to k * this many working
    // sampler calls (docs/algorithm.md, choice 3 and item 14); 0: no limit.
    std::int64_t samplerCallsPerExpansion = 0;
    // Greedy growth only: the k-th expansion (k >= 2) of a state makes up to (k - 1) * this many
    // working calls over the whole backward cone (item 14); 0: no regrowth.
    std::int64_t regrowthCallsPerExpansion = 0;
    // Greedy best-first only: after its k-th expansion a state is queued again with priority
    // h + k * this (choice 15); 0: the author's plain re-push with h.
    double regenerationPenalty = 0.0;
    bool macroActions = false;  // chain helpful actions into macro-actions
    bool greedyGrowth = false;  // stop growing once the goal is reachable (choice 6)
    // The "why did it fail?" report: constraints listed per unreached goal, and the breadth-first
    // walk's bound over a goal's unreachable backward cone.
    std::int64_t diagnosisFrontier = 0;
    std::int64_t diagnosisCone = 0;

    static SearchParams read(const ParamSet& params);
};

}  // namespace hbf::planner
