#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <vector>

class QChart;

namespace hbf::gui {

// One benchmark trial: what `hbf bench` prints per run and the Benchmark dock collects.
struct TrialRow {
    QString heuristic;  // ff, add, max, zero (the charts' categories, in first-seen order)
    std::uint64_t seed = 0;
    bool solved = false;
    double seconds = 0;         // wall time of the run
    std::int64_t visited = 0;   // states visited
    std::int64_t expanded = 0;  // states expanded
    QString status;             // planner::PlanStatus as text
};

// The three charts of the Benchmark dock (issue 6), as in the paper's slides:
// - success rate (%) per heuristic,
// - a runtime histogram of the solved trials (kRuntimeBins bins from 0 to the slowest), one bar
//   set per heuristic,
// - states visited per heuristic (mean over the solved trials, with the min and the max).
// The caller owns the chart. They need a QApplication (QChart is a QGraphicsWidget); no display is
// needed: QT_QPA_PLATFORM=offscreen works.
constexpr int kRuntimeBins = 10;
QChart* makeSuccessChart(const std::vector<TrialRow>& rows);
QChart* makeRuntimeChart(const std::vector<TrialRow>& rows);
QChart* makeVisitedChart(const std::vector<TrialRow>& rows);

// Writes the three charts as DIR/benchmark-success.png, DIR/benchmark-runtime.png and
// DIR/benchmark-visited.png (`size` pixels each), creating DIR. Returns the files written; on
// failure returns what was written so far and sets `error` (the file and why). This is what
// `hbf bench --plot DIR` calls (docs/gui.md, "Benchmark charts").
QStringList writeBenchmarkCharts(const std::vector<TrialRow>& rows, const QString& dir,
                                 QSize size = QSize(900, 560), QString* error = nullptr);

}  // namespace hbf::gui
