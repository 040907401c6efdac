#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hbf::planner {

// A named set of parameter values a domain is tuned for, as Fast Downward's aliases name option
// sets: e.g. "tabletop" = {search.greedy_growth=true}. A domain ships its presets; a problem it
// builds names the one it is tuned for (Problem::preset), which the planner applies over the
// declared defaults and under the caller's explicit settings (PlannerOptions::set).
struct OptionPreset {
    std::string name;  // empty: no preset (the declared defaults)
    std::vector<std::pair<std::string, std::string>> values;  // (parameter, value as text)
};

}  // namespace hbf::planner
