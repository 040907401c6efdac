#pragma once

#include "planner/model/Sampler.h"
#include "planner/model/State.h"

#include <cstdint>
#include <map>
#include <memory>

namespace hbf::manipulation {

class ManipulationDomain;
class ManipulationWorld;

// The base of the tabletop samplers: the domain, and the schedule that decides which calls draw new
// samples (docs/algorithm.md, item 14): in a search, once per growth of the backward search
// (SamplerContext::growth) -- a later call of the same growth is idle, and the search drops the
// sampler until its next growth; the growth's budget counts the draws, not the calls. Outside a
// search (growth 0: tests, plan replay) the calls for one state back off: fresh values on the 1st,
// 16th, 256th, ... call, nothing new on the others.
class DomainSampler : public planner::Sampler {
  protected:
    explicit DomainSampler(std::shared_ptr<ManipulationDomain> domain)
        : domain_(std::move(domain)) {}

    bool freshCall(const planner::SamplerContext& ctx);
    ManipulationDomain& d() { return *domain_; }
    const ManipulationWorld& w() const;

    std::shared_ptr<ManipulationDomain> domain_;

  private:
    std::map<planner::StateId, int> calls_;
    std::int64_t lastGrowth_ = 0;
};

}  // namespace hbf::manipulation
