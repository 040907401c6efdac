#include "BenchmarkPanel.h"

#include "BenchmarkCharts.h"
#include "BenchmarkWorker.h"

#include "scene/Scene.h"
#include "scene/SceneWriter.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>

#include <algorithm>

namespace hbf::gui {
namespace {

// A scene that names files (a URDF, meshes) must be written in its own folder: the loader only
// follows paths that stay inside the scene's folder.
bool referencesFiles(const scene::Scene& s) {
    auto mesh = [](const auto& body) { return body.shape.shape.kind == geometry::ShapeKind::Mesh; };
    return !s.robot.urdf.empty() || std::any_of(s.fixtures.begin(), s.fixtures.end(), mesh) ||
           std::any_of(s.objects.begin(), s.objects.end(), mesh);
}

}  // namespace

BenchmarkPanel::BenchmarkPanel(QWidget* parent)
    : QWidget(parent), executable_(QCoreApplication::applicationFilePath()) {
    qRegisterMetaType<bench::BenchmarkConfig>();
    qRegisterMetaType<bench::Trial>();
    qRegisterMetaType<bench::BenchmarkResult>();
    buildControls();
    connectWorker();
    refresh();
    updateButtons();
}

BenchmarkPanel::~BenchmarkPanel() {
    cancel();
    thread_.quit();
    thread_.wait();
    if (!snapshotFile_.isEmpty() && !snapshotDir_) QFile::remove(snapshotFile_);
}

// The settings and buttons in a narrow column on the left, the charts beside them: the charts get
// the dock's whole height, and the dock's minimum width stays that of the column.
void BenchmarkPanel::buildControls() {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    // The column scrolls when the dock is lower than it, so it never sets the dock's height.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(buildSettings());
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setFixedWidth(kSettingsWidth + scroll->verticalScrollBar()->sizeHint().width() + 8);
    layout->addWidget(scroll);
    tabs_ = new QTabWidget(this);
    for (const QString& name :
         {tr("Success rate"), tr("Runtime histogram"), tr("States visited")}) {
        auto* view = new QChartView(this);
        view->setRenderHint(QPainter::Antialiasing);
        view->setMinimumSize(kChartMinimumWidth, kChartMinimumHeight);
        views_.push_back(view);
        tabs_->addTab(view, name);
    }
    layout->addWidget(tabs_, 1);
}

// Top to bottom: the buttons and the summary (always in view), then the settings, then what is
// benchmarked.
QWidget* BenchmarkPanel::buildSettings() {
    auto* column = new QWidget(this);
    auto* form = new QFormLayout(column);
    form->setContentsMargins(0, 0, 0, 0);
    form->setRowWrapPolicy(QFormLayout::WrapAllRows);  // labels above fields: a narrow column
    auto button = [&](const QString& text, const char* name) {
        auto* b = new QPushButton(text, column);
        b->setObjectName(QLatin1String(name));
        return b;
    };
    run_ = button(tr("Run Trials"), "benchmarkRun");
    cancel_ = button(tr("Cancel"), "benchmarkCancel");
    save_ = button(tr("Save Charts…"), "benchmarkSave");
    form->addRow(run_);
    form->addRow(cancel_);
    form->addRow(save_);
    summary_ = new QLabel(tr("No trials yet."), column);
    summary_->setObjectName(QStringLiteral("benchmarkSummary"));
    summary_->setWordWrap(true);
    summary_->setFixedWidth(kSettingsWidth);
    form->addRow(summary_);
    auto spin = [&](const QString& label, const char* name, int max, int value,
                    const QString& tip) {
        auto* box = new QSpinBox(column);
        box->setObjectName(QLatin1String(name));
        box->setRange(1, max);
        box->setValue(value);
        box->setToolTip(tip);
        form->addRow(label, box);
        return box;
    };
    trials_ =
        spin(tr("Trials"), "benchmarkTrials", 1000, 10, tr("Runs per heuristic, with seeds 1..N"));
    timeLimit_ = new QDoubleSpinBox(column);
    timeLimit_->setObjectName(QStringLiteral("benchmarkTimeLimit"));
    timeLimit_->setRange(0.1, 3600);
    timeLimit_->setValue(30);
    timeLimit_->setSuffix(tr(" s"));
    form->addRow(tr("Time limit"), timeLimit_);
    jobs_ = spin(tr("Jobs"), "benchmarkJobs", std::max(1, QThread::idealThreadCount()), 1,
                 tr("Trials run at a time, each its own process"));
    auto* grid = new QGridLayout;
    for (const char* h : {"ff", "add", "max", "zero"}) {
        auto* box = new QCheckBox(QString::fromLatin1(h), column);
        box->setObjectName(QStringLiteral("benchmarkHeuristic_%1").arg(QString::fromLatin1(h)));
        box->setChecked(QLatin1String(h) == QLatin1String("ff") ||
                        QLatin1String(h) == QLatin1String("zero"));
        const int i = int(heuristics_.size());
        grid->addWidget(box, i / 2, i % 2);
        heuristics_.push_back(box);
    }
    form->addRow(tr("Heuristics"), grid);
    problem_ = new QLabel(tr("Nothing to benchmark: open a scene."), column);
    problem_->setWordWrap(true);
    problem_->setFixedWidth(kSettingsWidth);
    form->addRow(problem_);
    return column;
}

void BenchmarkPanel::connectWorker() {
    worker_ = new BenchmarkWorker;
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(this, &BenchmarkPanel::startRunner, worker_, &BenchmarkWorker::run,
            Qt::QueuedConnection);
    connect(
        worker_, &BenchmarkWorker::trialFinished, this,
        [this](int, const bench::Trial& t) { onTrialFinished(t); }, Qt::QueuedConnection);
    connect(worker_, &BenchmarkWorker::finished, this, &BenchmarkPanel::onFinished,
            Qt::QueuedConnection);
    connect(worker_, &BenchmarkWorker::failed, this, &BenchmarkPanel::onFailed,
            Qt::QueuedConnection);
    // The worker waits on its children's pipes; the GUI thread stays free for drawing and input.
    thread_.start(QThread::LowPriority);

    refresh_.setInterval(kRefreshMs);
    connect(&refresh_, &QTimer::timeout, this, &BenchmarkPanel::refresh);
    connect(run_, &QPushButton::clicked, this, &BenchmarkPanel::run);
    connect(cancel_, &QPushButton::clicked, this, &BenchmarkPanel::cancel);
    connect(save_, &QPushButton::clicked, this, &BenchmarkPanel::saveCharts);
}

void BenchmarkPanel::saveCharts() {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Save Charts To"), QDir::homePath());
    if (dir.isEmpty()) return;
    QString error;
    const QStringList files = writeBenchmarkCharts(rows(), dir, QSize(900, 560), &error);
    if (!error.isEmpty())
        QMessageBox::critical(this, tr("Cannot save the charts"), error);
    else
        emit message(tr("charts written: %1").arg(files.join(QStringLiteral(", "))));
}

void BenchmarkPanel::setProblem(const QString& description,
                                std::shared_ptr<const scene::Scene> scene) {
    scene_ = std::move(scene);
    problemFile_.clear();
    problem_->setText(description);
    updateButtons();
}

void BenchmarkPanel::setProblemFile(const QString& description, const QString& path) {
    scene_.reset();
    problemFile_ = path;
    problem_->setText(description);
    updateButtons();
}

QPushButton* BenchmarkPanel::button(const QString& objectName) const {
    return findChild<QPushButton*>(objectName);
}

QChart* BenchmarkPanel::chart(int index) const {
    return index >= 0 && index < int(views_.size()) ? views_[std::size_t(index)]->chart() : nullptr;
}

void BenchmarkPanel::run() {
    QStringList hs;
    for (QCheckBox* b : heuristics_)
        if (b->isChecked()) hs << b->text();
    start(trials_->value(), hs, timeLimit_->value(), jobs_->value());
}

// The children plan a file: the scene as it is now, in a temporary folder, or (when it names
// files of its own) hidden in its own folder. Removed when the run ends.
bool BenchmarkPanel::writeSnapshot(QString* error) {
    snapshotDir_.reset();
    if (referencesFiles(*scene_) && !scene_->baseDir.empty()) {
        snapshotFile_ = QDir(QString::fromStdString(scene_->baseDir.string()))
                            .filePath(QStringLiteral(".hbf-benchmark-%1.json")
                                          .arg(QCoreApplication::applicationPid()));
    } else {
        snapshotDir_ = std::make_unique<QTemporaryDir>();
        if (!snapshotDir_->isValid()) {
            *error = tr("cannot create a temporary folder: %1").arg(snapshotDir_->errorString());
            return false;
        }
        snapshotFile_ = snapshotDir_->filePath(QStringLiteral("scene.json"));
    }
    try {
        scene::saveScene(*scene_, snapshotFile_.toStdString());
    } catch (const std::exception& e) {
        *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

bool BenchmarkPanel::start(int trials, const QStringList& heuristics, double timeLimitSeconds,
                           int jobs) {
    if (running_ || !hasProblem() || trials < 1 || heuristics.isEmpty()) return false;
    QString error;
    if (scene_ && !writeSnapshot(&error)) {
        emit message(tr("cannot benchmark: %1").arg(error));
        return false;
    }
    bench::BenchmarkConfig config;
    config.files = {(scene_ ? snapshotFile_ : problemFile_).toStdString()};
    for (const QString& h : heuristics) config.heuristics.push_back(h.toStdString());
    config.searches = {"gbfs"};
    config.trialsPerCell = trials;
    config.seedBase = 1;
    config.timeoutS = timeLimitSeconds;
    config.jobs = std::clamp(jobs, 1, bench::BenchmarkConfig::kMaxJobs);
    config.executable = executable_.toStdString();
    rows_.clear();
    trialsScene_ = scene_;
    shown_ = std::size_t(-1);
    total_ = trials * int(heuristics.size());
    running_ = true;
    emit startRunner(config);
    refresh_.start();
    updateButtons();
    emit message(tr("benchmark started: %1 trial(s) × %2, %3 at a time")
                     .arg(trials)
                     .arg(heuristics.join(QStringLiteral(", ")))
                     .arg(config.jobs));
    return true;
}

void BenchmarkPanel::cancel() {
    if (running_) worker_->cancel();
}

void BenchmarkPanel::clearTrials() {
    if (running_) {
        worker_->cancel();
        waitForFinished(10000);
    }
    rows_.clear();
    last_ = {};
    trialsScene_.reset();
    total_ = 0;
    shown_ = std::size_t(-1);
    refresh();
}

bool BenchmarkPanel::waitForFinished(int milliseconds) {
    QElapsedTimer clock;
    clock.start();
    while (running_ && clock.elapsed() < milliseconds)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return !running_;
}

void BenchmarkPanel::onTrialFinished(const bench::Trial& trial) {
    if (trial.status == bench::TrialStatus::Cancelled) return;
    rows_.push_back(trial);
    if (trial.failedLoudly()) {
        const QString what = trial.status == bench::TrialStatus::Invalid
                                 ? QStringLiteral("INVALID PLAN")
                                 : QString::fromLatin1(bench::toString(trial.status));
        emit message(tr("benchmark: %1 seed %2: %3: %4")
                         .arg(QString::fromStdString(trial.heuristic))
                         .arg(trial.seed)
                         .arg(what, QString::fromStdString(trial.message)));
    }
}

void BenchmarkPanel::onFinished(const bench::BenchmarkResult& result) {
    last_ = result;
    rows_.clear();
    for (const bench::Trial& t : result.trials)
        if (t.status != bench::TrialStatus::Pending && t.status != bench::TrialStatus::Cancelled)
            rows_.push_back(t);
    endRun();
    if (!result.keptFolder.empty())
        emit message(tr("benchmark: INVALID PLANS: the trials' plans and output are kept in %1")
                         .arg(QString::fromStdString(result.keptFolder)));
    emit message(tr("benchmark finished: %1").arg(summary_->text()));
    emit finished();
}

void BenchmarkPanel::onFailed(const QString& why) {
    endRun();
    emit message(tr("cannot benchmark: %1").arg(why));
    emit finished();
}

void BenchmarkPanel::endRun() {
    running_ = false;
    if (!snapshotDir_ && !snapshotFile_.isEmpty()) QFile::remove(snapshotFile_);
    snapshotDir_.reset();
    snapshotFile_.clear();
    refresh_.stop();
    shown_ = std::size_t(-1);
    refresh();
    updateButtons();
}

void BenchmarkPanel::refresh() {
    if (rows_.size() == shown_) return;  // nothing new: do not redraw
    shown_ = rows_.size();
    // Each chart is rebuilt from the rows (a few dozen bars); the old one goes with setChart.
    QChart* charts[] = {makeSuccessChart(rows_), makeRuntimeChart(rows_), makeVisitedChart(rows_)};
    for (std::size_t i = 0; i < views_.size(); ++i) {
        QChart* old = views_[i]->chart();
        views_[i]->setChart(charts[i]);
        delete old;
    }
    int solved = 0, invalid = 0, failed = 0;
    double seconds = 0;
    for (const bench::Trial& r : rows_) {
        solved += r.success() ? 1 : 0;
        invalid += r.status == bench::TrialStatus::Invalid ? 1 : 0;
        failed += r.childFailed() ? 1 : 0;
        if (r.success()) seconds += r.timeS;
    }
    QString text = rows_.empty() && !running_
                       ? tr("No trials yet.")
                       : tr("%1 of %2 trial(s) done, %3 solved (%4 s of planning)")
                             .arg(rows_.size())
                             .arg(running_ ? total_ : int(rows_.size()))
                             .arg(solved)
                             .arg(seconds, 0, 'f', 2);
    if (invalid) text += tr(", %1 INVALID plan(s)").arg(invalid);
    if (failed) text += tr(", %1 crashed/hung/error").arg(failed);
    summary_->setText(text);
    if (!rows_.empty()) emit trialFinished(int(rows_.size()), total_);
}

void BenchmarkPanel::updateButtons() {
    run_->setEnabled(hasProblem() && !running_);
    cancel_->setEnabled(running_);
    save_->setEnabled(!running_);
    trials_->setEnabled(!running_);
    timeLimit_->setEnabled(!running_);
    jobs_->setEnabled(!running_);
    for (QCheckBox* b : heuristics_) b->setEnabled(!running_);
}

}  // namespace hbf::gui
