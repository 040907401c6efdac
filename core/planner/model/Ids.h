#pragma once

#include <cstdint>
#include <limits>

namespace hbf::planner {

// Everything the search touches is referred to by a dense integer id (Fast Downward style): states,
// constraints and actions index flat arrays, and ids are stable for the lifetime of a run, so an
// observer (the GUI) can refer to them across events.
using VarId = std::int32_t;
using ValueId = std::int32_t;
using StateId = std::int32_t;
using ConstraintId = std::int32_t;
using ActionId = std::int32_t;
using TemplateId = std::int32_t;

inline constexpr std::int32_t kNoId = -1;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace hbf::planner
