#include "bench/CellSummary.h"

#include <algorithm>
#include <cmath>

namespace hbf::bench {

double median(std::vector<double> values) {
    if (values.empty()) return Trial::kNoValue;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double medianAbsoluteDeviation(const std::vector<double>& values) {
    const double m = median(values);
    std::vector<double> deviations;
    deviations.reserve(values.size());
    for (double x : values) deviations.push_back(std::abs(x - m));
    return median(std::move(deviations));
}

namespace {

bool sameCell(const CellSummary& c, const Trial& t) {
    return c.file == t.file && c.heuristic == t.heuristic && c.search == t.search;
}

void finishCell(CellSummary& c, const std::vector<Trial>& trials) {
    std::vector<double> times, lengths, visited;
    for (const Trial& t : trials) {
        if (!sameCell(c, t) || t.status == TrialStatus::Pending) continue;
        ++c.trials;
        if (t.status == TrialStatus::Invalid) ++c.invalid;
        if (t.childFailed()) ++c.failed;
        if (!t.success()) continue;
        ++c.successes;
        times.push_back(t.timeS);
        lengths.push_back(static_cast<double>(t.length));
        visited.push_back(static_cast<double>(t.visited));
    }
    c.timeMedian = median(times);
    c.timeMad = medianAbsoluteDeviation(times);
    c.lengthMedian = median(lengths);
    c.lengthMad = medianAbsoluteDeviation(lengths);
    c.visitedMedian = median(visited);
    c.visitedMad = medianAbsoluteDeviation(visited);
}

}  // namespace

std::vector<CellSummary> summarize(const std::vector<Trial>& trials) {
    std::vector<CellSummary> cells;
    for (const Trial& t : trials) {
        const bool known = std::any_of(cells.begin(), cells.end(),
                                       [&](const CellSummary& c) { return sameCell(c, t); });
        if (known) continue;
        CellSummary c;
        c.file = t.file;
        c.problem = t.problem;
        c.heuristic = t.heuristic;
        c.search = t.search;
        cells.push_back(std::move(c));
    }
    for (CellSummary& c : cells) finishCell(c, trials);
    return cells;
}

}  // namespace hbf::bench
