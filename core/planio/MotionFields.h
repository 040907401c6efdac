#pragma once

#include <string_view>
#include <vector>

namespace hbf::planio {

// Which members of a tabletop action's "motion" each kind carries (docs/plan-format.md). The
// exporter writes exactly these, and the reader requires exactly these: a member that does not
// belong to the kind is refused rather than silently ignored.
// Returns an empty list for an unknown kind.
const std::vector<std::string_view>& motionFields(std::string_view kind);

// Every kind, in the order of manipulation::ManipulationActionKind.
const std::vector<std::string_view>& motionKinds();

}  // namespace hbf::planio
