#pragma once

#include <string>
#include <vector>

namespace hbf::planner {

// An action schema (Move, Pick, Place, Stack, ...): its name and parameter names. Concrete actions
// are produced by samplers, which bind the parameters to (sampled) values.
struct ActionTemplate {
    std::string name;
    std::vector<std::string> parameters;
    std::string description;
};

}  // namespace hbf::planner
