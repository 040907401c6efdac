#pragma once

#include "planner/model/Action.h"
#include "planner/model/Ids.h"
#include "planner/model/SamplerStats.h"
#include "planner/model/State.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hbf {
class Rng;
}

namespace hbf::planner {

class Control;
class Problem;

// One batch from a sampler: actions whose effects achieve the sampler's constraint (they may have
// new preconditions, interned through ctx.problem), whether the sampler can ever produce more, and
// what the call cost.
struct SampleBatch {
    std::vector<Action> actions;
    bool exhausted = false;
    SamplerStats stats;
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
    // The backward search's growth this call belongs to (1, 2, ... over a run: one per
    // BackwardSearch::grow), 0 outside a search. A sampler whose draws are expensive may draw fresh
    // values once per growth and answer that growth's later calls with an idle batch (nothing
    // tried, nothing yielded, not exhausted): the search then drops it for the rest of the growth
    // and does not count the idle call against the growth's budget (docs/algorithm.md, item 14).
    std::int64_t growth = 0;
};

// A generator of achievers for one constraint (the paper's "samplers", the author's code's
// subplanners). Created once per constraint by a factory and cached in the backward search; called
// round-robin from the constraint queue, one batch per call.
class Sampler {
  public:
    virtual ~Sampler() = default;
    virtual std::string name() const = 0;
    virtual SampleBatch next(SamplerContext& ctx) = 0;
};

}  // namespace hbf::planner
