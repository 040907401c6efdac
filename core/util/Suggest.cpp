#include "util/Suggest.h"

#include <algorithm>
#include <cctype>
#include <cstddef>

namespace hbf {

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

}  // namespace

std::string closestName(const std::string& word, const std::vector<std::string>& candidates) {
    if (word.size() > 200) return {};
    std::string best;
    std::size_t bestDistance = 1 + word.size() / 4;
    for (const std::string& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d <= bestDistance && (best.empty() || d < bestDistance)) {
            best = c;
            bestDistance = d;
        }
    }
    return best;
}

}  // namespace hbf
