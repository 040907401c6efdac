// MainWindow's docks (docs/gui.md, "The docks"): one function per dock, created in the order
// View > Docks lists them, then arranged into the default layout.
#include "MainWindow.h"

#include "ApproximatePlanModel.h"
#include "BackwardSearchPanel.h"
#include "BenchmarkPanel.h"
#include "ForwardSearchModel.h"
#include "GhostController.h"
#include "GoalsPanel.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "PropertiesPanel.h"
#include "SceneDocument.h"
#include "SceneTreeModel.h"

#include <QDockWidget>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListView>
#include <QTableView>
#include <QTreeView>
#include <QVBoxLayout>

namespace hbf::gui {

QDockWidget* MainWindow::addDock(const QString& title, const QString& objectName, QWidget* content,
                                 Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);  // saveState()/restoreState() key the docks by object name
    dock->setWidget(content);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                      QDockWidget::DockWidgetClosable);
    addDockWidget(area, dock);
    docks_.insert(objectName, dock);
    dockOrder_.append(dock);
    return dock;
}

void MainWindow::createDocks() {
    createSceneDock();
    properties_ = new PropertiesPanel(this);
    addDock(tr("Properties"), QStringLiteral("propertiesDock"), properties_,
            Qt::LeftDockWidgetArea);
    goals_ = new GoalsPanel(this);
    addDock(tr("Goals"), QStringLiteral("goalsDock"), goals_, Qt::LeftDockWidgetArea);
    createPlannerDock();
    createSearchDocks();
    createPlanDock();
    bench_ = new BenchmarkPanel(this);
    addDock(tr("Benchmark"), QStringLiteral("benchmarkDock"), bench_, Qt::BottomDockWidgetArea);
    connect(bench_, &BenchmarkPanel::message, this,
            [this](const QString& text) { log(LogPanel::Level::Info, text); });
    log_ = new LogPanel(this);
    addDock(tr("Log"), QStringLiteral("logDock"), log_, Qt::BottomDockWidgetArea);
    arrangeDocks();
}

// The default layout: Scene above Properties and Goals on the left; Planner above the three
// search docks on the right; Log, Plan and Benchmark as tabs at the bottom.
void MainWindow::arrangeDocks() {
    QDockWidget* scene = dock(QStringLiteral("sceneDock"));
    QDockWidget* properties = dock(QStringLiteral("propertiesDock"));
    QDockWidget* plannerDock = dock(QStringLiteral("plannerDock"));
    QDockWidget* backward = dock(QStringLiteral("backwardSearchDock"));
    QDockWidget* approximate = dock(QStringLiteral("approximatePlanDock"));
    QDockWidget* plan = dock(QStringLiteral("planDock"));
    QDockWidget* logDock = dock(QStringLiteral("logDock"));
    splitDockWidget(scene, properties, Qt::Vertical);
    tabifyDockWidget(properties, dock(QStringLiteral("goalsDock")));
    properties->raise();
    splitDockWidget(plannerDock, backward, Qt::Vertical);
    tabifyDockWidget(backward, approximate);
    tabifyDockWidget(approximate, dock(QStringLiteral("forwardSearchDock")));
    backward->raise();
    tabifyDockWidget(logDock, plan);
    tabifyDockWidget(plan, dock(QStringLiteral("benchmarkDock")));
    logDock->raise();
    resizeDocks({scene, plannerDock}, {260, 300}, Qt::Horizontal);
    resizeDocks({logDock}, {150}, Qt::Vertical);
}

void MainWindow::createSceneDock() {
    treeModel_ = new SceneTreeModel(this);
    tree_ = new QTreeView(this);
    tree_->setObjectName(QStringLiteral("sceneTree"));
    tree_->setModel(treeModel_);
    tree_->setSelectionMode(QAbstractItemView::SingleSelection);
    tree_->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    tree_->header()->setStretchLastSection(false);
    tree_->setUniformRowHeights(true);
    connect(treeModel_, &SceneTreeModel::renameRefused, this,
            [this](const QString& why) { log(LogPanel::Level::Warning, why); });
    // Clicks in the tree select in the document (whose signal selects in the 3D view).
    connect(tree_, &QTreeView::clicked, this, [this](const QModelIndex& index) {
        if (document_) document_->setSelection(treeModel_->entityAt(index));
    });
    connect(tree_, &QTreeView::activated, this, [this](const QModelIndex& index) {
        if (document_) document_->setSelection(treeModel_->entityAt(index));
    });
    // A rebuilt tree shows the document's selection again.
    connect(treeModel_, &QAbstractItemModel::modelReset, this, [this] {
        const QModelIndex index =
            document_ ? treeModel_->indexOf(document_->selection()) : QModelIndex();
        if (index.isValid()) {
            tree_->selectionModel()->setCurrentIndex(
                index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        }
    });
    addDock(tr("Scene"), QStringLiteral("sceneDock"), tree_, Qt::LeftDockWidgetArea);
}

void MainWindow::createPlannerDock() {
    planner_ = new PlannerPanel(this);
    addDock(tr("Planner"), QStringLiteral("plannerDock"), planner_, Qt::RightDockWidgetArea);
    connect(planner_, &PlannerPanel::message, this,
            [this](const QString& text) { log(LogPanel::Level::Info, text); });
    // The status bar's "Planner: ..." label.
    connect(planner_->runner(), &PlannerRunner::stateChanged, this,
            [this](PlannerRunner::RunState state) {
                static const char* const names[] = {"idle", "running", "paused", "finished"};
                plannerStatus_->setText(tr("Planner: %1").arg(tr(names[int(state)])));
            });
    connect(planner_->runner(), &PlannerRunner::statisticsChanged, this, [this] {
        if (!planner_->runner()->isActive()) return;
        const auto& s = planner_->runner()->statistics();
        plannerStatus_->setText(
            tr("Planner: %1 · %2 s · %3 expansions")
                .arg(planner_->runner()->state() == PlannerRunner::RunState::Paused ? tr("paused")
                                                                                    : tr("running"))
                .arg(planner_->runner()->elapsedSeconds(), 0, 'f', 1)
                .arg(s.expansions));
    });
}

// The live views of a run: the backward graph, the approximate plan and the forward expansions,
// and the ghosts in the 3D view of what is selected in them.
void MainWindow::createSearchDocks() {
    createBackwardSearchDock();
    createApproximatePlanDock();
    createForwardSearchDock();
    ghosts_ = new GhostController(planner_, backward_, forwardModel_, forwardTable_,
                                  approximateModel_, approximateList_, view_, this);
    PlannerRunner* runner = planner_->runner();
    connect(runner, &PlannerRunner::started, forwardModel_, &ForwardSearchModel::clear);
    connect(runner, &PlannerRunner::started, approximateModel_, &ApproximatePlanModel::clear);
    connect(runner, &PlannerRunner::eventsReady, forwardModel_, &ForwardSearchModel::addEvents);
    connect(runner, &PlannerRunner::eventsReady, approximateModel_,
            &ApproximatePlanModel::addEvents);
    planner_->history()->setModels(forwardModel_, approximateModel_, backward_->model());
}

void MainWindow::createBackwardSearchDock() {
    backward_ = new BackwardSearchPanel(this);
    backward_->attach(planner_->runner());
    connect(backward_, &BackwardSearchPanel::entityRequested, this, [this](const QString& entity) {
        if (document_) document_->setSelection(entity);
    });
    addDock(tr("Backward search"), QStringLiteral("backwardSearchDock"), backward_,
            Qt::RightDockWidgetArea);
}

void MainWindow::createApproximatePlanDock() {
    approximateModel_ = new ApproximatePlanModel(this);
    auto* content = new QWidget(this);
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* caption = new QLabel(tr("No approximate plan yet: it appears here, action by action, "
                                  "while the planner expands states."),
                               content);
    caption->setWordWrap(true);
    connect(approximateModel_, &ApproximatePlanModel::captionChanged, caption,
            [caption](const QString& text) {
                if (!text.isEmpty()) caption->setText(tr("Relaxed plan of %1").arg(text));
            });
    approximateList_ = new QListView(content);
    approximateList_->setObjectName(QStringLiteral("approximatePlanList"));
    approximateList_->setModel(approximateModel_);
    approximateList_->setUniformItemSizes(true);
    layout->addWidget(caption);
    layout->addWidget(approximateList_);
    addDock(tr("Approximate plan"), QStringLiteral("approximatePlanDock"), content,
            Qt::RightDockWidgetArea);
}

void MainWindow::createForwardSearchDock() {
    forwardModel_ = new ForwardSearchModel(this);
    forwardTable_ = new QTableView(this);
    forwardTable_->setObjectName(QStringLiteral("forwardSearchTable"));
    forwardTable_->setModel(forwardModel_);
    forwardTable_->verticalHeader()->hide();
    forwardTable_->verticalHeader()->setDefaultSectionSize(20);
    forwardTable_->horizontalHeader()->setStretchLastSection(true);
    forwardTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    addDock(tr("Forward search"), QStringLiteral("forwardSearchDock"), forwardTable_,
            Qt::RightDockWidgetArea);
}

void MainWindow::createPlanDock() {
    plan_ = new PlanPanel(view_, this);
    addDock(tr("Plan"), QStringLiteral("planDock"), plan_, Qt::BottomDockWidgetArea);
    connect(plan_, &PlanPanel::message, this,
            [this](const QString& text) { log(LogPanel::Level::Info, text); });
    connect(planner_->runner(), &PlannerRunner::started, this, [this] {
        runScenePath_ = document_ ? document_->filePath() : QString();
        runSceneUnmodified_ = document_ && !document_->isModified();
        plan_->clear(tr("Planning…"));
    });
    connect(planner_, &PlannerPanel::finished, this, [this](const planner::Result& r) {
        PlanSource source;
        source.scenePath = runScenePath_;
        source.sceneUnmodified = runSceneUnmodified_;
        source.options = planner_->runOptions();
        source.timeLimitSeconds = planner_->runTimeLimit();
        source.iterationLimit = planner_->runIterationLimit();
        source.factory = planner_->runFactory();
        plan_->setResult(r, r.solved() ? planner_->runScene() : nullptr, source);
        if (r.solved()) dock(QStringLiteral("planDock"))->raise();
    });
}

}  // namespace hbf::gui
