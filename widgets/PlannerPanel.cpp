#include "PlannerPanel.h"

#include "ParamEditor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace hbf::gui {

PlannerPanel::PlannerPanel(QWidget* parent) : QWidget(parent) {
    runner_ = new PlannerRunner(this);
    history_ = new SearchHistory(this);
    history_->attach(runner_);
    auto* layout = new QVBoxLayout(this);
    problem_ = new QLabel(this);
    problem_->setWordWrap(true);
    problem_->setObjectName(QStringLiteral("plannerProblem"));
    layout->addWidget(problem_);
    layout->addWidget(createSettings());
    layout->addLayout(createButtons());
    layout->addLayout(createHistory());
    stats_ = new QLabel(this);
    stats_->setObjectName(QStringLiteral("plannerStatistics"));
    stats_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    stats_->setWordWrap(true);  // a longer line during a run must not widen the dock
    layout->addWidget(stats_);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    status_->setObjectName(QStringLiteral("plannerStatus"));
    layout->addWidget(status_);
    // Below the buttons, so that opening it never moves them.
    params_ = new ParamEditor(this);
    layout->addWidget(params_);
    connect(params_, &ParamEditor::message, this, &PlannerPanel::message);
    layout->addStretch(1);

    connect(runner_, &PlannerRunner::statisticsChanged, this, &PlannerPanel::updateStatistics);
    connect(runner_, &PlannerRunner::stateChanged, this, &PlannerPanel::updateButtons);
    connect(runner_, &PlannerRunner::finished, this, &PlannerPanel::reportFinished);
    connect(history_, &SearchHistory::changed, this, &PlannerPanel::updateHistory);
    connect(runner_, &PlannerRunner::stateChanged, this, &PlannerPanel::updateHistory);
    setProblem(tr("Nothing to plan yet: open a scene or a blocksworld problem."), {});
}

// Search, heuristic, seed, time limit and expansion limit of the next run.
QGroupBox* PlannerPanel::createSettings() {
    auto* settings = new QGroupBox(tr("Settings"), this);
    auto* form = new QFormLayout(settings);
    search_ = new QComboBox(settings);
    search_->addItem(tr("Greedy best-first (deferred)"), int(planner::SearchKind::GreedyBestFirst));
    search_->addItem(tr("Enforced hill climbing"), int(planner::SearchKind::HillClimbing));
    form->addRow(tr("Search"), search_);
    heuristic_ = new QComboBox(settings);
    heuristic_->addItem(tr("H_FF (relaxed plan length)"), int(planner::HeuristicKind::Ff));
    heuristic_->addItem(tr("H_add"), int(planner::HeuristicKind::Add));
    heuristic_->addItem(tr("H_max"), int(planner::HeuristicKind::Max));
    heuristic_->addItem(tr("H_0 (none)"), int(planner::HeuristicKind::Zero));
    heuristic_->setObjectName(QStringLiteral("plannerHeuristic"));
    form->addRow(tr("Heuristic"), heuristic_);
    seed_ = new QSpinBox(settings);
    seed_->setRange(0, 1'000'000'000);
    seed_->setValue(1);
    seed_->setObjectName(QStringLiteral("plannerSeed"));
    form->addRow(tr("Seed"), seed_);
    timeLimit_ = new QDoubleSpinBox(settings);
    timeLimit_->setRange(0, 3600);
    timeLimit_->setValue(60);
    timeLimit_->setObjectName(QStringLiteral("plannerTimeLimit"));
    timeLimit_->setSuffix(tr(" s"));
    timeLimit_->setSpecialValueText(tr("none"));
    form->addRow(tr("Time limit"), timeLimit_);
    iterations_ = new QSpinBox(settings);
    iterations_->setRange(0, 100'000'000);
    iterations_->setObjectName(QStringLiteral("plannerIterations"));
    iterations_->setSpecialValueText(tr("none"));
    form->addRow(tr("Expansion limit"), iterations_);
    return settings;
}

// Run, Pause, Cancel; Step, Step sampler.
QGridLayout* PlannerPanel::createButtons() {
    auto* buttons = new QGridLayout;
    auto make = [this](const QString& text, const QString& name, const QString& tip) {
        auto* b = new QPushButton(text, this);
        b->setObjectName(name);
        b->setToolTip(tip);
        return b;
    };
    run_ = make(tr("Run"), QStringLiteral("plannerRun"), tr("Plan in the background (F5)"));
    pause_ = make(tr("Pause"), QStringLiteral("plannerPause"), tr("Pause or resume the run (F6)"));
    step_ = make(tr("Step"), QStringLiteral("plannerStep"),
                 tr("One forward expansion while paused (F10)"));
    stepSampler_ = make(tr("Step sampler"), QStringLiteral("plannerStepSampler"),
                        tr("One backward sampler call while paused (F11)"));
    cancel_ = make(tr("Cancel"), QStringLiteral("plannerCancel"), tr("Stop the run (Shift+F5)"));
    buttons->addWidget(run_, 0, 0);
    buttons->addWidget(pause_, 0, 1);
    buttons->addWidget(cancel_, 0, 2);
    buttons->addWidget(step_, 1, 0);
    buttons->addWidget(stepSampler_, 1, 1, 1, 2);
    connect(run_, &QPushButton::clicked, this, &PlannerPanel::run);
    connect(pause_, &QPushButton::clicked, this, &PlannerPanel::pauseOrResume);
    connect(step_, &QPushButton::clicked, this, &PlannerPanel::step);
    connect(stepSampler_, &QPushButton::clicked, this, &PlannerPanel::stepSampler);
    connect(cancel_, &QPushButton::clicked, this, &PlannerPanel::cancel);
    return buttons;
}

// The History row: a slider over the recorded expansions, where it is, and Live.
QLayout* PlannerPanel::createHistory() {
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("History"), this));
    historySlider_ = new QSlider(Qt::Horizontal, this);
    historySlider_->setObjectName(QStringLiteral("plannerHistorySlider"));
    historySlider_->setToolTip(tr("While paused or after a run: scrub back through the expansions; "
                                  "the search docks show the search as it was then"));
    historySlider_->setRange(0, 0);
    historySlider_->setPageStep(50);
    historyLabel_ = new QLabel(this);
    historyLabel_->setObjectName(QStringLiteral("plannerHistoryLabel"));
    // As wide as its widest text from the start, so the dock keeps its width while it changes.
    const QString widest = tr("%1 of %2").arg(99999).arg(99999);
    historyLabel_->setMinimumWidth(historyLabel_->fontMetrics().horizontalAdvance(widest));
    historyLive_ = new QPushButton(tr("Live"), this);
    historyLive_->setObjectName(QStringLiteral("plannerHistoryLive"));
    historyLive_->setToolTip(tr("Show the search as it is now"));
    row->addWidget(historySlider_, 1);
    row->addWidget(historyLabel_);
    row->addWidget(historyLive_);
    connect(historySlider_, &QSlider::valueChanged, this, &PlannerPanel::onHistoryMoved);
    connect(historyLive_, &QPushButton::clicked, history_, &SearchHistory::showLive);
    return row;
}

void PlannerPanel::onHistoryMoved(int value) {
    // The right end is the live search.
    if (value >= history_->expansionCount())
        history_->showLive();
    else
        history_->seek(value);
}

void PlannerPanel::updateHistory() {
    const int count = history_->expansionCount();
    const auto state = runner_->state();
    // Scrubbing needs a search that stands still: paused, or over.
    const bool still =
        state == PlannerRunner::RunState::Paused || state == PlannerRunner::RunState::Finished;
    if (!still && !history_->isLive()) history_->showLive();  // running again: follow it
    {
        const QSignalBlocker block(historySlider_);
        historySlider_->setRange(count > 0 ? 1 : 0, count);
        historySlider_->setValue(history_->shownExpansion());
    }
    historySlider_->setEnabled(still && count > 1);
    historyLive_->setEnabled(!history_->isLive());
    if (history_->isLive()) {
        historyLabel_->setText(count > 0 ? tr("live (%1)").arg(count) : QString());
    } else {
        historyLabel_->setText(tr("%1 of %2").arg(history_->shownExpansion()).arg(count));
    }
    if (history_->isTruncated())
        historyLabel_->setToolTip(
            tr("The history holds the first %1 expansions (its memory bound)").arg(count));
    updateStatistics();
}

void PlannerPanel::reportFinished(const planner::Result& r) {
    QString text = tr("%1 after %2 s: %3 expansions")
                       .arg(QString::fromLatin1(planner::toString(r.status)))
                       .arg(r.stats.timeSeconds, 0, 'f', 3)
                       .arg(r.stats.expansions);
    if (r.solved()) text += tr(", plan of %n action(s)", nullptr, int(r.plan.size()));
    if (!r.message.empty()) text += QStringLiteral(" — ") + QString::fromStdString(r.message);
    status_->setText(text);
    emit message(text);
    emit finished(r);
}

void PlannerPanel::setProblem(const QString& description, PlannerRunner::ProblemFactory factory,
                              std::shared_ptr<const scene::Scene> scene) {
    problem_->setText(description);
    factory_ = std::move(factory);
    scene_ = std::move(scene);
    updateButtons();
    updateStatistics();
}

QString PlannerPanel::applySceneSettings(const scene::PlannerSettings& s) {
    const auto select = [](QComboBox* box, int value) {
        const int index = box->findData(value);
        if (index >= 0) box->setCurrentIndex(index);
    };
    if (s.search) {
        if (const auto kind = planner::parseSearch(*s.search)) select(search_, int(*kind));
    }
    if (s.heuristic) {
        if (const auto kind = planner::parseHeuristic(*s.heuristic)) select(heuristic_, int(*kind));
    }
    QString problem;
    if (s.seed) {
        if (*s.seed <= static_cast<std::uint64_t>(seed_->maximum()))
            seed_->setValue(static_cast<int>(*s.seed));
        else
            problem = tr("The scene's seed %1 is beyond the Seed box (at most %2): `hbf plan` "
                         "runs it.")
                          .arg(*s.seed)
                          .arg(seed_->maximum());
    }
    if (s.timeoutS) timeLimit_->setValue(std::min(*s.timeoutS, timeLimit_->maximum()));
    if (s.maxIterations) {
        iterations_->setValue(static_cast<int>(std::min<std::uint64_t>(
            *s.maxIterations, static_cast<std::uint64_t>(iterations_->maximum()))));
    }
    return problem;
}

planner::PlannerOptions PlannerPanel::options() const {
    planner::PlannerOptions o;
    o.search = planner::SearchKind(search_->currentData().toInt());
    o.heuristic = planner::HeuristicKind(heuristic_->currentData().toInt());
    o.seed = static_cast<std::uint64_t>(seed_->value());
    params_->applySearchOptions(o);
    return o;
}

QPushButton* PlannerPanel::button(const QString& objectName) const {
    return findChild<QPushButton*>(objectName);
}

void PlannerPanel::startRun(PlannerRunner::Start how) {
    const double limit = timeLimit_->value() > 0 ? timeLimit_->value() : -1.0;
    const std::int64_t iterations = iterations_->value() > 0 ? iterations_->value() : -1;
    // Set before start(): its started() signal is where the views take the run's scene.
    runScene_ = scene_;
    runFactory_ = factory_;
    runOptions_ = options();
    runTimeLimit_ = limit;
    runIterations_ = iterations;
    runner_->start(factory_, options(), limit, iterations, how);
}

void PlannerPanel::run() {
    if (!factory_ || runner_->isActive()) return;
    startRun(PlannerRunner::Start::Running);
    emit message(tr("planner started (seed %1)").arg(seed_->value()));
}

void PlannerPanel::pauseOrResume() {
    if (runner_->state() == PlannerRunner::RunState::Running)
        runner_->pause();
    else if (runner_->state() == PlannerRunner::RunState::Paused)
        runner_->resume();
}

void PlannerPanel::step() {
    history_->showLive();  // a step shows the search as it is after it
    if (!runner_->isActive() && factory_) {
        // Step on an idle panel starts a paused run and takes its first expansion.
        startRun(PlannerRunner::Start::StepExpansion);
    } else {
        runner_->stepExpansion();
    }
}

void PlannerPanel::stepSampler() {
    history_->showLive();
    if (!runner_->isActive() && factory_)
        startRun(PlannerRunner::Start::StepSamplerCall);
    else
        runner_->stepSamplerCall();
}

void PlannerPanel::cancel() {
    runner_->cancel();
}

void PlannerPanel::clearResult() {
    runner_->clear();
    history_->clear();  // another document: no slider through the old run
    status_->clear();
}

void PlannerPanel::updateButtons() {
    const auto state = runner_->state();
    const bool active = runner_->isActive();
    // The status line follows the run's state while it is active (the result's line replaces it
    // when the run ends).
    if (state == PlannerRunner::RunState::Running) {
        status_->setText(tr("Running…"));
    } else if (state == PlannerRunner::RunState::Paused) {
        status_->setText(tr("Paused: Step (F10), Step sampler (F11), Resume (F6) or Cancel."));
    }
    run_->setEnabled(factory_ && !active);
    pause_->setEnabled(active);
    pause_->setText(state == PlannerRunner::RunState::Paused ? tr("Resume") : tr("Pause"));
    step_->setEnabled(factory_ && (!active || state == PlannerRunner::RunState::Paused));
    stepSampler_->setEnabled(step_->isEnabled());
    cancel_->setEnabled(active);
    params_->setLocked(active);
    for (QWidget* w :
         std::initializer_list<QWidget*>{search_, heuristic_, seed_, timeLimit_, iterations_}) {
        w->setEnabled(!active);
    }
}

QString PlannerPanel::statisticsText() const {
    return stats_->text();
}

void PlannerPanel::updateStatistics() {
    // Scrubbed back, the counts are those right after the expansion shown, on the planner's clock.
    const bool past = !history_->isLive();
    const int shown = history_->shownExpansion();
    const planner::SearchStatistics& s =
        past ? history_->statisticsAfter(shown) : runner_->statistics();
    const double h = past ? history_->hOf(shown) : runner_->bestH();
    stats_->setText(tr("%12elapsed %1 s · expansions %2 · visited %3 · generated %4\n"
                       "sampler calls %5 · samples %6/%7 · %13 %8\n"
                       "graph: %9 constraints, %10 actions, %11 edges")
                        .arg(past ? s.timeSeconds : runner_->elapsedSeconds(), 0, 'f', 3)
                        .arg(s.expansions)
                        .arg(s.statesVisited)
                        .arg(s.statesGenerated)
                        .arg(s.samplerCalls)
                        .arg(s.samplesAccepted)
                        .arg(s.samplesTried)
                        .arg(std::isinf(h) ? QStringLiteral("∞") : QString::number(h))
                        .arg(s.graphConstraints)
                        .arg(s.graphActions)
                        .arg(s.graphEdges)
                        .arg(past ? tr("[history: after expansion %1, state %2]\n")
                                        .arg(shown)
                                        .arg(history_->stateOf(shown))
                                  : QString())
                        .arg(past ? tr("h") : tr("best h")));
}

}  // namespace hbf::gui
