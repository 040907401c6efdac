#pragma once

#include "planner/model/Action.h"
#include "planner/model/Ids.h"
#include "planner/model/SamplerStats.h"
#include "planner/model/State.h"
#include "planner/model/StateSlot.h"

#include <string>
#include <vector>

namespace hbf {
class Rng;
}

namespace hbf::planner {

class Control;
class Problem;

// What a sampler call did, said by the sampler (the backward search never guesses it):
//   Produced  -- it did work (tried candidates, yielded actions, or both) and may give more later;
//   Idle      -- nothing to do for this state now (nothing tried, nothing yielded): the backward
//                search drops it for the rest of the growth and does not count the call against
//                the growth's budget (docs/algorithm.md, item 14); a batch marked idle is empty;
//   Exhausted -- it will never give more (the batch may still carry its last actions): it is never
//                called again.
enum class SampleStatus { Produced, Idle, Exhausted };

// When a sampler may be called, declared by the sampler and honoured by the backward search:
//   EveryCall      -- round-robin for as long as it produces;
//   OncePerGrowth  -- it draws fresh values at most once per growth (one BackwardSearch::grow):
//                     its draws are expensive, so within one growth it is called once and then
//                     waits for the next growth (the growth is then not "exhausted").
enum class SamplerSchedule { EveryCall, OncePerGrowth };

const char* toString(SampleStatus status);

// One batch from a sampler: actions whose effects achieve the sampler's constraint (they may have
// new preconditions, interned through ctx.problem), the call's status and what the call cost.
struct SampleBatch {
    std::vector<Action> actions;
    SampleStatus status = SampleStatus::Produced;
    SamplerStats stats;

    bool exhausted() const { return status == SampleStatus::Exhausted; }
};

// What a sampler call gets: the (append-only) problem to intern values and constraints into, the
// forward state the backward search is growing from (so a sampler can offer "relevant existing
// values", §3), its own random stream, and the control to poll inside long computations (IK, motion
// planning) so that cancel returns within 100 ms.
struct SamplerContext {
    Problem& problem;
    const State& state;
    StateId stateId;
    Rng& rng;
    const Control& control;
    // The planner-owned slot of the state (one per forward state, shared by every sampler of the
    // run); null outside a search (a test or a plan replay calling a sampler directly), where
    // stateData() falls back to ownSlot, which lives as long as this context.
    StateSlot* slot = nullptr;
    // True when the caller honours Sampler::schedule() (the backward search does): a
    // once-per-growth sampler is then only called when it should draw fresh values.
    bool scheduled = false;
    StateSlot ownSlot = {};

    // The domain's data for this state (see StateSlot).
    template <class T>
    T& stateData() {
        return (slot ? *slot : ownSlot).get<T>();
    }
};

// A generator of achievers for one constraint (the paper's "samplers", the author's code's
// subplanners). Created once per constraint by a factory and cached in the backward search; called
// round-robin from the constraint queue, one batch per call, as its schedule() allows.
class Sampler {
  public:
    virtual ~Sampler() = default;
    virtual std::string name() const = 0;
    virtual SamplerSchedule schedule() const { return SamplerSchedule::EveryCall; }
    virtual SampleBatch next(SamplerContext& ctx) = 0;
};

}  // namespace hbf::planner
