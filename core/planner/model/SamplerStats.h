#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hbf::planner {

// What one sampler call (or a sampler's whole life) did: candidates tried, accepted, and rejected
// by reason ("no IK solution", "in collision with the cabinet", "outside region"). The reasons are
// what the "why did it fail?" report shows. Reasons keep first-seen order (deterministic output).
struct SamplerStats {
    std::int64_t tried = 0;
    std::int64_t accepted = 0;
    std::vector<std::pair<std::string, std::int64_t>> rejected;

    void reject(const std::string& reason, std::int64_t count = 1) {
        tried += count;
        for (auto& [r, n] : rejected) {
            if (r == reason) {
                n += count;
                return;
            }
        }
        rejected.emplace_back(reason, count);
    }
    void accept(std::int64_t count = 1) {
        tried += count;
        accepted += count;
    }
    std::int64_t rejectedTotal() const {
        std::int64_t n = 0;
        for (const auto& r : rejected) n += r.second;
        return n;
    }
    void merge(const SamplerStats& other) {
        tried += other.tried;
        accepted += other.accepted;
        for (const auto& [r, n] : other.rejected) {
            bool found = false;
            for (auto& [r2, n2] : rejected) {
                if (r2 == r) {
                    n2 += n;
                    found = true;
                    break;
                }
            }
            if (!found) rejected.emplace_back(r, n);
        }
    }
    bool operator==(const SamplerStats&) const = default;
};

}  // namespace hbf::planner
