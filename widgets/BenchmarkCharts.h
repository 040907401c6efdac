#pragma once

#include "bench/Trial.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <vector>

class QChart;

namespace hbf::gui {

// The three charts of the Benchmark dock, as in the paper's slides, drawn from bench::Trial rows:
// the rows `hbf bench` writes and the dock collects, both from bench::BenchmarkRunner. A trial
// counts as solved when its plan passed the independent re-validation (Trial::success()); its
// runtime is the planner's own time (Trial::timeS).
// - success rate (%) per heuristic,
// - a runtime histogram of the solved trials (kRuntimeBins bins from 0 to the slowest), one bar
//   set per heuristic,
// - states visited per heuristic (mean over the solved trials, with the min and the max).
// The caller owns the chart. They need a QApplication (QChart is a QGraphicsWidget); no display is
// needed: QT_QPA_PLATFORM=offscreen works.
constexpr int kRuntimeBins = 10;
QChart* makeSuccessChart(const std::vector<bench::Trial>& rows);
QChart* makeRuntimeChart(const std::vector<bench::Trial>& rows);
QChart* makeVisitedChart(const std::vector<bench::Trial>& rows);

// Writes the three charts as DIR/benchmark-success.png, DIR/benchmark-runtime.png and
// DIR/benchmark-visited.png (`size` pixels each), creating DIR. Returns the files written; on
// failure returns what was written so far and sets `error` (the file and why). This is what
// `hbf bench --plot DIR` calls (docs/gui.md, "Benchmark charts").
QStringList writeBenchmarkCharts(const std::vector<bench::Trial>& rows, const QString& dir,
                                 QSize size = QSize(900, 560), QString* error = nullptr);

}  // namespace hbf::gui
