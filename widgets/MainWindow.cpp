#include "MainWindow.h"

#include "ApproximatePlanModel.h"
#include "Autosave.h"
#include "BackwardSearchPanel.h"
#include "BenchmarkPanel.h"
#include "EmptyState.h"
#include "EntityId.h"
#include "ForwardSearchModel.h"
#include "GhostController.h"
#include "GoalsPanel.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "PropertiesPanel.h"
#include "RecentFiles.h"
#include "SceneDocument.h"
#include "SceneGraph.h"
#include "SceneRenderer.h"
#include "SceneTreeModel.h"
#include "SceneView.h"
#include "Settings.h"
#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "manipulation/TabletopProblem.h"
#include "robot/RobotModel.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "util/Version.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListView>
#include <QListWidget>
#include <QMenuBar>
#include <QPainter>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>
#include <QTreeView>
#include <QUndoGroup>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace hbf::gui {

// What a background load hands back to the GUI thread: the scene, or the loader's message.
struct SceneLoadResult {
    std::shared_ptr<const scene::Scene> scene;
    std::shared_ptr<const blocksworld::BlocksWorldSpec> blocks;  // a blocksworld problem instead
    QString error;
};

namespace {
const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
const QString kSceneFilter = QStringLiteral("Scene files (*.json);;All files (*)");

// The bundled scenes: scenes/ beside resources/ in the source tree (or $HBF_RESOURCES_DIR/..).
QString bundledScenesDirectory() {
    const QString resources = QString::fromStdString(robot::resourcesDirectory().string());
    return QDir(resources).absoluteFilePath(QStringLiteral("../scenes"));
}
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("mainWindow"));
    view_ = new SceneView(this);
    setCentralWidget(view_);
    renderer_ = std::make_unique<SceneRenderer>();
    recent_ = new RecentFiles(this);
    undoGroup_ = new QUndoGroup(this);
    autosave_ = new Autosave(this);
    prompts_.unsavedChanges = [this](const QString& name) {
        return QMessageBox::warning(
            this, tr("Unsaved changes"),
            tr("The scene \"%1\" has unsaved changes. Save them?").arg(name),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    };
    prompts_.error = [this](const QString& title, const QString& text) {
        QMessageBox::critical(this, title, text);
    };
    prompts_.recover = [this](const QString& text) {
        return QMessageBox::question(this, tr("Recover unsaved changes"), text,
                                     QMessageBox::Yes | QMessageBox::No,
                                     QMessageBox::Yes) == QMessageBox::Yes;
    };
    prompts_.saveFileName = [this] {
        const QString start = document_ && !document_->filePath().isEmpty()
                                  ? document_->filePath()
                                  : QDir::home().filePath(QStringLiteral("scene.json"));
        return QFileDialog::getSaveFileName(this, tr("Save Scene"), start, kSceneFilter);
    };
    setDockNestingEnabled(true);
    createDocks();
    createActions();
    connect(view_, &SceneView::entityClicked, this, [this](const QString& entity) {
        if (document_) document_->setSelection(entity);
    });
    // Drag the selected object along its surface, Ctrl+drag turns it: one undo step per drag.
    view_->setObjectDragEnabled(true);
    // ... and keep it on the surface it rests on (it stops at the table's edge).
    view_->setDragClamp([this](const QString& entity, const Eigen::Isometry3d& pose) {
        return document_ ? document_->clampToSupport(entity, pose) : pose;
    });
    connect(
        view_, &SceneView::objectDragged, this,
        [this](const QString& entity, const Eigen::Isometry3d& pose) {
            if (!document_) return;
            if (!document_->setPose(entity, pose.translation(), SceneDocument::rpyOf(pose), false))
                rebuildView();
        });
    setDocument(new SceneDocument(SceneDocument::defaultScene(), {}, this));
    resize(1280, 800);
    plannerStatus_ = new QLabel(tr("Planner: idle"), this);
    statusBar()->addPermanentWidget(plannerStatus_);
    statusBar()->showMessage(tr("Ready"));
    defaultLayout_ = saveState(kLayoutVersion);
    restoreLayout();
}

MainWindow::~MainWindow() {
    // The document is a child and is destroyed after this body, by ~QObject: its signals (a
    // modified-state change as the undo stack goes) must not reach the half-destroyed window
    // (UBSan: member call on a MainWindow that is already being destroyed).
    // Old documents whose deferred deletion has not run yet are children too.
    for (SceneDocument* d : findChildren<SceneDocument*>()) d->disconnect(this);
}

QImage MainWindow::screenshot() {
    QImage image = grab().toImage();
    const QImage view = view_->grabFramebuffer();
    if (view.isNull()) return image;
    // The painter works in the image's logical pixels (grab() sets its device pixel ratio).
    QPainter painter(&image);
    painter.drawImage(QRectF(QPointF(view_->mapTo(this, QPoint(0, 0))), QSizeF(view_->size())),
                      view, QRectF(QPointF(0, 0), QSizeF(view.size())));
    painter.end();
    return image;
}

void MainWindow::setScenePath(const QString& path) {
    scenePath_ = path;
    const QString name = path.isEmpty() ? tr("untitled") : QFileInfo(path).fileName();
    // "[*]" is where Qt shows the modified marker once setWindowModified(true) is called.
    setWindowTitle(QStringLiteral("%1[*] — HBF Workbench").arg(name));
}

void MainWindow::setPrompts(Prompts prompts) {
    if (prompts.unsavedChanges) prompts_.unsavedChanges = std::move(prompts.unsavedChanges);
    if (prompts.error) prompts_.error = std::move(prompts.error);
    if (prompts.recover) prompts_.recover = std::move(prompts.recover);
    if (prompts.saveFileName) prompts_.saveFileName = std::move(prompts.saveFileName);
}

void MainWindow::showError(const QString& title, const QString& text) {
    log(LogPanel::Level::Error, text);
    prompts_.error(title, text);
}

void MainWindow::setDocument(SceneDocument* document) {
    SceneDocument* old = document_;
    document_ = document;
    document_->setParent(this);
    undoGroup_->addStack(document_->undoStack());
    undoGroup_->setActiveStack(document_->undoStack());
    treeModel_->setDocument(document_);
    tree_->expandAll();
    properties_->setDocument(document_);
    goals_->setDocument(document_);
    autosave_->setDocument(document_);
    connect(document_, &SceneDocument::sceneChanged, this, &MainWindow::rebuildView);
    // Editing shows the document again, not the plan's playback of the run's scene.
    connect(document_, &SceneDocument::sceneChanged, plan_, &PlanPanel::stopPlayback);
    connect(document_, &SceneDocument::sceneChanged, this, &MainWindow::updatePlannerProblem);
    connect(document_, &SceneDocument::structureChanged, tree_, &QTreeView::expandAll);
    connect(document_, &SceneDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(document_, &SceneDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(document_, &SceneDocument::selectionChanged, this, [this](const QString& entity) {
        view_->setSelectedEntity(entity);
        const QModelIndex index = treeModel_->indexOf(entity);
        if (index.isValid()) {
            tree_->selectionModel()->setCurrentIndex(
                index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
            tree_->scrollTo(index);
        } else {
            tree_->selectionModel()->clearSelection();
        }
        updateEditActions();
        if (!entity.isEmpty()) statusBar()->showMessage(tr("Selected %1").arg(entity), 4000);
    });
    view_->setSelectedEntity({});
    plan_->stopPlayback();
    updatePlannerProblem();
    fitOnNextBuild_ = true;
    rebuildView();
    updateTitle();
    updateEditActions();
    if (old) {
        undoGroup_->removeStack(old->undoStack());
        // Nothing may hear from it again: its undo stack still signals while it is destroyed,
        // which can be inside ~MainWindow when the deferred deletion has not run (UBSan,
        // SceneDocumentTest::windowOpensShowsLoaderErrorsAndAsksBeforeLosingChanges).
        old->disconnect();
        old->deleteLater();
    }
}

void MainWindow::rebuildView() {
    view_->setContent(renderer_->build(document_->scene()));
    if (!renderer_->robotError().empty()) {
        log(LogPanel::Level::Warning, tr("the robot cannot be drawn: %1")
                                          .arg(QString::fromStdString(renderer_->robotError())));
    }
    if (fitOnNextBuild_) {
        view_->fitToScene();
        fitOnNextBuild_ = false;
    }
}

void MainWindow::updatePlannerProblem() {
    // The run plans on this copy: later edits make a new factory and never touch a running one.
    auto snapshot = std::make_shared<const scene::Scene>(document_->scene());
    if (const QString why = document_->goalIssues(); !why.isEmpty()) {
        // Refused here, with the reason, rather than by the domain builder on the planner thread.
        planner_->setProblem(tr("Cannot plan this scene: %1. Fix it in the Goals dock.").arg(why),
                             {});
        bench_->setProblem(tr("Cannot benchmark this scene: %1.").arg(why), {});
        return;
    }
    const QString name =
        QString::fromStdString(snapshot->name.empty() ? std::string("untitled") : snapshot->name);
    planner_->setProblem(
        tr("Tabletop scene \"%1\" (%2): %n goal constraint(s).", nullptr,
           int(snapshot->goal.size()))
            .arg(name, document_->displayName()),
        [snapshot] { return manipulation::buildProblem(*snapshot); }, snapshot);
    bench_->setProblem(
        tr("Trials of \"%1\" (%2), as it is now.").arg(name, document_->displayName()), snapshot);
}

void MainWindow::updateTitle() {
    setScenePath(document_->filePath());
    setWindowModified(document_->isModified());
}

void MainWindow::updateEditActions() {
    const EntityId e = EntityId::parse(document_ ? document_->selection() : QString());
    const bool body = e.kind == EntityId::Kind::Fixture || e.kind == EntityId::Kind::Object ||
                      e.kind == EntityId::Kind::Region;
    if (QAction* a = action(QStringLiteral("editDelete")))
        a->setEnabled(body || e.kind == EntityId::Kind::Goal);
    if (QAction* a = action(QStringLiteral("editDuplicate"))) a->setEnabled(body);
    if (QAction* a = action(QStringLiteral("editRename"))) a->setEnabled(body);
}

bool MainWindow::maybeSave() {
    if (!document_ || !document_->isModified()) return true;
    switch (prompts_.unsavedChanges(document_->displayName())) {
        case QMessageBox::Save:
            return save();
        case QMessageBox::Discard:
            return true;
        default:
            return false;
    }
}

bool MainWindow::newScene() {
    if (!maybeSave()) return false;
    autosave_->clear();
    setDocument(new SceneDocument(SceneDocument::defaultScene(), {}, this));
    log(LogPanel::Level::Info, tr("new scene"));
    return true;
}

bool MainWindow::openPlan(const QString& path) {
    try {
        const QString sceneFile = document_->isModified() ? QString() : document_->filePath();
        plan_->setAnimation(
            loadPlanAnimation(std::make_shared<const scene::Scene>(document_->scene()),
                              sceneFile.toStdString(), path.toStdString()));
    } catch (const std::exception& e) {
        showError(tr("Cannot open plan"), QString::fromUtf8(e.what()));
        return false;
    }
    dock(QStringLiteral("planDock"))->show();
    dock(QStringLiteral("planDock"))->raise();
    log(LogPanel::Level::Info, tr("opened plan %1").arg(path));
    return true;
}

bool MainWindow::openFile(const QString& path) {
    if (!maybeSave()) return false;
    startLoading(path, false);
    return true;
}

bool MainWindow::openCopy(const QString& path) {
    if (!maybeSave()) return false;
    startLoading(path, true);
    return true;
}

void MainWindow::startLoading(const QString& path, bool asCopy) {
    if (loader_ && loader_->isRunning()) {
        log(LogPanel::Level::Warning,
            tr("still opening %1; try again in a moment").arg(loadingPath_));
        return;
    }
    if (!loader_) {
        loader_ = new QFutureWatcher<SceneLoadResult>(this);
        connect(loader_, &QFutureWatcherBase::finished, this, &MainWindow::finishLoading);
    }
    loadingPath_ = path;
    loadingAsCopy_ = asCopy;
    statusBar()->showMessage(tr("Opening %1…").arg(path));
    // Reading, checking and importing meshes happen off the GUI thread.
    loader_->setFuture(QtConcurrent::run([path] {
        SceneLoadResult result;
        try {
            const std::filesystem::path file(path.toStdString());
            if (scene::detectSceneKind(file) == scene::SceneKind::Blocksworld) {
                result.blocks = std::make_shared<const blocksworld::BlocksWorldSpec>(
                    blocksworld::BlocksWorldLoader::loadFile(path.toStdString()));
                // Checked here, off the GUI thread, so that a bad problem fails the open.
                blocksworld::BlocksWorldDomain check(*result.blocks);
            } else {
                result.scene = std::make_shared<const scene::Scene>(SceneDocument::readFile(path));
            }
        } catch (const std::exception& e) {
            result.error = QString::fromUtf8(e.what());
        }
        return result;
    }));
}

void MainWindow::finishLoading() {
    const SceneLoadResult result = loader_->result();
    const QString path = loadingPath_;
    if (result.blocks) {
        // A discrete problem has no 3D scene: it goes to the Planner dock only.
        const blocksworld::BlocksWorldSpec spec = *result.blocks;
        std::size_t blocks = 0;
        for (const auto& stack : spec.initial) blocks += stack.size();
        planner_->setProblem(
            tr("Blocksworld problem %1 (%2): %n block(s).", nullptr, int(blocks))
                .arg(QFileInfo(path).fileName(), QString::fromStdString(spec.name)),
            [spec] { return blocksworld::BlocksWorldDomain(spec).makeProblem(); });
        bench_->setProblemFile(
            tr("Trials of blocksworld problem %1.").arg(QFileInfo(path).fileName()), path);
        dock(QStringLiteral("plannerDock"))->show();
        dock(QStringLiteral("plannerDock"))->raise();
        if (!loadingAsCopy_) recent_->add(path);
        log(LogPanel::Level::Info,
            tr("opened blocksworld problem %1 in the Planner dock").arg(path));
        statusBar()->showMessage(
            tr("Opened %1 in the Planner dock").arg(QFileInfo(path).fileName()), 4000);
        emit documentOpened(path);
        return;
    }
    if (!result.scene) {
        showError(tr("Cannot open scene"), result.error);
        statusBar()->showMessage(tr("Could not open %1").arg(QFileInfo(path).fileName()), 8000);
        emit openFailed(path, result.error);
        return;
    }
    autosave_->clear();
    setDocument(new SceneDocument(*result.scene, loadingAsCopy_ ? QString() : path, this));
    if (!loadingAsCopy_) recent_->add(path);
    log(LogPanel::Level::Info,
        loadingAsCopy_ ? tr("new scene from %1").arg(path) : tr("opened %1").arg(path));
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 4000);
    emit documentOpened(path);
}

bool MainWindow::save() {
    if (document_->filePath().isEmpty()) return saveAs();
    return saveTo(document_->filePath());
}

bool MainWindow::saveAs() {
    const QString path = prompts_.saveFileName();
    if (path.isEmpty()) return false;
    return saveTo(path);
}

bool MainWindow::saveTo(const QString& path) {
    try {
        document_->save(path);
    } catch (const std::exception& e) {
        showError(tr("Cannot save scene"), QString::fromUtf8(e.what()));
        return false;
    }
    recent_->add(path);
    autosave_->clear();
    updateTitle();
    log(LogPanel::Level::Info, tr("saved %1").arg(path));
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

void MainWindow::offerRecovery() {
    for (const Autosave::Recovery& r : Autosave::pending()) {
        const QString name = r.originalFile.isEmpty() ? tr("an untitled scene") : r.originalFile;
        const QString text =
            tr("HBF Workbench did not close normally. Unsaved changes to %1 were autosaved at "
               "%2.\n\nRecover them?")
                .arg(name, r.saved.toString(Qt::TextDate));
        if (!prompts_.recover(text)) {
            Autosave::discard(r);
            continue;
        }
        try {
            adoptDocument(Autosave::recover(r, this));
            Autosave::discard(r);
            log(LogPanel::Level::Info, tr("recovered unsaved changes to %1").arg(name));
        } catch (const std::exception& e) {
            showError(tr("Cannot recover"), QString::fromUtf8(e.what()));
        }
        return;  // one scene per window
    }
}

void MainWindow::adoptDocument(SceneDocument* document) {
    setDocument(document);
    autosave_->saveNow();
}

QList<QDockWidget*> MainWindow::docks() const {
    return dockOrder_;
}

QAction* MainWindow::action(const QString& objectName) const {
    return findChild<QAction*>(objectName);
}

void MainWindow::log(LogPanel::Level level, const QString& message) {
    log_->append(level, message);
    if (level != LogPanel::Level::Info) statusBar()->showMessage(message, 8000);
}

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
    QDockWidget* scene =
        addDock(tr("Scene"), QStringLiteral("sceneDock"), tree_, Qt::LeftDockWidgetArea);
    properties_ = new PropertiesPanel(this);
    QDockWidget* properties = addDock(tr("Properties"), QStringLiteral("propertiesDock"),
                                      properties_, Qt::LeftDockWidgetArea);
    goals_ = new GoalsPanel(this);
    QDockWidget* goals =
        addDock(tr("Goals"), QStringLiteral("goalsDock"), goals_, Qt::LeftDockWidgetArea);
    planner_ = new PlannerPanel(this);
    QDockWidget* plannerDock =
        addDock(tr("Planner"), QStringLiteral("plannerDock"), planner_, Qt::RightDockWidgetArea);
    connect(planner_, &PlannerPanel::message, this,
            [this](const QString& text) { log(LogPanel::Level::Info, text); });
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
    backward_ = new BackwardSearchPanel(this);
    backward_->attach(planner_->runner());
    connect(backward_, &BackwardSearchPanel::entityRequested, this, [this](const QString& entity) {
        if (document_) document_->setSelection(entity);
    });
    QDockWidget* backward = addDock(tr("Backward search"), QStringLiteral("backwardSearchDock"),
                                    backward_, Qt::RightDockWidgetArea);
    auto* approximateModel = new ApproximatePlanModel(this);
    auto* approximateWidget = new QWidget(this);
    {
        auto* layout = new QVBoxLayout(approximateWidget);
        layout->setContentsMargins(2, 2, 2, 2);
        auto* caption = new QLabel(tr("No approximate plan yet: it appears here, action by action, "
                                      "while the planner expands states."),
                                   approximateWidget);
        caption->setWordWrap(true);
        connect(approximateModel, &ApproximatePlanModel::captionChanged, caption,
                [caption](const QString& text) {
                    if (!text.isEmpty()) caption->setText(tr("Relaxed plan of %1").arg(text));
                });
        auto* list = new QListView(approximateWidget);
        list->setObjectName(QStringLiteral("approximatePlanList"));
        list->setModel(approximateModel);
        list->setUniformItemSizes(true);
        layout->addWidget(caption);
        layout->addWidget(list);
    }
    QDockWidget* approximate =
        addDock(tr("Approximate plan"), QStringLiteral("approximatePlanDock"), approximateWidget,
                Qt::RightDockWidgetArea);
    auto* forwardModel = new ForwardSearchModel(this);
    auto* forwardTable = new QTableView(this);
    forwardTable->setObjectName(QStringLiteral("forwardSearchTable"));
    forwardTable->setModel(forwardModel);
    forwardTable->verticalHeader()->hide();
    forwardTable->verticalHeader()->setDefaultSectionSize(20);
    forwardTable->horizontalHeader()->setStretchLastSection(true);
    forwardTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    QDockWidget* forward = addDock(tr("Forward search"), QStringLiteral("forwardSearchDock"),
                                   forwardTable, Qt::RightDockWidgetArea);
    ghosts_ = new GhostController(planner_, backward_, forwardModel, forwardTable, approximateModel,
                                  findChild<QListView*>(QStringLiteral("approximatePlanList")),
                                  view_, this);
    connect(planner_->runner(), &PlannerRunner::started, forwardModel, &ForwardSearchModel::clear);
    connect(planner_->runner(), &PlannerRunner::started, approximateModel,
            &ApproximatePlanModel::clear);
    connect(planner_->runner(), &PlannerRunner::eventsReady, forwardModel,
            &ForwardSearchModel::addEvents);
    connect(planner_->runner(), &PlannerRunner::eventsReady, approximateModel,
            &ApproximatePlanModel::addEvents);
    plan_ = new PlanPanel(view_, this);
    QDockWidget* plan =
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
    bench_ = new BenchmarkPanel(this);
    QDockWidget* bench =
        addDock(tr("Benchmark"), QStringLiteral("benchmarkDock"), bench_, Qt::BottomDockWidgetArea);
    connect(bench_, &BenchmarkPanel::message, this,
            [this](const QString& text) { log(LogPanel::Level::Info, text); });
    log_ = new LogPanel(this);
    QDockWidget* logDock =
        addDock(tr("Log"), QStringLiteral("logDock"), log_, Qt::BottomDockWidgetArea);

    splitDockWidget(scene, properties, Qt::Vertical);
    tabifyDockWidget(properties, goals);
    properties->raise();
    splitDockWidget(plannerDock, backward, Qt::Vertical);
    tabifyDockWidget(backward, approximate);
    tabifyDockWidget(approximate, forward);
    backward->raise();
    tabifyDockWidget(logDock, plan);
    tabifyDockWidget(plan, bench);
    logDock->raise();
    resizeDocks({scene, plannerDock}, {260, 300}, Qt::Horizontal);
    resizeDocks({logDock}, {150}, Qt::Vertical);
}

void MainWindow::createActions() {
    auto make = [this](const QString& text, const QString& name, const QKeySequence& key = {}) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        if (!key.isEmpty()) a->setShortcut(key);
        return a;
    };

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newScene = make(tr("&New Scene"), QStringLiteral("fileNew"), QKeySequence::New);
    connect(newScene, &QAction::triggered, this, &MainWindow::newScene);
    file->addAction(newScene);
    QMenu* examples = file->addMenu(tr("New From &Example"));
    examples->menuAction()->setObjectName(QStringLiteral("fileExamples"));
    connect(examples, &QMenu::aboutToShow, this, [this, examples] {
        examples->clear();
        const QDir root(bundledScenesDirectory());
        for (const QString& sub : {QStringLiteral("examples"), QStringLiteral("paper")}) {
            const QDir dir(root.filePath(sub));
            for (const QFileInfo& info :
                 dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
                const QString path = info.absoluteFilePath();
                examples->addAction(sub + QLatin1Char('/') + info.fileName(), this,
                                    [this, path] { openCopy(path); });
            }
        }
        if (examples->isEmpty())
            examples->addAction(tr("No bundled scenes found"))->setEnabled(false);
    });
    QAction* open = make(tr("&Open…"), QStringLiteral("fileOpen"), QKeySequence::Open);
    connect(open, &QAction::triggered, this, [this] {
        const QString start = document_->filePath().isEmpty()
                                  ? bundledScenesDirectory()
                                  : QFileInfo(document_->filePath()).absolutePath();
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open Scene"), start, kSceneFilter);
        if (!path.isEmpty()) openFile(path);
    });
    file->addAction(open);
    QAction* openPlanAction = make(tr("Open &Plan…"), QStringLiteral("fileOpenPlan"));
    connect(openPlanAction, &QAction::triggered, this, [this] {
        const QString start = document_->filePath().isEmpty()
                                  ? QDir::homePath()
                                  : QFileInfo(document_->filePath()).absolutePath();
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Plan"), start,
                                                          tr("Plan files (*.json);;All files (*)"));
        if (!path.isEmpty()) openPlan(path);
    });
    file->addAction(openPlanAction);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->menuAction()->setObjectName(QStringLiteral("fileRecent"));
    connect(recentMenu_, &QMenu::triggered, this, [this](QAction* a) {
        const QString path = a->data().toString();
        if (path.isEmpty()) return;
        if (!QFileInfo::exists(path)) {
            showError(tr("Cannot open scene"),
                      tr("%1: no such file (removed from the recent list)").arg(path));
            recent_->remove(path);
            return;
        }
        openFile(path);
    });
    connect(recent_, &RecentFiles::changed, this, &MainWindow::rebuildRecentMenu);
    rebuildRecentMenu();
    file->addSeparator();
    QAction* saveAction = make(tr("&Save"), QStringLiteral("fileSave"), QKeySequence::Save);
    connect(saveAction, &QAction::triggered, this, &MainWindow::save);
    file->addAction(saveAction);
    QAction* saveAsAction =
        make(tr("Save &As…"), QStringLiteral("fileSaveAs"), QKeySequence::SaveAs);
    connect(saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);
    file->addAction(saveAsAction);
    file->addSeparator();
    QAction* quit = make(tr("&Quit"), QStringLiteral("fileQuit"), QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);
    file->addAction(quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("editUndo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("editRedo"));
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    struct AddKind {
        const char* text;
        const char* name;
        geometry::ShapeKind kind;
        QKeySequence key;
    };
    const AddKind adds[] = {
        {"Add &Box", "editAddBox", geometry::ShapeKind::Box,
         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B)},
        {"Add &Cylinder", "editAddCylinder", geometry::ShapeKind::Cylinder,
         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C)},
        {"Add S&phere", "editAddSphere", geometry::ShapeKind::Sphere,
         QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P)},
    };
    QList<QAction*> addActions;
    for (const AddKind& a : adds) {
        QAction* add = make(tr(a.text), QString::fromLatin1(a.name), a.key);
        const geometry::ShapeKind kind = a.kind;
        connect(add, &QAction::triggered, this, [this, kind] { document_->addObject(kind); });
        edit->addAction(add);
        addActions << add;
    }
    edit->addSeparator();
    QAction* duplicate =
        make(tr("D&uplicate"), QStringLiteral("editDuplicate"), QKeySequence(Qt::CTRL | Qt::Key_D));
    connect(duplicate, &QAction::triggered, this,
            [this] { document_->duplicateEntity(document_->selection()); });
    edit->addAction(duplicate);
    QAction* rename = make(tr("Re&name"), QStringLiteral("editRename"), Qt::Key_F2);
    connect(rename, &QAction::triggered, this, [this] {
        const QModelIndex index = treeModel_->indexOf(document_->selection());
        if (!index.isValid()) return;
        dock(QStringLiteral("sceneDock"))->show();
        dock(QStringLiteral("sceneDock"))->raise();
        tree_->setFocus();
        tree_->edit(index);
    });
    edit->addAction(rename);
    QAction* remove = make(tr("&Delete"), QStringLiteral("editDelete"), QKeySequence::Delete);
    // The 3D view and the tree both take Delete; a text field being edited keeps its own.
    remove->setShortcutContext(Qt::WindowShortcut);
    connect(remove, &QAction::triggered, this, [this] {
        const QString entity = document_->selection();
        if (document_->removeEntity(entity))
            log(LogPanel::Level::Info, tr("deleted %1").arg(entity));
    });
    edit->addAction(remove);

    QMenu* plannerMenu = menuBar()->addMenu(tr("&Planner"));
    struct PlannerAction {
        const char* text;
        const char* name;
        QKeySequence key;
        void (PlannerPanel::*slot)();
    };
    const PlannerAction plannerActions[] = {
        {"&Run", "plannerRunAction", QKeySequence(Qt::Key_F5), &PlannerPanel::run},
        {"&Pause / Resume", "plannerPauseAction", QKeySequence(Qt::Key_F6),
         &PlannerPanel::pauseOrResume},
        {"&Step Expansion", "plannerStepAction", QKeySequence(Qt::Key_F10), &PlannerPanel::step},
        {"Step S&ampler Call", "plannerStepSamplerAction", QKeySequence(Qt::Key_F11),
         &PlannerPanel::stepSampler},
        {"&Cancel", "plannerCancelAction", QKeySequence(Qt::SHIFT | Qt::Key_F5),
         &PlannerPanel::cancel},
    };
    for (const PlannerAction& p : plannerActions) {
        QAction* a = make(tr(p.text), QString::fromLatin1(p.name), p.key);
        connect(a, &QAction::triggered, planner_, p.slot);
        plannerMenu->addAction(a);
    }

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* fit = make(tr("&Fit to Scene"), QStringLiteral("viewFit"), Qt::Key_F);
    fit->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(fit);
    connect(fit, &QAction::triggered, view_, &SceneView::fitToScene);
    view->addAction(fit);
    QAction* grid = make(tr("Show &Grid"), QStringLiteral("viewGrid"), Qt::Key_G);
    grid->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    grid->setCheckable(true);
    grid->setChecked(true);
    addAction(grid);
    connect(grid, &QAction::toggled, view_, &SceneView::setGridVisible);
    view->addAction(grid);
    QAction* axes = make(tr("Show &Axes"), QStringLiteral("viewAxes"));
    axes->setCheckable(true);
    axes->setChecked(true);
    connect(axes, &QAction::toggled, view_, &SceneView::setAxesVisible);
    view->addAction(axes);
    view->addSeparator();
    docksMenu_ = view->addMenu(tr("&Docks"));
    for (QDockWidget* d : dockOrder_) docksMenu_->addAction(d->toggleViewAction());
    QAction* reset = make(tr("&Reset Layout"), QStringLiteral("viewResetLayout"));
    connect(reset, &QAction::triggered, this, &MainWindow::resetLayout);
    view->addAction(reset);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = make(tr("&About HBF Workbench"), QStringLiteral("helpAbout"));
    connect(about, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About HBF Workbench"),
                           tr("<b>HBF Workbench %1</b><p>Hybrid Backward-Forward task and motion "
                              "planning (Garrett, Lozano-Pérez, Kaelbling, IROS 2015).</p>")
                               .arg(QString::fromUtf8(hbf::versionString())));
    });
    help->addAction(about);

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName("mainToolBar");
    bar->addAction(newScene);
    bar->addAction(open);
    bar->addAction(saveAction);
    bar->addSeparator();
    bar->addAction(undo);
    bar->addAction(redo);
    bar->addSeparator();
    for (QAction* a : addActions) bar->addAction(a);
    bar->addAction(duplicate);
    bar->addAction(remove);
    bar->addSeparator();
    bar->addAction(fit);
    bar->addAction(grid);
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recent_->files();
    for (int i = 0; i < files.size(); ++i) {
        const QString& path = files[i];
        QAction* a = recentMenu_->addAction(
            QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        a->setToolTip(path);
        a->setData(path);
        a->setObjectName(QStringLiteral("fileRecent%1").arg(i + 1));
    }
    if (files.isEmpty()) {
        recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
    } else {
        recentMenu_->addSeparator();
        recentMenu_->addAction(tr("&Clear List"), recent_, &RecentFiles::clear);
    }
}

void MainWindow::saveLayout() const {
    auto settings = openSettings();
    settings->setValue(kGeometryKey, saveGeometry());
    settings->setValue(kStateKey, saveState(kLayoutVersion));
}

void MainWindow::restoreLayout() {
    auto settings = openSettings();
    const QByteArray geometry = settings->value(kGeometryKey).toByteArray();
    if (!geometry.isEmpty()) restoreGeometry(geometry);
    const QByteArray state = settings->value(kStateKey).toByteArray();
    if (!state.isEmpty()) restoreState(state, kLayoutVersion);
}

void MainWindow::resetLayout() {
    for (QDockWidget* d : dockOrder_) d->setFloating(false);
    restoreState(defaultLayout_, kLayoutVersion);
    for (QDockWidget* d : dockOrder_) d->show();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    // Closed on purpose: the autosaved copy is not needed for recovery.
    autosave_->clear();
    if (loader_) loader_->waitForFinished();
    planner_->runner()->cancel();
    saveLayout();
    event->accept();
}

}  // namespace hbf::gui
