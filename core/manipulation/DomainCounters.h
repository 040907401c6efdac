#pragma once

#include <atomic>
#include <cstdint>

namespace hbf::manipulation {

// Work counters of one tabletop problem, for `hbf bench` (planner::Problem::domainStatistics).
// Atomic (relaxed) because samplers, the GUI and validators may query from several threads; the
// counts are totals since the problem was built.
struct DomainCounters {
    std::atomic<std::int64_t> ikCalls{0};            // inverse-kinematics solves actually run
    std::atomic<std::int64_t> motionQueries{0};      // motions searched (findMotion calls)
    std::atomic<std::int64_t> rrtQueries{0};         // of those, that reached RRT-Connect
    std::atomic<std::int64_t> motionNanoseconds{0};  // wall time spent searching motions

    void add(std::atomic<std::int64_t>& counter, std::int64_t n = 1) {
        counter.fetch_add(n, std::memory_order_relaxed);
    }
    static std::int64_t get(const std::atomic<std::int64_t>& counter) {
        return counter.load(std::memory_order_relaxed);
    }
};

}  // namespace hbf::manipulation
