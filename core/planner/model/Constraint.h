#pragma once

#include "planner/model/Ids.h"
#include "planner/model/State.h"

#include <string>
#include <vector>

namespace hbf::planner {

class Problem;

enum class ConstraintKind { Equality, Test };

// A condition on some variables (docs/algorithm.md): an equality `var = value`, or a test such as
// `p_A ∈ Region(cabinet)` or `p_B ∉ Swept(τ)`. Constraints are interned by (type, key) in the
// ConstraintRegistry, so two samplers asking for the same condition share one graph node.
class Constraint {
  public:
    virtual ~Constraint() = default;

    virtual ConstraintKind kind() const = 0;
    virtual bool holds(const State& state) const = 0;
    // The variables `holds` reads. A test whose variables are all written by an action is checked
    // against that action's effects when the action enters the graph (reuse of samples, §3).
    virtual const std::vector<VarId>& variables() const = 0;
    // "equality" or the name of the test family ("InRegion", "CollisionFree", ...): samplers are
    // registered per type.
    virtual std::string type() const = 0;
    // Identity within the type: two constraints of one type with equal keys are the same
    // constraint.
    virtual std::string key() const = 0;
    virtual std::string describe(const Problem& problem) const = 0;
};

}  // namespace hbf::planner
