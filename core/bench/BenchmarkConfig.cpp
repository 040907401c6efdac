#include "bench/BenchmarkConfig.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace hbf::bench {

double BenchmarkConfig::defaultGrace(double timeoutS) {
    return kGraceBaseS + kGraceShare * timeoutS;
}

double BenchmarkConfig::grace() const {
    return graceS < 0 ? defaultGrace(timeoutS) : graceS;
}

std::string problemName(const std::string& file) {
    return std::filesystem::path(file).stem().string();
}

namespace {

void checkConfig(const BenchmarkConfig& c) {
    auto fail = [](const std::string& what) { throw std::invalid_argument("benchmark: " + what); };
    if (c.files.empty()) fail("no problem file");
    if (c.heuristics.empty()) fail("no heuristic");
    if (c.searches.empty()) fail("no search");
    if (c.trialsPerCell < 1) fail("trials per cell must be at least 1");
    if (!(c.timeoutS > 0 && c.timeoutS <= 1e6)) fail("the timeout must be within (0, 1e6] s");
    if (!std::isfinite(c.graceS)) fail("the grace period must be a number of seconds");
    if (c.jobs < 1 || c.jobs > BenchmarkConfig::kMaxJobs) fail("jobs must be within 1..256");
}

}  // namespace

std::vector<Trial> expandTrials(const BenchmarkConfig& config) {
    checkConfig(config);
    std::vector<Trial> trials;
    for (std::size_t f = 0; f < config.files.size(); ++f) {
        for (const std::string& h : config.heuristics) {
            for (const std::string& s : config.searches) {
                for (int i = 0; i < config.trialsPerCell; ++i)
                    trials.push_back(Trial::planned(f, problemName(config.files[f]), h, s,
                                                    config.seedBase + std::uint64_t(i)));
            }
        }
    }
    return trials;
}

}  // namespace hbf::bench
