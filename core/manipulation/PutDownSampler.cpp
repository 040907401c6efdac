#include "manipulation/PutDownSampler.h"

#include "manipulation/DomainSampler.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/RelocateSampler.h"

namespace hbf::manipulation {

using planner::SampleBatch;
using planner::SamplerContext;

namespace {

class PutDownSampler final : public DomainSampler {
  public:
    explicit PutDownSampler(std::shared_ptr<ManipulationDomain> domain) : DomainSampler(domain) {
        for (int o = 0; o < w().objectCount(); ++o) {
            RelocationTarget t;
            t.kind = RelocationTarget::Kind::PutDown;
            perObject_.push_back(makeRelocateSampler(domain, o, t));
        }
    }
    std::string name() const override { return "put-down"; }
    SampleBatch draw(SamplerContext& ctx) override {
        const int held = d().heldObject(ctx.state);
        if (held < 0) return {};
        return perObject_[static_cast<size_t>(held)]->next(ctx);
    }

  private:
    std::vector<std::unique_ptr<planner::Sampler>> perObject_;
};

// cleaned(o) = yes / cooked(o) = yes: Clean(o) in a sink region, Cook(o) in a stove region (of a

}  // namespace

std::unique_ptr<planner::Sampler> makePutDownSampler(std::shared_ptr<ManipulationDomain> domain) {
    return std::make_unique<PutDownSampler>(std::move(domain));
}

}  // namespace hbf::manipulation
