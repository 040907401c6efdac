#pragma once

#include "planner/model/Ids.h"
#include "planner/model/State.h"

#include <vector>

namespace hbf::planner {

// A successor proposed by the backward search: one helpful action, or a chain of them that apply in
// sequence from the state (the author's MacroOperator). `result` is the state after the chain.
struct MacroAction {
    std::vector<ActionId> actions;
    State result;
};

}  // namespace hbf::planner
