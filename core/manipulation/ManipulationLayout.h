#pragma once

#include "planner/model/Ids.h"

#include <vector>

namespace hbf::manipulation {

// Variable, value and template ids of one tabletop problem (docs/manipulation.md): the robot
// configuration q, the held object and its grasp, one pose per movable object (the value "held"
// while it is in the hand) and the discrete attributes cleaned(o) / cooked(o).
struct ManipulationLayout {
    planner::VarId config = planner::kNoId;
    planner::VarId holding = planner::kNoId;
    planner::VarId grasp = planner::kNoId;
    std::vector<planner::VarId> pose;     // per object
    std::vector<planner::VarId> cleaned;  // per object
    std::vector<planner::VarId> cooked;   // per object

    planner::ValueId holdingNone = planner::kNoId;
    std::vector<planner::ValueId> holdingObject;  // per object
    planner::ValueId graspNone = planner::kNoId;
    std::vector<planner::ValueId> poseHeld;  // per object: the pose variable's "held" value
    planner::ValueId no = planner::kNoId, yes = planner::kNoId;  // of every attribute variable
    planner::ValueId homeConfig = planner::kNoId;

    planner::TemplateId move = planner::kNoId, moveHolding = planner::kNoId, pick = planner::kNoId,
                        place = planner::kNoId, push = planner::kNoId, stack = planner::kNoId,
                        clean = planner::kNoId, cook = planner::kNoId;
};

}  // namespace hbf::manipulation
