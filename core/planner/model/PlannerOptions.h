#pragma once

#include "planner/model/OptionPreset.h"
#include "util/Params.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hbf::planner {

enum class HeuristicKind { Zero, Ff, Add, Max };
enum class SearchKind { HillClimbing, GreedyBestFirst };

// How to run the planner: the heuristic, the forward search and the seed (typed), and the caller's
// explicit settings of the declared search.* parameters (planner/model/SearchParams.h). A run's
// parameters are resolved in three layers: the declared defaults, then the option preset of the
// problem's domain (Problem::preset, e.g. "tabletop" = greedy growth), then these settings, in the
// order they were made (the caller's word wins over the domain's).
class PlannerOptions {
  public:
    HeuristicKind heuristic = HeuristicKind::Ff;
    SearchKind search = SearchKind::GreedyBestFirst;
    std::uint64_t seed = 1;

    // Sets a declared search.* parameter, checked against the declaration (name, type, range).
    // Returns nothing on success, else ParamSet's one-line message (e.g. "unknown parameter ...").
    std::optional<std::string> set(std::string_view name, double value);
    std::optional<std::string> set(std::string_view name, std::string_view text);
    // As set(), for values known to be valid (tests, benches): throws std::invalid_argument.
    PlannerOptions& with(std::string_view name, double value);

    // The last explicit setting of a parameter, if any (a plan file records these).
    std::optional<double> explicitValue(std::string_view name) const;
    const std::vector<std::pair<std::string, double>>& settings() const { return settings_; }

    // The run's parameters: declared defaults, the preset's values, then the settings. Throws
    // std::invalid_argument naming the preset when one of its values does not fit the declaration.
    ParamSet resolve(const OptionPreset& preset) const;

  private:
    std::vector<std::pair<std::string, double>> settings_;
};

const char* toString(HeuristicKind kind);
const char* toString(SearchKind kind);
std::optional<HeuristicKind> parseHeuristic(std::string_view name);  // zero|ff|add|max
std::optional<SearchKind> parseSearch(std::string_view name);        // hill|gbfs

// Applies the values of a preset whose names start with `prefix` ("": all) to a set of declared
// parameters; returns the first value's error ("preset 'tabletop': unknown parameter ...") or
// nothing.
std::optional<std::string> applyPresetValues(ParamSet& params, const OptionPreset& preset,
                                             std::string_view prefix = {});

}  // namespace hbf::planner
