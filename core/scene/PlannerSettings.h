#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace hbf::scene {

// Planner settings a scene may carry; each unset field keeps the planner's default, and the
// command line overrides any of them.
struct PlannerSettings {
    std::optional<std::string> search;     // "hill" | "gbfs"
    std::optional<std::string> heuristic;  // "ff" | "zero" | "add" | "max"
    std::optional<std::uint64_t> seed;
    std::optional<double> timeoutS;  // seconds, > 0
    std::optional<std::uint64_t> maxIterations;
    std::optional<std::uint64_t> samplesPerBatch;  // samples drawn per sampler call
    std::optional<double> motionResolution;  // metres (or radians) between collision checks, > 0

    bool empty() const;
    bool operator==(const PlannerSettings&) const = default;
};

}  // namespace hbf::scene
