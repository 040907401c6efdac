#include "MainWindow.h"

#include "EmptyState.h"
#include "RecentFiles.h"
#include "SceneGraph.h"
#include "SceneView.h"
#include "Settings.h"
#include "util/Version.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

namespace hbf::gui {

namespace {
const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("mainWindow"));
    view_ = new SceneView(this);
    setCentralWidget(view_);
    // The default tabletop: a 1.2 m x 0.8 m table whose top is at 0.74 m.
    view_->setContent(makeTable(0.f, 0.f, 1.2f, 0.8f, 0.74f));
    view_->fitToScene();
    recent_ = new RecentFiles(this);
    setDockNestingEnabled(true);
    createDocks();
    createActions();
    setScenePath({});
    resize(1280, 800);
    plannerStatus_ = new QLabel(tr("Planner: idle"), this);
    statusBar()->addPermanentWidget(plannerStatus_);
    statusBar()->showMessage(tr("Ready"));
    defaultLayout_ = saveState(kLayoutVersion);
    restoreLayout();
}

MainWindow::~MainWindow() = default;

void MainWindow::setScenePath(const QString& path) {
    scenePath_ = path;
    const QString name = path.isEmpty() ? tr("untitled") : QFileInfo(path).fileName();
    // "[*]" is where Qt shows the modified marker once setWindowModified(true) is called.
    setWindowTitle(QStringLiteral("%1[*] — HBF Workbench").arg(name));
}

QList<QDockWidget*> MainWindow::docks() const { return dockOrder_; }

QAction* MainWindow::action(const QString& objectName) const {
    return findChild<QAction*>(objectName);
}

void MainWindow::log(LogPanel::Level level, const QString& message) {
    log_->append(level, message);
    if (level != LogPanel::Level::Info) statusBar()->showMessage(message, 8000);
}

QDockWidget* MainWindow::addDock(const QString& title, const QString& objectName,
                                 QWidget* content, Qt::DockWidgetArea area) {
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
    auto empty = [this](const QString& title, const QString& text) {
        return new EmptyState(title, text, this);
    };
    QDockWidget* scene = addDock(
        tr("Scene"), QStringLiteral("sceneDock"),
        empty(tr("No scene model yet"),
              tr("The robot, fixtures, objects and regions of the open scene will be listed here.")),
        Qt::LeftDockWidgetArea);
    QDockWidget* properties = addDock(
        tr("Properties"), QStringLiteral("propertiesDock"),
        empty(tr("Nothing selected"),
              tr("Select something in the Scene tree or the 3D view to edit its pose, size and "
                 "colour.")),
        Qt::LeftDockWidgetArea);
    QDockWidget* goals = addDock(
        tr("Goals"), QStringLiteral("goalsDock"),
        empty(tr("No goals yet"),
              tr("The goal constraints of the open scene (object in region, on object, holding, "
                 "robot at home) will be listed here.")),
        Qt::LeftDockWidgetArea);
    QDockWidget* planner = addDock(
        tr("Planner"), QStringLiteral("plannerDock"),
        empty(tr("Planner not available yet"),
              tr("Planner settings, Run / Pause / Step / Cancel and live statistics appear here "
                 "once this build includes the HBF planner.")),
        Qt::RightDockWidgetArea);
    QDockWidget* backward = addDock(
        tr("Backward search"), QStringLiteral("backwardSearchDock"),
        empty(tr("No search yet"),
              tr("The relaxed connectivity graph (constraints and the actions achieving them) "
                 "grows here while the planner runs.")),
        Qt::RightDockWidgetArea);
    QDockWidget* approximate = addDock(
        tr("Approximate plan"), QStringLiteral("approximatePlanDock"),
        empty(tr("No approximate plan yet"),
              tr("The relaxed plan of the state being expanded is shown here, action by action, "
                 "during a run.")),
        Qt::RightDockWidgetArea);
    QDockWidget* forward = addDock(
        tr("Forward search"), QStringLiteral("forwardSearchDock"),
        empty(tr("No states yet"),
              tr("Expanded forward-search states with g, h, parent and creating action are "
                 "listed here during a run.")),
        Qt::RightDockWidgetArea);
    QDockWidget* plan = addDock(
        tr("Plan"), QStringLiteral("planDock"),
        empty(tr("No plan yet"),
              tr("When a run finds a plan, its actions and the animation timeline appear here.")),
        Qt::BottomDockWidgetArea);
    QDockWidget* bench = addDock(
        tr("Benchmark"), QStringLiteral("benchmarkDock"),
        empty(tr("No benchmark yet"),
              tr("Trials of the open scene and their charts (success rate, runtimes, states "
                 "visited) appear here.")),
        Qt::BottomDockWidgetArea);
    log_ = new LogPanel(this);
    QDockWidget* logDock = addDock(tr("Log"), QStringLiteral("logDock"), log_,
                                   Qt::BottomDockWidgetArea);

    splitDockWidget(scene, properties, Qt::Vertical);
    tabifyDockWidget(properties, goals);
    properties->raise();
    splitDockWidget(planner, backward, Qt::Vertical);
    tabifyDockWidget(backward, approximate);
    tabifyDockWidget(approximate, forward);
    backward->raise();
    tabifyDockWidget(logDock, plan);
    tabifyDockWidget(plan, bench);
    logDock->raise();
    resizeDocks({scene, planner}, {260, 300}, Qt::Horizontal);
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
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->menuAction()->setObjectName(QStringLiteral("fileRecent"));
    connect(recent_, &RecentFiles::changed, this, &MainWindow::rebuildRecentMenu);
    rebuildRecentMenu();
    file->addSeparator();
    QAction* quit = make(tr("&Quit"), QStringLiteral("fileQuit"), QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);
    file->addAction(quit);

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
    saveLayout();
    event->accept();
}

}  // namespace hbf::gui
