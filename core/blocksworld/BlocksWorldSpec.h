#pragma once

#include <string>
#include <vector>

namespace hbf::blocksworld {

// A blocks-world problem as written in a file: stacks listed bottom to top. Every block appears
// once in `initial`; `goal` stacks are partial (each listed block rests on the one before it, the
// first on the table) and may leave blocks out.
struct BlocksWorldSpec {
    std::string name;
    std::vector<std::vector<std::string>> initial;
    std::vector<std::vector<std::string>> goal;
};

// Reverse a tower of `height` blocks among `blocks` (the others on the table): the author's
// restack(n, height). Blocks are named b1..bN, the tower is b1 (bottom) .. bH (top).
BlocksWorldSpec restackSpec(int blocks, int height);

}  // namespace hbf::blocksworld
