#pragma once

#include "planio/PlanFile.h"
#include "planner/model/Action.h"
#include "planner/model/Problem.h"

#include <string>
#include <vector>

namespace hbf::manipulation {
class ManipulationWorld;
}

namespace hbf::planio {

// Turns a plan file back into actions an independent validator can check. A plan that does not
// fit its scene (an unknown object, a configuration of the wrong size, an action the domain cannot
// produce) throws PlanFileError naming the file, the line of the action and the field, and saying
// which step: the plan is invalid for this scene.

// Tabletop: each action's manipulation::ManipulationPayload rebuilt from its "motion", for
// manipulation::ManipulationPlanValidator (which reads payloads only).
std::vector<planner::Action> replayTabletop(const PlanFile& plan,
                                            const manipulation::ManipulationWorld& world,
                                            const std::string& fileName);

// Discrete (blocksworld): each action is re-grounded through the problem's own samplers, so its
// preconditions come from the domain, never from the file: the achievers of the action's first
// effect are generated and the one with the same template, arguments and effects is taken. For
// planner::PlanValidator. `problem` grows (constraints, actions) as during a run.
std::vector<planner::Action> replayDiscrete(const PlanFile& plan, planner::Problem& problem,
                                            const std::string& fileName);

}  // namespace hbf::planio
