#pragma once

#include "planner/model/Effect.h"
#include "planner/model/Ids.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hbf::planner {

// A complete assignment: one value id per variable. A value type; the registry interns it.
class State {
  public:
    State() = default;
    explicit State(std::vector<ValueId> values) : values_(std::move(values)) {}

    ValueId operator[](VarId var) const { return values_[static_cast<std::size_t>(var)]; }
    int size() const { return static_cast<int>(values_.size()); }
    const std::vector<ValueId>& values() const { return values_; }

    // The successor under a list of effects (later effects win on the same variable).
    State apply(const std::vector<Effect>& effects) const {
        State next(*this);
        for (const Effect& e : effects) next.values_[static_cast<std::size_t>(e.var)] = e.value;
        return next;
    }
    void set(VarId var, ValueId value) { values_[static_cast<std::size_t>(var)] = value; }

    std::uint64_t hash() const {
        std::uint64_t h = 0x9E3779B97F4A7C15ull ^ values_.size();
        for (ValueId v : values_) {
            h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9E3779B97F4A7C15ull +
                 (h << 6) + (h >> 2);
        }
        return h;
    }
    bool operator==(const State&) const = default;

  private:
    std::vector<ValueId> values_;
};

}  // namespace hbf::planner
