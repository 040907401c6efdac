#pragma once

#include "planner/model/Constraint.h"
#include "planner/model/EqualityConstraint.h"
#include "planner/model/TestConstraint.h"

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace hbf::planner {

// Interns constraints and hands out dense ConstraintIds. Append-only. Equality constraints also
// keep their var/value in flat arrays so that `holds` is two loads and a compare for them.
class ConstraintRegistry {
  public:
    ConstraintId equality(VarId var, ValueId value);
    ConstraintId findEquality(VarId var, ValueId value) const;  // kNoId when absent
    // Interns a test constraint; returns the id of an existing one with the same type and key.
    ConstraintId intern(std::unique_ptr<TestConstraint> test);

    int size() const { return static_cast<int>(all_.size()); }
    bool contains(ConstraintId id) const { return id >= 0 && id < size(); }
    const Constraint& get(ConstraintId id) const { return *all_.at(static_cast<size_t>(id)); }
    bool isEquality(ConstraintId id) const { return eqVar_[static_cast<size_t>(id)] != kNoId; }
    VarId eqVar(ConstraintId id) const { return eqVar_[static_cast<size_t>(id)]; }
    ValueId eqValue(ConstraintId id) const { return eqValue_[static_cast<size_t>(id)]; }

    bool holds(ConstraintId id, const State& state) const {
        const VarId v = eqVar_[static_cast<size_t>(id)];
        if (v != kNoId) return state[v] == eqValue_[static_cast<size_t>(id)];
        return all_[static_cast<size_t>(id)]->holds(state);
    }

  private:
    std::vector<std::unique_ptr<Constraint>> all_;
    std::vector<VarId> eqVar_;
    std::vector<ValueId> eqValue_;
    std::unordered_map<std::uint64_t, ConstraintId> equalities_;
    std::unordered_map<std::string, ConstraintId> tests_;
};

}  // namespace hbf::planner
