#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hbf::scene {

// One `planner.params` entry: a declared parameter (hbf plan --list-params) and its value. A
// boolean is kept as 0/1 with its spelling, so that a saved scene reads as it was written.
struct SceneParam {
    std::string name;
    double value = 0.0;
    bool boolean = false;  // written as true/false rather than a number
    bool operator==(const SceneParam&) const = default;
};

// Planner settings a scene may carry; each unset field keeps the planner's default, and the
// command line overrides any of them. Precedence of a run's values: the declared defaults, then
// the domain's option preset, then these, then the caller's explicit settings.
struct PlannerSettings {
    std::optional<std::string> search;     // "hill" | "gbfs"
    std::optional<std::string> heuristic;  // "ff" | "zero" | "add" | "max"
    std::optional<std::uint64_t> seed;
    std::optional<double> timeoutS;  // seconds, > 0
    std::optional<std::uint64_t> maxIterations;
    // Declared parameters (search.*, manip.*), in file order, each name at most once. The older
    // spelling `sampler: {samples_per_batch, motion_resolution}` is read into the same list.
    std::vector<SceneParam> params;

    const SceneParam* findParam(const std::string& name) const;
    void setParam(const std::string& name, double value, bool boolean = false);

    bool empty() const;
    bool operator==(const PlannerSettings&) const = default;
};

}  // namespace hbf::scene
