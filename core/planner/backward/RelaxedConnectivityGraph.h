#pragma once

#include "planner/model/Ids.h"
#include "planner/model/Problem.h"
#include "planner/events/SearchObserver.h"
#include "planner/model/State.h"

#include <cstdint>
#include <vector>

namespace hbf::planner {

class Control;

// The relaxed connectivity graph of the author's discrete code (pyplanners, 2016): one graph shared
// by every forward state. Nodes are constraints (the author's connectors; an equality constraint is
// also its own fact vertex) and actions (edges), plus the goal. Constraint → action: a
// precondition. Action → constraint: an achiever. It grows by additions only.
//
// For the current forward state s it keeps, incrementally as the graph grows, which constraints
// hold in s and which nodes are reachable under the delete relaxation: an action is reachable when
// all its preconditions are; a constraint when it holds in s or one of its achievers is reachable.
// It also computes h_add / h_max costs and best supporters (generalised Dijkstra) for the FF
// relaxed plan.
class RelaxedConnectivityGraph {
  public:
    RelaxedConnectivityGraph(Problem& problem, SearchObserver* observer);

    // --- structure ---
    void setGoal(const std::vector<ConstraintId>& goal);
    const std::vector<ConstraintId>& goal() const { return goal_; }
    // Adds a constraint node (idempotent) and links the actions already in the graph that achieve
    // it.
    bool addConstraint(ConstraintId c);
    // Adds an action node (idempotent), its precondition nodes, and its achiever links: equality
    // constraints matching an effect, test constraints that its effects make true (when the action
    // writes every variable the test reads), and `served`, the constraint the sampler produced it
    // for. Returns true when the action is new to the graph. Links added by this call are appended
    // to newLinks().
    bool addAction(ActionId a, ConstraintId served);
    // Lets addAction/addConstraint stop between test checks (each may be a swept-volume collision
    // check) once `control` says stop, so that a cancel returns within 100 ms
    // (docs/reliability.md). The graph is then incomplete: the caller ends the search.
    void setControl(const Control* control) { control_ = control; }
    // Links created since the last clearNewLinks(): (action, constraint).
    const std::vector<std::pair<ActionId, ConstraintId>>& newLinks() const { return newLinks_; }
    void clearNewLinks() { newLinks_.clear(); }

    bool hasConstraint(ConstraintId c) const {
        return c < static_cast<ConstraintId>(inGraphC_.size()) && inGraphC_[c];
    }
    bool hasAction(ActionId a) const {
        return a < static_cast<ActionId>(inGraphA_.size()) && inGraphA_[a];
    }
    const std::vector<ConstraintId>& constraintNodes() const { return constraintNodes_; }
    const std::vector<ActionId>& actionNodes() const { return actionNodes_; }
    const std::vector<ActionId>& achievers(ConstraintId c) const {
        return achievers_[static_cast<size_t>(c)];
    }
    const std::vector<ActionId>& consumers(ConstraintId c) const {
        return consumers_[static_cast<size_t>(c)];
    }
    const std::vector<ConstraintId>& achieved(ActionId a) const {
        return achieved_[static_cast<size_t>(a)];
    }
    const std::vector<ConstraintId>& preconditions(ActionId a) const {
        return pre_[static_cast<size_t>(a)];
    }
    // Bumped by every structural change: a state whose last expansion saw this version and whose
    // samplers were exhausted cannot gain anything from a regeneration.
    std::int64_t version() const { return version_; }
    std::int64_t numEdges() const { return edges_; }

    // Contiguous views of achievers(c) and preconditions(a), valid while compiledIsCurrent() (no
    // structural change since the last whole-graph pass): for the backward search's activation
    // walk.
    bool compiledIsCurrent() const { return compiledVersion_ == version_; }
    std::pair<const ActionId*, const ActionId*> compiledAchievers(ConstraintId c) const {
        const auto i = static_cast<size_t>(c);
        return {achvIdx_.data() + achvOff_[i], achvIdx_.data() + achvOff_[i + 1]};
    }
    std::pair<const ConstraintId*, const ConstraintId*> compiledPreconditions(ActionId a) const {
        const auto i = static_cast<size_t>(a);
        return {preIdx_.data() + preOff_[i], preIdx_.data() + preOff_[i + 1]};
    }

    // --- the current forward state ---
    void setState(const State& s);
    const State& state() const { return state_; }
    bool satisfied(ConstraintId c) const { return satC_[static_cast<size_t>(c)] != 0; }
    bool reached(ConstraintId c) const { return reachedC_[static_cast<size_t>(c)] != 0; }
    bool actionReached(ActionId a) const { return remaining_[static_cast<size_t>(a)] == 0; }
    bool goalReached() const { return goalRemaining_ == 0; }

    // --- costs for the current state (h_add with useMax = false, h_max with true) ---
    void computeCosts(bool useMax);
    double cost(ConstraintId c) const { return costC_[static_cast<size_t>(c)]; }
    double actionCost(ActionId a) const { return costA_[static_cast<size_t>(a)]; }
    ActionId supporter(ConstraintId c) const { return supporter_[static_cast<size_t>(c)]; }
    double goalCost() const { return goalCost_; }

  private:
    void growArrays();
    // Flat (CSR) copies of the consumer and achiever lists, rebuilt when the graph has changed: the
    // whole-graph passes (setState, computeCosts) run over contiguous arrays; incremental updates
    // during growth use the per-node vectors.
    void compile();
    void propagateCompiled();
    void link(ActionId a, ConstraintId c);
    void markReached(ConstraintId c);
    void propagate();
    bool testMadeTrueBy(ConstraintId c, ActionId a);

    Problem& problem_;
    SearchObserver* observer_;
    const Control* control_ = nullptr;
    std::vector<ConstraintId> goal_;
    std::vector<std::uint8_t> isGoal_;

    std::vector<std::uint8_t> inGraphC_, inGraphA_;
    std::vector<ConstraintId> constraintNodes_;
    std::vector<ActionId> actionNodes_;
    std::vector<std::vector<ActionId>> achievers_, consumers_;
    std::vector<std::vector<ConstraintId>> achieved_, pre_;
    // Indices for linking: actions by the variables they write, test constraints by variable read.
    std::vector<std::vector<ActionId>> writers_;
    std::vector<std::vector<ConstraintId>> testReaders_;
    std::vector<std::pair<ActionId, ConstraintId>> newLinks_;
    std::int64_t version_ = 0;
    std::int64_t edges_ = 0;

    std::int64_t compiledVersion_ = -1;
    std::vector<std::int32_t> consOff_, consIdx_, achOff_, achIdx_, preCount_;
    std::vector<std::int32_t> achvOff_, achvIdx_, preOff_, preIdx_;

    State state_;
    std::vector<std::uint8_t> satC_, reachedC_;
    std::vector<std::int32_t> remaining_;
    std::int32_t goalRemaining_ = 0;
    std::vector<ConstraintId> stack_;

    std::vector<double> costC_, costA_, accA_, ownCost_;
    // Every action cost so far is a small non-negative integer (unit costs): Dijkstra then uses a
    // bucket queue instead of a binary heap.
    bool integerCosts_ = true;
    std::vector<std::vector<ConstraintId>> buckets_;
    std::vector<ActionId> supporter_;
    std::vector<std::int32_t> costRemaining_;
    double goalCost_ = kInfinity;
    bool costsUseMax_ = false;
};

}  // namespace hbf::planner
