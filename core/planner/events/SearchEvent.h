#pragma once

#include "planner/model/ActionPayload.h"
#include "planner/model/Ids.h"
#include "planner/model/SamplerStats.h"
#include "planner/events/SearchStatistics.h"

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace hbf::planner {

// Value-type events with stable integer ids. Constraint and action ids are those of
// the problem's registries, state ids those of the run's state registry, sampler ids count up from
// 0 in creation order. The graph grows by additions only.

struct ConstraintNodeAdded {
    ConstraintId id = kNoId;
    std::string text;
    bool goal = false;
    bool test = false;
};

// An action entered the relaxed connectivity graph: its preconditions are constraint → action
// edges.
struct ActionNodeAdded {
    ActionId id = kNoId;
    std::string name;
    std::vector<ConstraintId> preconditions;
    std::vector<std::string> effects;  // "var = value", with sampled values' labels
    // The domain's data (trajectory, grasp, poses): shared and immutable, so passing it costs one
    // reference count; the GUI draws an action's sampled values from it.
    std::shared_ptr<const ActionPayload> payload;
};

// action → constraint: the action achieves the constraint.
struct AchieverEdgeAdded {
    ActionId action = kNoId;
    ConstraintId constraint = kNoId;
};

struct SamplerCalled {
    int sampler = -1;
    std::string samplerName;
    ConstraintId constraint = kNoId;
    StateId state = kNoId;  // the forward state the backward search was growing from
    SamplerStats stats;
    int actionsYielded = 0;
    int newActions = 0;
    bool exhausted = false;
};

struct StateGenerated {
    StateId id = kNoId;
    StateId parent = kNoId;
    std::vector<ActionId> actions;  // the (macro-)action from the parent
    double g = 0.0;
};

struct StateExpanded {
    StateId id = kNoId;
    StateId parent = kNoId;
    std::vector<ActionId> creatingActions;
    double g = 0.0;
    double h = kInfinity;  // infinity when the goal is not (yet) reachable in the relaxation
    int generation = 0;    // 1 for the first expansion, 2 for the first regeneration, ...
    bool goalReachable = false;
    bool exhausted = false;  // no sampler reachable from this state can produce more
    int successors = 0;
};

// The relaxed plan for the state being expanded: the approximate plan the GUI shows (§3).
struct ApproximatePlan {
    StateId state = kNoId;
    std::vector<ActionId> actions;
    double h = kInfinity;
};

// After growing the graph for a forward state: which constraints hold in it (satisfied) and which
// are reachable under the delete relaxation (satisfied ones included), and the reachable actions.
// Sent only when someone listens; the backward search view styles its nodes by it.
struct GraphReachability {
    StateId state = kNoId;
    std::vector<ConstraintId> satisfied;
    std::vector<ConstraintId> reached;
    std::vector<ActionId> reachedActions;
};

struct SolutionFound {
    StateId state = kNoId;
    std::vector<ActionId> plan;
    double cost = 0.0;
};

struct StatisticsUpdate {
    SearchStatistics stats;
};

using SearchEvent =
    std::variant<ConstraintNodeAdded, ActionNodeAdded, AchieverEdgeAdded, SamplerCalled,
                 StateGenerated, StateExpanded, ApproximatePlan, SolutionFound, StatisticsUpdate,
                 GraphReachability>;

// One line per event, stable across runs (no times, no addresses): the determinism tests compare
// event logs through it. StatisticsUpdate prints its counters but not the time.
std::string formatEvent(const SearchEvent& event);

}  // namespace hbf::planner
