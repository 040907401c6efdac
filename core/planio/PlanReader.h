#pragma once

#include "planio/PlanFile.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace hbf::planio {

// The bounds a plan file must respect: a plan is text, but a long tabletop plan carries many
// waypoints (p6: ~70 actions of up to a few hundred numbers each).
struct PlanLimits {
    static constexpr std::uintmax_t kMaxFileBytes = 64u << 20;
    static constexpr std::size_t kMaxDepth = 16;       // a plan nests 7 levels deep
    static constexpr std::size_t kMaxValues = 8'000'000;
    static constexpr std::size_t kMaxJoints = 64;      // as scene::SceneLimits::kMaxJoints
};

// Reads a plan file strictly (docs/plan-format.md): strict JSON, no unknown keys (with a "did you
// mean"), every required member present with the right type, format "hbf-plan" version 1, counts
// that agree. Every problem is one PlanFileError naming the file, line, column and field.
// `fileName` is used in messages.
PlanFile parsePlan(std::string_view text, const std::string& fileName);
PlanFile loadPlan(const std::filesystem::path& path);

}  // namespace hbf::planio
