#include "planner/model/PlannerOptions.h"

#include "planner/model/SearchParams.h"

#include <stdexcept>

namespace hbf::planner {

std::optional<std::string> PlannerOptions::set(std::string_view name, double value) {
    ParamSet check = searchParams();
    if (auto error = check.set(name, value)) return error;
    settings_.emplace_back(std::string(name), check.value(name));
    return std::nullopt;
}

std::optional<std::string> PlannerOptions::set(std::string_view name, std::string_view text) {
    ParamSet check = searchParams();
    if (auto error = check.set(name, text)) return error;
    settings_.emplace_back(std::string(name), check.value(name));
    return std::nullopt;
}

PlannerOptions& PlannerOptions::with(std::string_view name, double value) {
    if (auto error = set(name, value)) throw std::invalid_argument(*error);
    return *this;
}

std::optional<double> PlannerOptions::explicitValue(std::string_view name) const {
    for (auto it = settings_.rbegin(); it != settings_.rend(); ++it) {
        if (it->first == name) return it->second;
    }
    return std::nullopt;
}

std::optional<std::string> applyPresetValues(ParamSet& params, const OptionPreset& preset,
                                             std::string_view prefix) {
    for (const auto& [name, text] : preset.values) {
        if (!std::string_view(name).starts_with(prefix)) continue;
        if (auto error = params.set(name, text)) return "preset '" + preset.name + "': " + *error;
    }
    return std::nullopt;
}

ParamSet PlannerOptions::resolve(const OptionPreset& preset) const {
    ParamSet params = searchParams();
    // The preset may also set the domain's parameters; the planner reads its own.
    if (auto error = applyPresetValues(params, preset, "search."))
        throw std::invalid_argument(*error);
    for (const auto& [name, value] : settings_) {
        if (auto error = params.set(name, value)) throw std::invalid_argument(*error);
    }
    return params;
}

}  // namespace hbf::planner
