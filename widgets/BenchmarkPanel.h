#pragma once

#include "BenchmarkCharts.h"
#include "PlannerRunner.h"

#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

class QCheckBox;
class QChartView;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTabWidget;

namespace hbf::gui {

// The Benchmark dock (issue 6): N trials (seeds 1..N) of the open scene per chosen heuristic, run
// one after another on a background thread on an immutable copy of the problem, charted as they
// come (BenchmarkCharts.h): success rate per heuristic, the runtime histogram, states visited.
// Cancel stops the trial under way within the planner's cancel latency. Save Charts writes the
// PNGs that `hbf bench --plot` writes.
class BenchmarkPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kRefreshMs = 250;  // charts redraw at most this often while trials run

    explicit BenchmarkPanel(QWidget* parent = nullptr);
    ~BenchmarkPanel() override;

    // What to benchmark (empty: nothing, `description` says why).
    void setProblem(const QString& description, PlannerRunner::ProblemFactory factory);
    // Starts trials × heuristics runs; false when running already or nothing to run.
    bool start(int trials, const QStringList& heuristics, double timeLimitSeconds);
    void cancel();
    bool isRunning() const { return watcher_.isRunning(); }
    bool waitForFinished(int milliseconds);

    std::vector<TrialRow> rows() const;
    QPushButton* button(const QString& objectName) const;
    QChart* chart(int index) const;  // 0 success, 1 runtime, 2 visited

  public slots:
    void run();  // with the dock's settings

  signals:
    void trialFinished(int done, int total);
    void finished();
    void message(const QString& text);

  private:
    void refresh();
    void updateButtons();

    PlannerRunner::ProblemFactory factory_;
    QLabel* problem_ = nullptr;
    QSpinBox* trials_ = nullptr;
    QDoubleSpinBox* timeLimit_ = nullptr;
    std::vector<QCheckBox*> heuristics_;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* summary_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    std::vector<QChartView*> views_;
    QTimer refresh_;
    QFutureWatcher<void> watcher_;
    mutable std::mutex mutex_;
    std::vector<TrialRow> rows_;
    std::shared_ptr<planner::Control> current_;
    std::atomic<bool> cancelled_{false};
    int total_ = 0;
    std::size_t shown_ = 0;
};

}  // namespace hbf::gui
