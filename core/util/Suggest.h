#pragma once

#include <string>
#include <vector>

namespace hbf {

// The candidate closest to `word` by edit distance (case-insensitive), when it is close enough to
// be a likely typo (distance at most 1 + length/4); empty otherwise. For "did you mean" hints.
std::string closestName(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace hbf
