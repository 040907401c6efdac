#pragma once

#include "blocksworld/BlocksWorldSpec.h"
#include "planner/model/Problem.h"

#include <memory>
#include <string>
#include <vector>

namespace hbf::blocksworld {

// The classic 4-operator blocks world with a hand, in the hybrid model (the author's
// discrete/blocks_world encoding): variables on(b) ∈ {table, held, <other blocks>},
// clear(b) ∈ {no, yes} and holding ∈ {none, <blocks>}; templates pick(b) (from the table),
// place(b) (on the table), unstack(b, c) and stack(b, c). One sampler per equality constraint
// yields, in one batch, every action whose effects achieve it, then reports itself exhausted.
class BlocksWorldDomain {
  public:
    // Throws std::invalid_argument naming the problem (a block twice, an unknown goal block, ...).
    explicit BlocksWorldDomain(BlocksWorldSpec spec);

    std::unique_ptr<planner::Problem> makeProblem() const;
    const BlocksWorldSpec& spec() const { return spec_; }
    const std::vector<std::string>& blocks() const { return blocks_; }

  private:
    BlocksWorldSpec spec_;
    std::vector<std::string> blocks_;
};

}  // namespace hbf::blocksworld
