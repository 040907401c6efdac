#pragma once

#include <cstdint>

namespace hbf::planner {

// Counters of one run, printed the same way everywhere (Fast Downward's SearchStatistics).
struct SearchStatistics {
    double timeSeconds = 0.0;
    std::int64_t expansions = 0;  // forward expansions (backward searches), re-expansions included
    std::int64_t statesVisited =
        0;  // distinct states taken from the open list (the paper's "visited")
    std::int64_t statesExpanded = 0;   // distinct states the backward search ran for
    std::int64_t statesGenerated = 0;  // distinct states created (the initial state included)
    std::int64_t successors = 0;       // successor edges generated, duplicates included
    std::int64_t deadEnds = 0;
    std::int64_t backwardIterations =
        0;  // constraint-queue pops (each calls a sampler or skips it)
    std::int64_t samplerCalls = 0;
    std::int64_t samplesTried = 0;
    std::int64_t samplesAccepted = 0;
    std::int64_t graphConstraints = 0;  // relaxed connectivity graph size
    std::int64_t graphActions = 0;
    std::int64_t graphEdges = 0;
    std::int64_t samplers = 0;
    bool operator==(const SearchStatistics&) const = default;
};

}  // namespace hbf::planner
