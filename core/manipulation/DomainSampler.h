#pragma once

#include "planner/model/Sampler.h"
#include "planner/model/State.h"

#include <cstdint>
#include <map>
#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;
class ManipulationWorld;

// The base of the tabletop samplers: the domain, and the schedule of fresh draws (docs/algorithm.md,
// item 14). The samplers declare themselves once per growth: in a search, the backward search calls
// each at most once per growth (SamplerContext::scheduled), and the growth's budget counts the
// draws. Outside a search (tests, plan replay) the calls for one state back off: fresh values on
// the 1st, 16th, 256th, ... call, nothing new on the others. A call that tried nothing and yielded
// nothing says so (idle), and the search does not count it.
class DomainSampler : public planner::Sampler {
  public:
    planner::SamplerSchedule schedule() const override {
        return planner::SamplerSchedule::OncePerGrowth;
    }
    planner::SampleBatch next(planner::SamplerContext& ctx) final;

  protected:
    explicit DomainSampler(std::shared_ptr<ManipulationDomain> domain)
        : domain_(std::move(domain)) {}
    virtual planner::SampleBatch draw(planner::SamplerContext& ctx) = 0;

    bool freshCall(const planner::SamplerContext& ctx);
    ManipulationDomain& d() { return *domain_; }
    const ManipulationWorld& w() const;

    std::shared_ptr<ManipulationDomain> domain_;

  private:
    std::map<planner::StateId, int> calls_;  // unscheduled calls only
};

}  // namespace hbf::manipulation
