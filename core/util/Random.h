#pragma once

#include <array>
#include <cstdint>

namespace hbf {

// The one random-number engine of the project (docs/architecture.md): xoshiro256** seeded through
// splitmix64. Distributions are implemented here rather than with <random>'s, whose output is
// implementation-defined: the same seed must give the same plan on every standard library.
class Rng {
public:
    explicit Rng(std::uint64_t seed = 1);

    std::uint64_t next();                        // 64 uniformly random bits
    double uniform01();                          // [0, 1)
    double uniform(double lo, double hi);        // [lo, hi)
    std::uint64_t below(std::uint64_t n);        // [0, n), unbiased; n > 0
    double normal();                             // standard normal (Marsaglia polar method)

    // An independent engine for a sub-computation (one sampler, one motion query) derived from this
    // engine's current state and a stream id. Advances this engine by one step.
    Rng fork(std::uint64_t stream);

    std::uint64_t seed() const { return seed_; }

private:
    std::array<std::uint64_t, 4> s_{};
    std::uint64_t seed_ = 0;
    bool haveSpare_ = false;
    double spare_ = 0.0;
};

}  // namespace hbf
