// MainWindow's docks (docs/gui.md, "The docks"): one function per dock, created in the order
// View > Docks lists them, then arranged into the default layout.
#include "MainWindow.h"

#include "ApproximatePlanModel.h"
#include "BackwardSearchPanel.h"
#include "BenchmarkPanel.h"
#include "ForwardSearchModel.h"
#include "GhostController.h"
#include "GoalsPanel.h"
#include "ParamEditor.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "PropertiesPanel.h"
#include "SceneDocument.h"
#include "SceneTreeModel.h"

#include <QDockWidget>
#include <QHeaderView>
#include <QHelpEvent>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListView>
#include <QScrollArea>
#include <QStyle>
#include <QTableView>
#include <QToolTip>
#include <QTreeView>
#include <QVBoxLayout>

namespace hbf::gui {

namespace {

// Shows a cell's whole text as its tooltip when the view elides it (and the model gives none).
class ElidedTextToolTip : public QObject {
  public:
    explicit ElidedTextToolTip(QAbstractItemView* view) : QObject(view), view_(view) {
        view->viewport()->installEventFilter(this);
    }
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() != QEvent::ToolTip || watched != view_->viewport()) return false;
        const auto* help = static_cast<QHelpEvent*>(event);
        const QModelIndex index = view_->indexAt(help->pos());
        if (!index.isValid() || index.data(Qt::ToolTipRole).isValid()) return false;
        const QString text = index.data(Qt::DisplayRole).toString();
        // The delegate's margins, and the swatch or icon before the text when there is one.
        int room = view_->visualRect(index).width() - 8;
        if (index.data(Qt::DecorationRole).isValid())
            room -= view_->style()->pixelMetric(QStyle::PM_SmallIconSize, nullptr, view_) + 4;
        if (view_->fontMetrics().horizontalAdvance(text) > room)
            QToolTip::showText(help->globalPos(), text, view_->viewport());
        else
            QToolTip::hideText();
        return true;
    }

  private:
    QAbstractItemView* view_;
};

}  // namespace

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
    addDock(tr("Benchmark"), QStringLiteral("benchmarkDock"), withBanner(bench_, true),
            Qt::BottomDockWidgetArea);
    connect(bench_, &BenchmarkPanel::message, this,
            [this](const QString& text) { log(LogPanel::Level::Info, text); });
    log_ = new LogPanel(this);
    addDock(tr("Log"), QStringLiteral("logDock"), log_, Qt::BottomDockWidgetArea);
    arrangeDocks();
}

// The default layout: Scene above Properties and Goals on the left, Planner above the three
// search docks on the right, both columns the window's full height; Log, Plan and Benchmark as
// tabs under the 3D view. The search docks get the height: they are read while a run goes.
void MainWindow::arrangeDocks() {
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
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
}

// The default sizes, once the window has its size (before, the layout scales them away).
void MainWindow::sizeDocks() {
    resizeDocks({dock(QStringLiteral("sceneDock")), dock(QStringLiteral("plannerDock"))},
                {kLeftColumnWidth, kRightColumnWidth}, Qt::Horizontal);
    resizeDocks({dock(QStringLiteral("sceneDock")), dock(QStringLiteral("plannerDock")),
                 dock(QStringLiteral("logDock"))},
                {kSceneTreeHeight, kPlannerHeight, std::max(kBottomHeight, height() / 4)},
                Qt::Vertical);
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
    tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);  // a few dozen rows
    tree_->setUniformRowHeights(true);
    new ElidedTextToolTip(tree_);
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
    // In a scroll area: the panel's own minimum height would stop the splitter under it, and a
    // statistics line growing during a run would widen the column.
    auto* scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("plannerScroll"));
    scroll->setWidget(planner_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    addDock(tr("Planner"), QStringLiteral("plannerDock"), withBanner(scroll, false),
            Qt::RightDockWidgetArea);
    connect(planner_, &PlannerPanel::message, this,
            [this](const QString& text) { log(LogPanel::Level::Info, text); });
    // The problem's factory carries the parameters: a changed one makes a new factory.
    connect(planner_->paramEditor(), &ParamEditor::changed, this, [this] {
        if (document_ && planner_->scene()) updatePlannerProblem();  // a tabletop scene
    });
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
    // The status column fits its longest word ("unreachable").
    backward_->graphView()->header()->resizeSection(
        BackwardSearchModel::Status,
        backward_->fontMetrics().horizontalAdvance(tr("unreachable")) + kCellPadding);
    new ElidedTextToolTip(backward_->graphView());
    new ElidedTextToolTip(backward_->failureView());
    addDock(tr("Backward search"), QStringLiteral("backwardSearchDock"),
            withBanner(backward_, false), Qt::RightDockWidgetArea);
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
    caption->setObjectName(QStringLiteral("approximatePlanCaption"));
    approximateCaption_ = caption;
    connect(approximateModel_, &ApproximatePlanModel::captionChanged, caption,
            [caption](const QString& text) {
                if (!text.isEmpty()) caption->setText(tr("Relaxed plan of %1").arg(text));
            });
    approximateList_ = new QListView(content);
    approximateList_->setObjectName(QStringLiteral("approximatePlanList"));
    approximateList_->setModel(approximateModel_);
    approximateList_->setUniformItemSizes(true);
    new ElidedTextToolTip(approximateList_);
    layout->addWidget(caption);
    layout->addWidget(approximateList_);
    addDock(tr("Approximate plan"), QStringLiteral("approximatePlanDock"),
            withBanner(content, false), Qt::RightDockWidgetArea);
}

void MainWindow::createForwardSearchDock() {
    forwardModel_ = new ForwardSearchModel(this);
    forwardTable_ = new QTableView(this);
    forwardTable_->setObjectName(QStringLiteral("forwardSearchTable"));
    forwardTable_->setModel(forwardModel_);
    forwardTable_->verticalHeader()->hide();
    forwardTable_->verticalHeader()->setDefaultSectionSize(20);
    forwardTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    forwardTable_->setWordWrap(false);
    // The numbers as wide as their header or five digits, the creating action the rest; measured
    // once (ResizeToContents would measure rows on every batch).
    QHeaderView* header = forwardTable_->horizontalHeader();
    header->setStretchLastSection(true);
    header->setSectionResizeMode(QHeaderView::Interactive);
    const QFontMetrics metrics(header->font());
    int numbers = metrics.horizontalAdvance(QStringLiteral("00000"));
    for (int c = 0; c + 1 < ForwardSearchModel::ColumnCount; ++c) {
        const QString title =
            forwardModel_->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString();
        numbers = std::max(numbers, metrics.horizontalAdvance(title));
    }
    // The default size, not resizeSection(): a model reset (a new run) puts sections back to it.
    header->setMinimumSectionSize(std::min(header->minimumSectionSize(), numbers + kCellPadding));
    header->setDefaultSectionSize(numbers + kCellPadding);
    new ElidedTextToolTip(forwardTable_);
    addDock(tr("Forward search"), QStringLiteral("forwardSearchDock"),
            withBanner(forwardTable_, false), Qt::RightDockWidgetArea);
}

void MainWindow::createPlanDock() {
    plan_ = new PlanPanel(view_, this);
    addDock(tr("Plan"), QStringLiteral("planDock"), withBanner(plan_, false),
            Qt::BottomDockWidgetArea);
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
