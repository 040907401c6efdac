// MainWindow: the window itself, the document it shows and the dock layout it saves. The docks,
// the menus and the file commands have a file each (MainWindowDocks.cpp, MainWindowActions.cpp,
// MainWindowFiles.cpp).
#include "MainWindow.h"

#include "Autosave.h"
#include "BenchmarkPanel.h"
#include "EntityId.h"
#include "GoalsPanel.h"
#include "ParamEditor.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "PropertiesPanel.h"
#include "RecentFiles.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "SceneTreeModel.h"
#include "SceneView.h"
#include "Settings.h"
#include "manipulation/TabletopProblem.h"
#include "planio/ParamCatalogue.h"
#include "planio/ProblemFile.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPainter>
#include <QStatusBar>
#include <QTreeView>
#include <QUndoGroup>

namespace hbf::gui {

namespace {
const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("mainWindow"));
    view_ = new SceneView(this);
    setCentralWidget(view_);
    renderer_ = std::make_unique<SceneRenderer>();
    recent_ = new RecentFiles(this);
    undoGroup_ = new QUndoGroup(this);
    autosave_ = new Autosave(this);
    installDefaultPrompts();
    setDockNestingEnabled(true);
    createDocks();
    createActions();
    sceneCheck_ = new QLabel(this);
    sceneCheck_->setObjectName(QStringLiteral("sceneCheck"));
    sceneCheck_->hide();
    ghostLegend_ = new QLabel(this);
    ghostLegend_->setObjectName(QStringLiteral("ghostLegend"));
    ghostLegend_->setToolTip(
        tr("The translucent cyan robots and the translucent objects in the 3D view are ghosts: the "
           "sampled values behind what is selected in the Backward search, Approximate plan or "
           "Forward search dock (a whole state for a forward state). They are drawn in the run's "
           "scene and go when the selection is cleared, the plan plays or the scene is edited."));
    ghostLegend_->hide();
    connectRunOwnership();
    connect(planner_->runner(), &PlannerRunner::started, this, &MainWindow::warnIfSceneHasErrors);
    connect(properties_, &PropertiesPanel::fieldEntered, view_,
            [this] { view_->setFocus(Qt::OtherFocusReason); });
    qApp->installEventFilter(this);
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
    statusBar()->addPermanentWidget(sceneCheck_);
    statusBar()->addPermanentWidget(ghostLegend_);
    statusBar()->addPermanentWidget(plannerStatus_);
    statusBar()->showMessage(tr("Ready"));
    defaultLayout_ = saveState(kLayoutVersion);
    restoreLayout();
}

MainWindow::~MainWindow() {
    // The document is a child and is destroyed after this body, by ~QObject: its signals (a
    // modified-state change as the undo stack goes) must not reach the half-destroyed window.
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
    connect(document_, &SceneDocument::sceneChanged, this, &MainWindow::checkScene);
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
        if (!entity.isEmpty())
            statusBar()->showMessage(tr("Selected %1").arg(describeEntity(entity)), 4000);
    });
    connect(document_, &SceneDocument::sceneChanged, this, &MainWindow::updateStaleness);
    view_->setSelectedEntity({});
    plan_->stopPlayback();
    updatePlannerProblem();
    sceneFindings_.clear();  // another document: its findings are all new
    checkScene();
    fitOnNextBuild_ = true;
    rebuildView();
    updateTitle();
    updateEditActions();
    if (old) {
        forgetRun();  // the docks showed the old document's run
        undoGroup_->removeStack(old->undoStack());
        // Nothing may hear from it again: its undo stack still signals while it is destroyed,
        // which can be inside ~MainWindow when the deferred deletion has not run.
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
    // The parameters' baseline is what the scene itself asks for (defaults, preset, its
    // planner.params); the editor's changes go over it, as `hbf plan --set` goes over the file.
    planner_->paramEditor()->setBaseline(
        planio::runParams(scene::SceneKind::Tabletop, snapshot->planner));
    planner_->setProblem(
        tr("Tabletop scene \"%1\" (%2): %n goal constraint(s).", nullptr,
           int(snapshot->goal.size()))
            .arg(name, document_->displayName()),
        // The Planner dock's changed parameters, copied now: as `hbf plan --set` gives them.
        [snapshot, settings = planner_->paramEditor()->settings()] {
            return planio::tabletopProblem(*snapshot, settings);
        },
        snapshot);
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
    if (!state.isEmpty() && restoreState(state, kLayoutVersion)) sizeDocksOnShow_ = false;
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (!sizeDocksOnShow_) return;
    sizeDocksOnShow_ = false;
    sizeDocks();
}

void MainWindow::resetLayout() {
    for (QDockWidget* d : dockOrder_) d->setFloating(false);
    restoreState(defaultLayout_, kLayoutVersion);
    for (QDockWidget* d : dockOrder_) d->show();
    if (isVisible()) sizeDocks();
    else sizeDocksOnShow_ = true;
}

}  // namespace hbf::gui
