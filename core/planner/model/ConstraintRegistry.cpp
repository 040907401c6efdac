#include "planner/model/ConstraintRegistry.h"

#include "planner/model/Problem.h"

#include <stdexcept>

namespace hbf::planner {
namespace {

std::uint64_t eqKey(VarId var, ValueId value) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(var)) << 32) |
           static_cast<std::uint32_t>(value);
}

}  // namespace

std::string EqualityConstraint::describe(const Problem& problem) const {
    const Variable& v = problem.variable(var_);
    return v.name + " = " + (v.values.contains(value_) ? v.values.label(value_) : "?");
}

ConstraintId ConstraintRegistry::equality(VarId var, ValueId value) {
    if (var < 0 || value < 0)
        throw std::invalid_argument("ConstraintRegistry::equality: negative id");
    const auto key = eqKey(var, value);
    if (auto it = equalities_.find(key); it != equalities_.end()) return it->second;
    const auto id = static_cast<ConstraintId>(all_.size());
    all_.push_back(std::make_unique<EqualityConstraint>(var, value));
    eqVar_.push_back(var);
    eqValue_.push_back(value);
    equalities_.emplace(key, id);
    return id;
}

ConstraintId ConstraintRegistry::findEquality(VarId var, ValueId value) const {
    auto it = equalities_.find(eqKey(var, value));
    return it == equalities_.end() ? kNoId : it->second;
}

ConstraintId ConstraintRegistry::intern(std::unique_ptr<TestConstraint> test) {
    if (!test) throw std::invalid_argument("ConstraintRegistry::intern: null constraint");
    std::string key = test->type() + "\x1f" + test->key();
    if (auto it = tests_.find(key); it != tests_.end()) return it->second;
    const auto id = static_cast<ConstraintId>(all_.size());
    all_.push_back(std::move(test));
    eqVar_.push_back(kNoId);
    eqValue_.push_back(kNoId);
    tests_.emplace(std::move(key), id);
    return id;
}

}  // namespace hbf::planner
