#pragma once

#include "planio/PlanFile.h"

#include <filesystem>
#include <string>

namespace hbf::planio {

// The canonical text of a plan file (docs/plan-format.md): members in a fixed order, numbers in
// their shortest round-trip form (io::writeJson), optional members left out when empty. The same
// plan always gives the same bytes.
std::string writePlan(const PlanFile& plan);

// writePlan() to `path`, atomically (io::writeFileAtomically): a crash never leaves half a plan.
// Throws io::FileError naming the file.
void savePlan(const std::filesystem::path& path, const PlanFile& plan);

}  // namespace hbf::planio
