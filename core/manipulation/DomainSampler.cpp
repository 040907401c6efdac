#include "manipulation/DomainSampler.h"

#include "manipulation/ManipulationDomain.h"

namespace hbf::manipulation {

planner::SampleBatch DomainSampler::next(planner::SamplerContext& ctx) {
    planner::SampleBatch batch = draw(ctx);
    if (batch.status == planner::SampleStatus::Produced && batch.actions.empty() &&
        batch.stats.tried == 0)
        batch.status = planner::SampleStatus::Idle;
    return batch;
}

bool DomainSampler::freshCall(const planner::SamplerContext& ctx) {
    if (ctx.scheduled) return true;  // the search calls it once per growth
    int& n = calls_[ctx.stateId];
    ++n;
    // n is a power of 16.
    return (n & (n - 1)) == 0 && (n & 0x11111111) != 0;
}

const ManipulationWorld& DomainSampler::w() const {
    return domain_->world();
}

}  // namespace hbf::manipulation
