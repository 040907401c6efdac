#include "manipulation/SweepClearSampler.h"

#include "manipulation/DomainSampler.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/RelocateSampler.h"
#include "planner/model/Control.h"

#include <map>

namespace hbf::manipulation {

using planner::Action;
using planner::SampleBatch;
using planner::SamplerContext;

namespace {

class SweepClearSampler final : public DomainSampler {
  public:
    SweepClearSampler(std::shared_ptr<ManipulationDomain> domain, int motion,
                      std::vector<int> objects)
        : DomainSampler(std::move(domain)), motion_(motion), objects_(std::move(objects)) {}
    std::string name() const override { return "sweep-clear"; }
    SampleBatch draw(SamplerContext& ctx) override {
        SampleBatch batch;
        const ManipulationDomain& dom = d();
        for (int o : objects_) {
            if (ctx.control.shouldStop()) break;
            if (dom.poseClearOf(motion_, o, ctx.state[dom.layout().pose[static_cast<size_t>(o)]]))
                continue;
            auto& sampler = perObject_[o];
            if (!sampler) {
                RelocationTarget t;
                t.kind = RelocationTarget::Kind::OutOfSweep;
                t.motion = motion_;
                sampler = makeRelocateSampler(domain_, o, t);
            }
            SampleBatch b = sampler->next(ctx);
            batch.stats.merge(b.stats);
            for (Action& a : b.actions) batch.actions.push_back(std::move(a));
        }
        return batch;
    }

  private:
    int motion_;
    std::vector<int> objects_;
    std::map<int, std::unique_ptr<planner::Sampler>> perObject_;
};

}  // namespace

std::unique_ptr<planner::Sampler> makeSweepClearSampler(std::shared_ptr<ManipulationDomain> domain,
                                                        int motion, std::vector<int> objects) {
    return std::make_unique<SweepClearSampler>(std::move(domain), motion, std::move(objects));
}

}  // namespace hbf::manipulation
