#include "planner/model/SearchParams.h"

namespace hbf::planner {

void declareParams(ParamSet& p) {
    p.declare({"search.sampler_calls_per_expansion", ParamType::Integer, "calls", 0, 1e9, 1000,
               "working sampler calls the k-th expansion of a state may make, times k (0: no "
               "limit, only for samplers that exhaust)"});
    p.declare({"search.regrowth_calls_per_expansion", ParamType::Integer, "calls", 0, 1e6, 3,
               "greedy growth: working calls a regeneration makes over the whole backward cone, "
               "times k - 1 (0: regenerations grow greedily too)"});
    p.declare({"search.regeneration_penalty", ParamType::Real, "", 0, 1e6, 1.0,
               "greedy best-first: a state expanded k times is queued again at h + k * this "
               "(0: the author's plain re-push with h)"});
    p.declare(
        {"search.macro_actions", ParamType::Boolean, "", 0, 1, 1,
         "chain helpful actions into macro-actions (the author's ha_achieving_macro_sorted)"});
    p.declare({"search.greedy_growth", ParamType::Boolean, "", 0, 1, 0,
               "stop growing the relaxed graph once the goal is reachable from the state (the "
               "author's greedy=True); off: grow until the queue empties or the budget is used"});
    p.declare({"search.diagnosis_frontier", ParamType::Integer, "constraints", 1, 1e6, 12,
               "\"why did it fail?\": frontier constraints listed per unreached goal"});
    p.declare({"search.diagnosis_cone", ParamType::Integer, "constraints", 1, 1e9, 10000,
               "\"why did it fail?\": bound on the walk over an unreached goal's backward cone"});
}

ParamSet searchParams() {
    ParamSet p;
    declareParams(p);
    return p;
}

SearchParams SearchParams::read(const ParamSet& p) {
    SearchParams s;
    s.samplerCallsPerExpansion = p.integer("search.sampler_calls_per_expansion");
    s.regrowthCallsPerExpansion = p.integer("search.regrowth_calls_per_expansion");
    s.regenerationPenalty = p.real("search.regeneration_penalty");
    s.macroActions = p.flag("search.macro_actions");
    s.greedyGrowth = p.flag("search.greedy_growth");
    s.diagnosisFrontier = p.integer("search.diagnosis_frontier");
    s.diagnosisCone = p.integer("search.diagnosis_cone");
    return s;
}

}  // namespace hbf::planner
