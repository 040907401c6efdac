#include "planio/ParamCatalogue.h"

#include "manipulation/ManipulationParams.h"
#include "manipulation/TabletopProblem.h"
#include "planner/model/PlannerOptions.h"
#include "planner/model/SearchParams.h"

#include <algorithm>

namespace hbf::planio {

ParamSet allParams() {
    ParamSet params;
    planner::declareParams(params);
    // Each domain declares its own parameters here, after the search's (one call per domain).
    manipulation::declareManipulationParams(params);
    return params;
}

const ParamSet& declaredParams() {
    static const ParamSet declared = allParams();
    return declared;
}

const std::vector<planner::OptionPreset>& presets() {
    static const std::vector<planner::OptionPreset> all = [] {
        std::vector<planner::OptionPreset> v{
            {scene::toString(scene::SceneKind::Blocksworld), {}},
            manipulation::tabletopPreset(),
        };
        std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
        return v;
    }();
    return all;
}

const planner::OptionPreset* findPreset(std::string_view name) {
    for (const planner::OptionPreset& p : presets()) {
        if (p.name == name) return &p;
    }
    return nullptr;
}

const planner::OptionPreset& presetFor(scene::SceneKind kind) {
    return *findPreset(scene::toString(kind));
}

std::optional<std::string> applyPreset(ParamSet& params, std::string_view name) {
    const planner::OptionPreset* preset = findPreset(name);
    if (!preset) {
        std::string known;
        for (const planner::OptionPreset& p : presets())
            known += (known.empty() ? "" : ", ") + p.name;
        return "unknown preset '" + std::string(name) + "' (known: " + known + ")";
    }
    return planner::applyPresetValues(params, *preset);
}

}  // namespace hbf::planio
