// MainWindow's "one document, one run" (docs/gui.md, "One document, one run"): everything derived
// from a run or a benchmark belongs to the open document; another document clears it, an edit
// marks it stale. Also the window-wide handling of Undo/Redo from fields and the entity names
// of the status bar.
#include "MainWindow.h"

#include "ApproximatePlanModel.h"
#include "BackwardSearchPanel.h"
#include "BenchmarkPanel.h"
#include "EntityId.h"
#include "ForwardSearchModel.h"
#include "GhostController.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SceneView.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLabel>
#include <QStatusBar>
#include <QVBoxLayout>

namespace hbf::gui {

QWidget* MainWindow::withBanner(QWidget* content, bool trials) {
    auto* box = new QWidget(this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* banner = new QLabel(
        trials ? tr("These trials ran on the scene before your last edit: Run Trials again to "
                    "benchmark the scene as it is.")
               : tr("From the scene before your last edit: run again (F5) to see the scene as it "
                    "is now."),
        box);
    banner->setObjectName(QStringLiteral("staleBanner"));
    banner->setWordWrap(true);
    banner->setMargin(4);
    banner->setStyleSheet(QStringLiteral("background: #f5d76e; color: #3d3000;"));
    banner->hide();
    layout->addWidget(banner);
    layout->addWidget(content, 1);
    (trials ? trialBanners_ : runBanners_).append(banner);
    return box;
}

// The run's scene is the snapshot the planner got; the trials' the one Run Trials wrote. An undo
// back to that scene makes them current again.
void MainWindow::updateStaleness() {
    const bool runStale = shownRunScene_ && !(*shownRunScene_ == document_->scene());
    const auto trials = bench_->trialsScene();
    trialsStale_ = trials && !(*trials == document_->scene());
    if (runStale && !runStale_) ghosts_->clear();  // old values over the new scene mislead
    runStale_ = runStale;
    for (QLabel* b : runBanners_) b->setVisible(runStale_);
    for (QLabel* b : trialBanners_) b->setVisible(trialsStale_);
}

void MainWindow::forgetRun() {
    PlannerRunner* runner = planner_->runner();
    if (runner->isActive()) {
        runner->cancel();
        runner->waitForFinished(5000);  // its last batches and result arrive before the clearing
    }
    planner_->clearResult();
    backward_->clear();
    backward_->setMode(BackwardSearchPanel::Mode::Graph);
    backward_->setScene({});
    forwardModel_->clear();
    approximateModel_->clear();
    approximateCaption_->setText(tr("No approximate plan yet: it appears here, action by action, "
                                    "while the planner expands states."));
    ghosts_->forgetRun();
    plan_->clear();
    bench_->clearTrials();
    shownRunScene_.reset();
    updateStaleness();
}

void MainWindow::connectRunOwnership() {
    PlannerRunner* runner = planner_->runner();
    connect(runner, &PlannerRunner::started, this, [this] {
        shownRunScene_ = planner_->runScene();
        updateStaleness();
    });
    // A later successful run leaves the "why it failed" report for the graph.
    connect(runner, &PlannerRunner::finished, this, [this](const planner::Result& r) {
        if (r.solved()) backward_->setMode(BackwardSearchPanel::Mode::Graph);
    });
    connect(bench_, &BenchmarkPanel::finished, this, &MainWindow::updateStaleness);
    connect(bench_, &BenchmarkPanel::trialFinished, this, &MainWindow::updateStaleness);
    // The ghosts are the search's, not the plan's: playing the plan hides them.
    connect(plan_, &PlanPanel::timeChanged, ghosts_, &GhostController::clear);
    connect(ghosts_, &GhostController::ghostsChanged, this, [this](int robots, int objects) {
        ghostLegend_->setVisible(robots + objects > 0);
        ghostLegend_->setText(
            tr("Ghosts: %1 robot configuration(s), %2 object pose(s)").arg(robots).arg(objects));
    });
}

void MainWindow::commitFocusedField() {
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(QApplication::focusWidget()))
        if (spin->window() == this) spin->interpretText();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::ShortcutOverride) {
        auto* spin = qobject_cast<QAbstractSpinBox*>(watched);
        const auto* key = static_cast<QKeyEvent*>(event);
        const bool undoRedo = key->matches(QKeySequence::Undo) ||
                              key->matches(QKeySequence::Redo) ||
                              key->keyCombination() == QKeyCombination(Qt::CTRL | Qt::Key_Y);
        if (spin && undoRedo && spin->window() == this) {
            // The typed value becomes an edit first; then the window's Undo / Redo take the key
            // (a spin box's own text undo would swallow it and leave the document untouched).
            spin->interpretText();
            event->ignore();
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

QString MainWindow::describeEntity(const QString& entity) const {
    const EntityId e = EntityId::parse(entity);
    const QString id = QString::fromStdString(e.id);
    switch (e.kind) {
        case EntityId::Kind::Robot: return tr("the robot");
        case EntityId::Kind::Fixture: return tr("fixture %1").arg(id);
        case EntityId::Kind::Region: return tr("region %1").arg(id);
        case EntityId::Kind::Object: return tr("object %1").arg(id);
        case EntityId::Kind::Goal: {
            const auto& goals = document_->scene().goal;
            if (e.goalIndex < 0 || e.goalIndex >= int(goals.size()))
                return tr("goal %1").arg(e.goalIndex + 1);
            return tr("goal %1 (%2)")
                .arg(e.goalIndex + 1)
                .arg(SceneDocument::describeGoal(goals[std::size_t(e.goalIndex)]));
        }
        case EntityId::Kind::None: break;
    }
    return entity;
}

}  // namespace hbf::gui
