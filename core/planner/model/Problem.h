#pragma once

#include "planner/model/ActionTable.h"
#include "planner/model/ActionTemplate.h"
#include "planner/model/ConstraintRegistry.h"
#include "planner/model/OptionPreset.h"
#include "planner/model/SamplerRegistry.h"
#include "planner/model/State.h"
#include "planner/model/Variable.h"

#include <string>
#include <utility>
#include <vector>

namespace hbf::planner {

// A planning problem in the hybrid model: variables with their value tables, the initial state, the
// goal constraints, the action templates and the samplers. The registries (values, constraints,
// actions) are append-only and grow during a run as samplers add values and actions; a Problem is
// used by one run at a time (the GUI builds one per run from an immutable scene snapshot).
class Problem {
  public:
    Problem() = default;
    virtual ~Problem() = default;
    Problem(Problem&&) = default;
    Problem& operator=(Problem&&) = default;

    VarId addVariable(std::string name, VariableKind kind = VariableKind::Discrete);
    int numVariables() const { return static_cast<int>(variables_.size()); }
    const Variable& variable(VarId var) const { return variables_.at(static_cast<size_t>(var)); }
    Variable& variable(VarId var) { return variables_.at(static_cast<size_t>(var)); }
    ValueTable& values(VarId var) { return variable(var).values; }
    VarId findVariable(const std::string& name) const;  // kNoId when absent

    TemplateId addTemplate(ActionTemplate t);
    int numTemplates() const { return static_cast<int>(templates_.size()); }
    const ActionTemplate& actionTemplate(TemplateId id) const {
        return templates_.at(static_cast<size_t>(id));
    }

    ConstraintRegistry& constraints() { return constraints_; }
    const ConstraintRegistry& constraints() const { return constraints_; }
    ActionTable& actions() { return actions_; }
    const ActionTable& actions() const { return actions_; }
    SamplerRegistry& samplers() { return samplers_; }
    const SamplerRegistry& samplers() const { return samplers_; }

    void setInitialState(State s) { initial_ = std::move(s); }
    const State& initialState() const { return initial_; }
    void addGoal(ConstraintId c) { goal_.push_back(c); }
    const std::vector<ConstraintId>& goal() const { return goal_; }
    bool isGoal(const State& s) const;

    std::string name;

    // The option preset of the domain this problem was built by (e.g. "tabletop": greedy growth,
    // for expensive samplers that never exhaust); the planner applies it under the caller's
    // explicit settings (PlannerOptions::resolve). None by default: the declared defaults.
    void setPreset(OptionPreset preset) { preset_ = std::move(preset); }
    const OptionPreset& preset() const { return preset_; }

    // Throws std::invalid_argument naming what is inconsistent (initial state size or value ids,
    // goal ids). Called by the planner before a run.
    void check() const;

    std::string describe(ConstraintId c) const { return constraints_.get(c).describe(*this); }
    std::string describeState(const State& s) const;

    // Per-run counters of the domain behind the problem (e.g. collision checks, IK calls, seconds
    // in motion planning), as (name, value) pairs in a fixed order, for `hbf bench`. Safe to call
    // while or after the planner runs. None by default.
    virtual std::vector<std::pair<std::string, double>> domainStatistics() const { return {}; }

  private:
    std::vector<Variable> variables_;
    std::vector<ActionTemplate> templates_;
    ConstraintRegistry constraints_;
    ActionTable actions_;
    SamplerRegistry samplers_;
    State initial_;
    std::vector<ConstraintId> goal_;
    OptionPreset preset_;
};

}  // namespace hbf::planner
