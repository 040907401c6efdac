#include "planner/model/SamplerRegistry.h"

#include <stdexcept>

namespace hbf::planner {

void SamplerRegistry::add(std::string constraintType, SamplerFactory factory) {
    if (!factory)
        throw std::invalid_argument("SamplerRegistry::add: empty factory for type '" +
                                    constraintType + "'");
    factories_.emplace_back(std::move(constraintType), std::move(factory));
}

std::vector<std::unique_ptr<Sampler>> SamplerRegistry::create(ConstraintId id, const Constraint& c,
                                                              const Problem& problem) const {
    std::vector<std::unique_ptr<Sampler>> out;
    const std::string type = c.type();
    for (const auto& [t, factory] : factories_) {
        if (t != type) continue;
        if (auto s = factory(id, c, problem)) out.push_back(std::move(s));
    }
    return out;
}

}  // namespace hbf::planner
