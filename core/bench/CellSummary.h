#pragma once

#include "bench/Trial.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hbf::bench {

// One row of the paper's table: the trials of one problem file, heuristic and search. Success is
// the share of trials solved with a valid plan; the medians (and the median absolute deviations,
// unscaled) are over the successful trials, NaN when none succeeded.
struct CellSummary {
    std::size_t file = 0;
    std::string problem, heuristic, search;
    int trials = 0, successes = 0;
    int invalid = 0;  // plans the independent validator refused
    int failed = 0;   // children that crashed, hung or errored
    double timeMedian = Trial::kNoValue, timeMad = Trial::kNoValue;
    double lengthMedian = Trial::kNoValue, lengthMad = Trial::kNoValue;
    double visitedMedian = Trial::kNoValue, visitedMad = Trial::kNoValue;

    double successRate() const { return trials ? double(successes) / trials : 0.0; }
};

// The median (the mean of the middle two for an even count); NaN for no values.
double median(std::vector<double> values);
// The median absolute deviation from the median, unscaled; NaN for no values.
double medianAbsoluteDeviation(const std::vector<double>& values);

// One summary per (file, heuristic, search), in the order the trials first name them. Trials not
// run (pending) count in no cell.
std::vector<CellSummary> summarize(const std::vector<Trial>& trials);

}  // namespace hbf::bench
