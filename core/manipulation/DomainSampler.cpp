#include "manipulation/DomainSampler.h"

#include "manipulation/ManipulationDomain.h"

namespace hbf::manipulation {

bool DomainSampler::freshCall(const planner::SamplerContext& ctx) {
    if (ctx.growth > 0) {
        if (ctx.growth == lastGrowth_) return false;
        lastGrowth_ = ctx.growth;
        return true;
    }
    int& n = calls_[ctx.stateId];
    ++n;
    // n is a power of 16.
    return (n & (n - 1)) == 0 && (n & 0x11111111) != 0;
}

const ManipulationWorld& DomainSampler::w() const {
    return domain_->world();
}

}  // namespace hbf::manipulation
