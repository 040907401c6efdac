#include "BenchmarkPanel.h"

#include "planner/Planner.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QThread>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace hbf::gui {

BenchmarkPanel::BenchmarkPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    problem_ = new QLabel(tr("Nothing to benchmark: open a scene."), this);
    problem_->setWordWrap(true);
    layout->addWidget(problem_);
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Trials"), this));
    trials_ = new QSpinBox(this);
    trials_->setObjectName(QStringLiteral("benchmarkTrials"));
    trials_->setRange(1, 1000);
    trials_->setValue(10);
    trials_->setToolTip(tr("Runs per heuristic, with seeds 1..N"));
    bar->addWidget(trials_);
    bar->addWidget(new QLabel(tr("Time limit"), this));
    timeLimit_ = new QDoubleSpinBox(this);
    timeLimit_->setObjectName(QStringLiteral("benchmarkTimeLimit"));
    timeLimit_->setRange(0.1, 3600);
    timeLimit_->setValue(30);
    timeLimit_->setSuffix(tr(" s"));
    bar->addWidget(timeLimit_);
    for (const char* h : {"ff", "add", "max", "zero"}) {
        auto* box = new QCheckBox(QString::fromLatin1(h), this);
        box->setObjectName(QStringLiteral("benchmarkHeuristic_%1").arg(QString::fromLatin1(h)));
        box->setChecked(QLatin1String(h) == QLatin1String("ff") ||
                        QLatin1String(h) == QLatin1String("zero"));
        heuristics_.push_back(box);
        bar->addWidget(box);
    }
    run_ = new QPushButton(tr("Run Trials"), this);
    run_->setObjectName(QStringLiteral("benchmarkRun"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName(QStringLiteral("benchmarkCancel"));
    save_ = new QPushButton(tr("Save Charts…"), this);
    save_->setObjectName(QStringLiteral("benchmarkSave"));
    bar->addWidget(run_);
    bar->addWidget(cancel_);
    bar->addWidget(save_);
    bar->addStretch(1);
    layout->addLayout(bar);
    summary_ = new QLabel(tr("No trials yet."), this);
    summary_->setObjectName(QStringLiteral("benchmarkSummary"));
    layout->addWidget(summary_);
    tabs_ = new QTabWidget(this);
    for (const QString& name :
         {tr("Success rate"), tr("Runtime histogram"), tr("States visited")}) {
        auto* view = new QChartView(this);
        view->setRenderHint(QPainter::Antialiasing);
        views_.push_back(view);
        tabs_->addTab(view, name);
    }
    layout->addWidget(tabs_, 1);

    refresh_.setInterval(kRefreshMs);
    connect(&refresh_, &QTimer::timeout, this, &BenchmarkPanel::refresh);
    connect(&watcher_, &QFutureWatcher<void>::finished, this, [this] {
        refresh_.stop();
        refresh();
        updateButtons();
        emit message(tr("benchmark finished: %1").arg(summary_->text()));
        emit finished();
    });
    connect(run_, &QPushButton::clicked, this, &BenchmarkPanel::run);
    connect(cancel_, &QPushButton::clicked, this, &BenchmarkPanel::cancel);
    connect(save_, &QPushButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Save Charts To"), QDir::homePath());
        if (dir.isEmpty()) return;
        QString error;
        const QStringList files = writeBenchmarkCharts(rows(), dir, QSize(900, 560), &error);
        if (!error.isEmpty())
            QMessageBox::critical(this, tr("Cannot save the charts"), error);
        else
            emit message(tr("charts written: %1").arg(files.join(QStringLiteral(", "))));
    });
    refresh();
    updateButtons();
}

BenchmarkPanel::~BenchmarkPanel() {
    cancel();
    watcher_.waitForFinished();
}

void BenchmarkPanel::setProblem(const QString& description, PlannerRunner::ProblemFactory factory) {
    factory_ = std::move(factory);
    problem_->setText(description);
    updateButtons();
}

QPushButton* BenchmarkPanel::button(const QString& objectName) const {
    return findChild<QPushButton*>(objectName);
}

QChart* BenchmarkPanel::chart(int index) const {
    return index >= 0 && index < int(views_.size()) ? views_[std::size_t(index)]->chart() : nullptr;
}

std::vector<TrialRow> BenchmarkPanel::rows() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return rows_;
}

void BenchmarkPanel::run() {
    QStringList hs;
    for (QCheckBox* b : heuristics_)
        if (b->isChecked()) hs << b->text();
    start(trials_->value(), hs, timeLimit_->value());
}

bool BenchmarkPanel::start(int trials, const QStringList& heuristics, double timeLimitSeconds) {
    if (isRunning() || !factory_ || trials < 1 || heuristics.isEmpty()) return false;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        rows_.clear();
    }
    shown_ = std::size_t(-1);
    cancelled_ = false;
    total_ = trials * int(heuristics.size());
    const PlannerRunner::ProblemFactory factory = factory_;
    watcher_.setFuture(QtConcurrent::run([this, factory, trials, heuristics, timeLimitSeconds] {
        // Below the GUI thread, as the planner thread is: drawing and input go first.
        QThread::currentThread()->setPriority(QThread::LowPriority);
        for (const QString& h : heuristics) {
            for (int seed = 1; seed <= trials; ++seed) {
                if (cancelled_) return;
                planner::PlannerOptions options;
                options.heuristic =
                    planner::parseHeuristic(h.toStdString()).value_or(planner::HeuristicKind::Ff);
                options.seed = std::uint64_t(seed);
                auto control = std::make_shared<planner::Control>();
                control->setTimeLimit(timeLimitSeconds);
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    current_ = control;
                }
                TrialRow row;
                row.heuristic = h;
                row.seed = std::uint64_t(seed);
                QElapsedTimer clock;
                clock.start();
                try {
                    const std::unique_ptr<planner::Problem> problem = factory();
                    const planner::Result r = planner::Planner(options).solve(*problem, *control);
                    row.solved = r.solved();
                    row.visited = r.stats.statesVisited;
                    row.expanded = r.stats.statesExpanded;
                    row.status = QString::fromLatin1(planner::toString(r.status));
                } catch (const std::exception& e) {
                    row.status = QStringLiteral("error: %1").arg(QString::fromUtf8(e.what()));
                }
                row.seconds = double(clock.nsecsElapsed()) / 1e9;
                std::lock_guard<std::mutex> lock(mutex_);
                current_.reset();
                if (!cancelled_) rows_.push_back(row);
            }
        }
    }));
    refresh_.start();
    updateButtons();
    emit message(tr("benchmark started: %1 trial(s) × %2")
                     .arg(trials)
                     .arg(heuristics.join(QStringLiteral(", "))));
    return true;
}

void BenchmarkPanel::cancel() {
    cancelled_ = true;
    std::lock_guard<std::mutex> lock(mutex_);
    if (current_) current_->cancel();
}

bool BenchmarkPanel::waitForFinished(int milliseconds) {
    QElapsedTimer clock;
    clock.start();
    while (isRunning() && clock.elapsed() < milliseconds) QThread::msleep(5);
    return !isRunning();
}

void BenchmarkPanel::refresh() {
    const std::vector<TrialRow> rs = rows();
    if (rs.size() == shown_) return;  // nothing new: do not redraw
    shown_ = rs.size();
    // Each chart is rebuilt from the rows (a few dozen bars); the old one goes with setChart.
    QChart* charts[] = {makeSuccessChart(rs), makeRuntimeChart(rs), makeVisitedChart(rs)};
    for (std::size_t i = 0; i < views_.size(); ++i) {
        QChart* old = views_[i]->chart();
        views_[i]->setChart(charts[i]);
        delete old;
    }
    int solved = 0;
    double seconds = 0;
    for (const TrialRow& r : rs) {
        solved += r.solved ? 1 : 0;
        seconds += r.seconds;
    }
    summary_->setText(rs.empty() && !isRunning()
                          ? tr("No trials yet.")
                          : tr("%1 of %2 trial(s) done, %3 solved, %4 s in all")
                                .arg(rs.size())
                                .arg(isRunning() ? total_ : int(rs.size()))
                                .arg(solved)
                                .arg(seconds, 0, 'f', 2));
    if (!rs.empty()) emit trialFinished(int(rs.size()), total_);
}

void BenchmarkPanel::updateButtons() {
    const bool running = isRunning();
    run_->setEnabled(factory_ && !running);
    cancel_->setEnabled(running);
    save_->setEnabled(!running);
    trials_->setEnabled(!running);
    timeLimit_->setEnabled(!running);
    for (QCheckBox* b : heuristics_) b->setEnabled(!running);
}

}  // namespace hbf::gui
