#pragma once

#include "planner/model/Constraint.h"
#include "planner/model/Sampler.h"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hbf::planner {

// Samplers are registered per constraint type ("equality", "InRegion", ...). When the backward
// search first needs achievers for a constraint it asks every factory registered for the
// constraint's type, in registration order; a factory returns null when it has nothing for that
// constraint (e.g. a Pick sampler asked about a pose variable).
using SamplerFactory =
    std::function<std::unique_ptr<Sampler>(ConstraintId id, const Constraint& c, const Problem& p)>;

class SamplerRegistry {
  public:
    void add(std::string constraintType, SamplerFactory factory);
    std::vector<std::unique_ptr<Sampler>> create(ConstraintId id, const Constraint& c,
                                                 const Problem& problem) const;
    bool empty() const { return factories_.empty(); }

  private:
    std::vector<std::pair<std::string, SamplerFactory>> factories_;
};

}  // namespace hbf::planner
