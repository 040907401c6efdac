#pragma once

#include "planner/model/Constraint.h"

namespace hbf::planner {

// Base of the domain's test constraints (InRegion, CollisionFree, On, ...). A test that holds in
// the state the backward search grows from counts as satisfied there (docs/algorithm.md).
class TestConstraint : public Constraint {
  public:
    ConstraintKind kind() const final { return ConstraintKind::Test; }
};

}  // namespace hbf::planner
