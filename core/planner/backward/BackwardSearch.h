#pragma once

#include "planner/backward/RelaxedConnectivityGraph.h"
#include "planner/events/SearchObserver.h"
#include "planner/model/Control.h"
#include "planner/model/Problem.h"
#include "planner/model/Sampler.h"
#include "planner/model/SearchParams.h"
#include "planner/model/StateSlot.h"
#include "util/Random.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

namespace hbf::planner {

// One cached sampler: created the first time its constraint is activated, kept for the whole run
// and shared by every forward state (docs/algorithm.md).
struct SamplerRecord {
    std::unique_ptr<Sampler> sampler;
    std::string name;
    ConstraintId constraint = kNoId;
    Rng rng;
    SamplerSchedule schedule = SamplerSchedule::EveryCall;
    bool exhausted = false;
    std::int64_t calls = 0;
    std::int64_t lastCall = 0;  // the last growth in which it was called
    SamplerStats total;
    std::int64_t queuedStamp = -1;
    std::int64_t lastWork = 0;  // the last growth in which a call did work (tried or yielded)
};

struct GrowthResult {
    bool goalReachable = false;
    bool exhausted = false;  // the queue emptied: no sampler relevant from this state can add more
    bool stopped = false;    // cancelled or out of time mid-growth
    std::int64_t samplerCalls = 0;
    // Calls that tried or yielded something (the budget counts these, docs/algorithm.md item 14).
    std::int64_t workingCalls = 0;
};

// The backward search of HBF (§3), called once per forward expansion: it grows the shared relaxed
// connectivity graph from the goal towards the state s. The goal's constraints are activated; an
// active constraint that s does not satisfy queues its samplers (FIFO) and activates its achievers,
// whose preconditions are activated in turn. Samplers are then called round-robin, one batch per
// call; each batch's actions join the graph (reused when already known) and, when they achieve an
// active constraint, are activated too. Reachability from s is kept up to date as the graph grows.
class BackwardSearch {
  public:
    // `params` must outlive the search; `seed` seeds the samplers' random streams.
    BackwardSearch(Problem& problem, const SearchParams& params, std::uint64_t seed,
                   Control& control, SearchObserver* observer);

    // `generation` is 1 for the first expansion of a state, k for its k-th: the sampler-call budget
    // is generation * params.samplerCallsPerExpansion (the resampling schedule). Samplers are
    // called as their schedule() says and their batches' status tells (Sampler.h).
    GrowthResult grow(const State& s, StateId id, int generation);

    bool greedy() const { return greedy_; }
    RelaxedConnectivityGraph& graph() { return graph_; }
    const RelaxedConnectivityGraph& graph() const { return graph_; }
    const std::vector<SamplerRecord>& samplers() const { return samplers_; }
    const std::vector<int>& samplersOf(ConstraintId c) const;
    std::int64_t samplerCalls() const { return samplerCalls_; }
    std::int64_t queuePops() const { return queuePops_; }
    std::int64_t samplesTried() const { return samplesTried_; }
    std::int64_t samplesAccepted() const { return samplesAccepted_; }

  private:
    // One growth's bookkeeping (grow's loop and its helpers).
    struct Growth {
        bool regrowth = false;            // greedy regeneration over the whole cone
        bool stopAtReachability = false;  // greedy: stop once the goal is reachable
        std::int64_t budget = -1;         // working calls allowed (-1: no limit)
        bool budgetHit = false;
        bool skippedLive = false;  // greedy: dropped a live sampler whose constraint is reached
        bool deferred = false;     // a live sampler waits for the next growth (idle, called once)
    };
    Growth beginGrowth(const State& s, int generation);
    bool walkWholeCone(Growth& g);  // after an empty greedy queue; false: the growth is over
    // Calls the sampler at queue_ position `index` and adds its batch's actions to the graph.
    void callSampler(int index, const State& s, StateId id, Growth& g, GrowthResult& result);
    void addActions(std::vector<Action>& actions, ConstraintId served, int& newActions,
                    GrowthResult& result);
    StateSlot& slot(StateId id);

    void activateConstraint(ConstraintId c);
    void activateAction(ActionId a);
    void drainActivation();
    void ensureSamplers(ConstraintId c);

    Problem& problem_;
    const SearchParams& params_;
    bool greedy_ = false;      // params.greedyGrowth
    bool greedyWalk_ = false;  // this growth's activation walk skips reached constraints
    bool greedyCut_ = false;   // ... and it did skip one: the growth cannot be exhausted
    Control& control_;
    SearchObserver* observer_;
    Rng rng_;
    RelaxedConnectivityGraph graph_;

    std::vector<SamplerRecord> samplers_;
    std::vector<std::vector<int>> samplersOf_;
    std::vector<std::uint8_t> samplersCreated_;
    std::deque<int> queue_;
    std::vector<StateSlot> slots_;  // per forward state, for the samplers (SamplerContext::slot)
    std::int64_t stamp_ = 0;
    std::int64_t growths_ = 0;
    std::vector<std::int64_t> activeC_, activeA_;
    // Activation worklist, FIFO: a constraint c is stored as c, an action a as ~a.
    std::vector<std::int32_t> work_;
    size_t workHead_ = 0;
    std::int64_t samplerCalls_ = 0;
    std::int64_t queuePops_ = 0;
    std::int64_t samplesTried_ = 0;
    std::int64_t samplesAccepted_ = 0;
};

}  // namespace hbf::planner
