#pragma once

#include "planner/model/Ids.h"

namespace hbf::planner {

// `var := value`. Effects are plain assignments (the paper's model has no conditional effects).
struct Effect {
    VarId var = kNoId;
    ValueId value = kNoId;
    bool operator==(const Effect&) const = default;
};

}  // namespace hbf::planner
