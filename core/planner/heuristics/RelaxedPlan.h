#pragma once

#include "planner/model/Ids.h"

#include <vector>

namespace hbf::planner {

// The FF relaxed plan for one state: the approximate plan (§3). Actions are in a valid relaxed
// order (every action after the supporters of its preconditions). supported[i] lists the
// constraints actions[i] is the chosen supporter of (those the plan needs and the state does not
// satisfy).
struct RelaxedPlan {
    std::vector<ActionId> actions;
    std::vector<std::vector<ConstraintId>> supported;
    double cost = 0.0;
};

}  // namespace hbf::planner
