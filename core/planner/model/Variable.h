#pragma once

#include "planner/model/ValueTable.h"

#include <string>

namespace hbf::planner {

enum class VariableKind { Discrete, Continuous };

// One state variable: a discrete attribute (`holding`, `on(a)`, `cleaned(o)`) or a continuous
// quantity whose sampled values live in its value table (robot configuration, object pose, grasp).
struct Variable {
    std::string name;
    VariableKind kind = VariableKind::Discrete;
    ValueTable values;
};

}  // namespace hbf::planner
