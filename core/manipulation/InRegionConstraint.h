#pragma once

#include "planner/model/TestConstraint.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace hbf::manipulation {

class ManipulationDomain;

// p_o ∈ Region(R): the object rests with its bounds inside the region's box (never while held).
// Reads only p_o, so a Place or Push that writes p_o inside R achieves it (the graph links them).
class InRegionConstraint final : public planner::TestConstraint {
  public:
    InRegionConstraint(std::shared_ptr<const ManipulationDomain> domain, int object, int region);

    int object() const { return object_; }
    int region() const { return region_; }
    bool holds(const planner::State& state) const override;
    const std::vector<planner::VarId>& variables() const override { return vars_; }
    std::string type() const override { return "InRegion"; }
    std::string key() const override;
    std::string describe(const planner::Problem& problem) const override;

  private:
    std::shared_ptr<const ManipulationDomain> domain_;
    int object_, region_;
    std::vector<planner::VarId> vars_;
    mutable std::vector<std::int8_t> memo_;  // per pose value id: -1 unknown, 0 / 1
};

}  // namespace hbf::manipulation
