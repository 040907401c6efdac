#include "manipulation/AttributeSampler.h"

#include "manipulation/DomainSampler.h"
#include "manipulation/ManipulationDomain.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/PathChecks.h"

namespace hbf::manipulation {

using planner::Action;
using planner::SampleBatch;
using planner::SamplerContext;

namespace {

class AttributeSampler final : public DomainSampler {
  public:
    AttributeSampler(std::shared_ptr<ManipulationDomain> domain, int object, bool cook)
        : DomainSampler(std::move(domain)), object_(object), cook_(cook) {}
    std::string name() const override { return cook_ ? "cook" : "clean"; }
    SampleBatch draw(SamplerContext&) override {
        SampleBatch batch;
        batch.status = planner::SampleStatus::Exhausted;
        ManipulationDomain& dom = d();
        const ManipulationLayout& l = dom.layout();
        const auto role = cook_ ? scene::RegionRole::Stove : scene::RegionRole::Sink;
        for (size_t r = 0; r < w().scene().regions.size(); ++r) {
            if (w().scene().regions[r].role != role) continue;
            Action a;
            a.actionTemplate = cook_ ? l.cook : l.clean;
            a.name = callName(cook_ ? "Cook" : "Clean",
                              {w().object(object_).id, w().scene().regions[r].id});
            a.args = {object_, static_cast<std::int64_t>(r)};
            a.preconditions = {dom.inRegion(object_, static_cast<int>(r))};
            if (cook_) a.preconditions.push_back(dom.attribute(l.cleaned, object_));
            a.effects = {{(cook_ ? l.cooked : l.cleaned)[static_cast<size_t>(object_)], l.yes}};
            auto payload = std::make_shared<ManipulationPayload>();
            payload->kind = cook_ ? ManipulationActionKind::Cook : ManipulationActionKind::Clean;
            payload->object = object_;
            payload->region = static_cast<int>(r);
            a.payload = std::move(payload);
            batch.actions.push_back(std::move(a));
        }
        batch.stats.accept(static_cast<std::int64_t>(batch.actions.size()));
        return batch;
    }

  private:
    int object_;
    bool cook_;
};

}  // namespace

std::unique_ptr<planner::Sampler> makeAttributeSampler(std::shared_ptr<ManipulationDomain> domain,
                                                       int object, bool cook) {
    return std::make_unique<AttributeSampler>(std::move(domain), object, cook);
}

}  // namespace hbf::manipulation
