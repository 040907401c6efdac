#pragma once

#include "bench/BenchmarkRunner.h"
#include "bench/Trial.h"

#include <QString>
#include <QStringList>
#include <QThread>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <vector>

class QChart;
class QChartView;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTemporaryDir;

namespace hbf::scene {
struct Scene;
}

namespace hbf::gui {

class BenchmarkWorker;

// The Benchmark dock: N trials (seeds 1..N) of the open scene per chosen heuristic, run by
// bench::BenchmarkRunner as `hbf bench` runs them: the scene as it is when Run Trials is pressed is
// written to a file, every trial is a child `hbf plan` process of this executable, J at a time,
// every solved plan is re-validated independently, and the runtime is the planner's own time. The
// runner works on a QThread of the dock's own (BenchmarkWorker); its trials come back by queued
// signals and are charted as they come (BenchmarkCharts.h): success rate per heuristic, the
// runtime histogram, states visited. Cancel kills the trials under way and drops them. Save Charts
// writes the PNGs that `hbf bench --plot` writes.
class BenchmarkPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kRefreshMs = 250;  // charts redraw at most this often while trials run
    // The settings column's width, and the smallest chart that keeps its axes readable (px).
    static constexpr int kSettingsWidth = 160;
    static constexpr int kChartMinimumWidth = 320;
    static constexpr int kChartMinimumHeight = 160;

    explicit BenchmarkPanel(QWidget* parent = nullptr);
    ~BenchmarkPanel() override;

    // What to benchmark (null: nothing, `description` says why): a tabletop scene as it is (it is
    // written to a file for the trials when they start), or a problem file run as it is on disk.
    void setProblem(const QString& description, std::shared_ptr<const scene::Scene> scene);
    void setProblemFile(const QString& description, const QString& path);
    // The `hbf` executable the trials run (`hbf plan`); QCoreApplication::applicationFilePath() by
    // default, which is hbf itself in the workbench.
    void setExecutable(const QString& path) { executable_ = path; }
    QString executable() const { return executable_; }

    // Starts trials × heuristics runs, `jobs` at a time; false when running already, when there is
    // nothing to run, or when the scene cannot be written for the children (message() says why).
    bool start(int trials, const QStringList& heuristics, double timeLimitSeconds, int jobs = 1);
    void cancel();
    // Cancels a run and forgets every trial (another scene was opened): the charts go empty.
    void clearTrials();
    // The scene the trials shown ran on (null when there are none, or for a problem file).
    std::shared_ptr<const scene::Scene> trialsScene() const { return trialsScene_; }
    bool isRunning() const { return running_; }
    // Processes events until the run has finished (or `milliseconds` have passed).
    bool waitForFinished(int milliseconds);

    // The finished trials (not the cancelled ones): in the order they finished while the run goes,
    // in table order once it has finished.
    std::vector<bench::Trial> rows() const { return rows_; }
    // The whole last run (every trial, the table); empty before the first run ends.
    const bench::BenchmarkResult& lastResult() const { return last_; }
    QPushButton* button(const QString& objectName) const;
    QChart* chart(int index) const;  // 0 success, 1 runtime, 2 visited

  public slots:
    void run();  // with the dock's settings

  signals:
    void trialFinished(int done, int total);
    void finished();
    void message(const QString& text);
    void startRunner(const hbf::bench::BenchmarkConfig& config);  // to the worker, queued

  private:
    void buildControls();
    QWidget* buildSettings();
    void connectWorker();
    bool writeSnapshot(QString* error);
    bool hasProblem() const { return scene_ || !problemFile_.isEmpty(); }
    void onTrialFinished(const bench::Trial& trial);
    void onFinished(const bench::BenchmarkResult& result);
    void onFailed(const QString& why);
    void endRun();
    void saveCharts();
    void refresh();
    void updateButtons();

    std::shared_ptr<const scene::Scene> scene_, trialsScene_;
    QString problemFile_;
    QString executable_;
    QLabel* problem_ = nullptr;
    QSpinBox* trials_ = nullptr;
    QDoubleSpinBox* timeLimit_ = nullptr;
    QSpinBox* jobs_ = nullptr;
    std::vector<QCheckBox*> heuristics_;
    QPushButton* run_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* summary_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    std::vector<QChartView*> views_;
    QTimer refresh_;
    QThread thread_;
    BenchmarkWorker* worker_ = nullptr;  // lives on thread_
    std::unique_ptr<QTemporaryDir> snapshotDir_;
    QString snapshotFile_;
    bool running_ = false;
    std::vector<bench::Trial> rows_;
    bench::BenchmarkResult last_;
    int total_ = 0;
    std::size_t shown_ = 0;
};

}  // namespace hbf::gui
