#pragma once

#include "planner/model/ActionPayload.h"
#include "planner/model/Effect.h"
#include "planner/model/Ids.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hbf::planner {

// A ground action: preconditions (constraint ids), effects, cost. `args` are the template's
// parameter bindings (value ids or domain indices); with the template and effects they identify the
// action, so a sampler that proposes an existing action gets the existing id (reuse, §3).
struct Action {
    ActionId id = kNoId;
    TemplateId actionTemplate = kNoId;
    std::string name;
    std::vector<std::int64_t> args;
    std::vector<ConstraintId> preconditions;
    std::vector<Effect> effects;
    double cost = 1.0;
    std::shared_ptr<const ActionPayload> payload;
    // An estimate stands in the relaxed graph for an action the domain has not worked out (the
    // tabletop's motions in a hand context the state is not in: docs/algorithm.md, choice 17). The
    // heuristic uses it like any action; the forward search never applies it and a plan holding
    // one is invalid.
    bool estimate = false;
};

}  // namespace hbf::planner
