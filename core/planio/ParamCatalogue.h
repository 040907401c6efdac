#pragma once

#include "planner/model/OptionPreset.h"
#include "scene/SceneKind.h"
#include "util/Params.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hbf::planio {

// The one catalogue of declared tuning numbers and named option presets that the front ends
// (`hbf plan --list-params / --set`, `hbf bench`, the GUI's planner panel, a scene's
// planner.params) show and set.

// Every declared parameter: the search's (search.*, planner::declareParams), then the domains'.
ParamSet allParams();
// The same, built once: what readers check a name and a value against (never set).
const ParamSet& declaredParams();

// The named presets, one per scene kind (named as the kind), as Fast Downward's aliases name
// option sets: "tabletop" = the tabletop domain's (greedy growth), "blocksworld" = the declared
// defaults (the author's released configuration). In name order.
const std::vector<planner::OptionPreset>& presets();
const planner::OptionPreset* findPreset(std::string_view name);  // null when unknown
// The preset a scene of this kind is planned with.
const planner::OptionPreset& presetFor(scene::SceneKind kind);

// Sets a preset's values in `params` (declared parameters, e.g. allParams()). Returns nothing on
// success, else a one-line message: "unknown preset 'x' (known: blocksworld, tabletop)", or the
// first value that does not fit the declaration.
std::optional<std::string> applyPreset(ParamSet& params, std::string_view name);

}  // namespace hbf::planio
