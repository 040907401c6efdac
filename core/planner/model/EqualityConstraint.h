#pragma once

#include "planner/model/Constraint.h"

namespace hbf::planner {

// `var = value`: a fact. The search reads var/value directly (no virtual call on the hot path).
class EqualityConstraint final : public Constraint {
  public:
    EqualityConstraint(VarId var, ValueId value) : var_(var), value_(value), vars_{var} {}

    VarId var() const { return var_; }
    ValueId value() const { return value_; }

    ConstraintKind kind() const override { return ConstraintKind::Equality; }
    bool holds(const State& state) const override { return state[var_] == value_; }
    const std::vector<VarId>& variables() const override { return vars_; }
    std::string type() const override { return "equality"; }
    std::string key() const override { return std::to_string(var_) + "=" + std::to_string(value_); }
    std::string describe(const Problem& problem) const override;

  private:
    VarId var_;
    ValueId value_;
    std::vector<VarId> vars_;
};

}  // namespace hbf::planner
