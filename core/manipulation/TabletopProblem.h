#pragma once

#include "manipulation/ManipulationDomain.h"
#include "manipulation/ManipulationWorld.h"
#include "planner/model/OptionPreset.h"
#include "planner/model/Problem.h"
#include "scene/Scene.h"

#include <memory>

namespace hbf::manipulation {

// A tabletop scene in the hybrid model: the planner's problem and the domain behind it (for
// playback and the independent validator, which need the world and the payloads' meaning).
struct TabletopProblem {
    std::unique_ptr<planner::Problem> problem;
    std::shared_ptr<ManipulationDomain> domain;
};

// Builds the variables, templates, initial state, goal and samplers of a loaded scene
// (docs/manipulation.md). Throws std::invalid_argument naming what cannot be modelled.
TabletopProblem buildTabletopProblem(const scene::Scene& scene,
                                     const ManipulationParams& params = {});

// The option preset the tabletop domain is tuned for (set on every problem it builds).
planner::OptionPreset tabletopPreset();

// The same, for callers that only run the planner (the `hbf plan` dispatch).
std::unique_ptr<planner::Problem> buildProblem(const scene::Scene& scene,
                                               const ManipulationParams& params = {});

}  // namespace hbf::manipulation
