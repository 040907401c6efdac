#include "planner/model/Problem.h"

#include <stdexcept>

namespace hbf::planner {

VarId Problem::addVariable(std::string name, VariableKind kind) {
    if (findVariable(name) != kNoId)
        throw std::invalid_argument("Problem::addVariable: duplicate variable '" + name + "'");
    Variable v;
    v.name = std::move(name);
    v.kind = kind;
    variables_.push_back(std::move(v));
    return static_cast<VarId>(variables_.size() - 1);
}

VarId Problem::findVariable(const std::string& name) const {
    for (size_t i = 0; i < variables_.size(); ++i) {
        if (variables_[i].name == name) return static_cast<VarId>(i);
    }
    return kNoId;
}

TemplateId Problem::addTemplate(ActionTemplate t) {
    templates_.push_back(std::move(t));
    return static_cast<TemplateId>(templates_.size() - 1);
}

bool Problem::isGoal(const State& s) const {
    for (ConstraintId c : goal_) {
        if (!constraints_.holds(c, s)) return false;
    }
    return true;
}

void Problem::check() const {
    if (initial_.size() != numVariables()) {
        throw std::invalid_argument("problem '" + name + "': the initial state has " +
                                    std::to_string(initial_.size()) + " values for " +
                                    std::to_string(numVariables()) + " variables");
    }
    for (VarId v = 0; v < numVariables(); ++v) {
        if (!variables_[static_cast<size_t>(v)].values.contains(initial_[v])) {
            throw std::invalid_argument("problem '" + name + "': the initial value of '" +
                                        variables_[static_cast<size_t>(v)].name +
                                        "' is not in its value table");
        }
    }
    for (ConstraintId c : goal_) {
        if (!constraints_.contains(c))
            throw std::invalid_argument("problem '" + name + "': unknown goal constraint id");
    }
}

std::string Problem::describeState(const State& s) const {
    std::string out;
    for (VarId v = 0; v < s.size() && v < numVariables(); ++v) {
        if (!out.empty()) out += ", ";
        const Variable& var = variables_[static_cast<size_t>(v)];
        out += var.name + "=" + (var.values.contains(s[v]) ? var.values.label(s[v]) : "?");
    }
    return out;
}

}  // namespace hbf::planner
