// MainWindow's menus, their actions and shortcuts (docs/gui.md, "Shortcuts"), and the toolbar.
#include "MainWindow.h"

#include "PlannerPanel.h"
#include "RecentFiles.h"
#include "SceneDocument.h"
#include "SceneTreeModel.h"
#include "SceneView.h"
#include "geometry/Shape.h"
#include "util/Version.h"

#include <QAction>
#include <QDockWidget>
#include <QMenuBar>
#include <QToolBar>
#include <QTreeView>
#include <QUndoGroup>

#include <initializer_list>

namespace hbf::gui {

QAction* MainWindow::makeAction(const QString& text, const QString& objectName,
                                const QKeySequence& key) {
    auto* a = new QAction(text, this);
    a->setObjectName(objectName);
    if (!key.isEmpty()) a->setShortcut(key);
    return a;
}

void MainWindow::createActions() {
    createFileMenu();
    createEditMenu();
    createPlannerMenu();
    createViewMenu();
    createHelpMenu();
    createToolBar();
}

void MainWindow::createFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newScene = makeAction(tr("&New Scene"), QStringLiteral("fileNew"), QKeySequence::New);
    connect(newScene, &QAction::triggered, this, &MainWindow::newScene);
    file->addAction(newScene);
    QMenu* examples = file->addMenu(tr("New From &Example"));
    examples->menuAction()->setObjectName(QStringLiteral("fileExamples"));
    connect(examples, &QMenu::aboutToShow, this, [this, examples] { fillExamplesMenu(examples); });
    QAction* open = makeAction(tr("&Open…"), QStringLiteral("fileOpen"), QKeySequence::Open);
    connect(open, &QAction::triggered, this, &MainWindow::chooseAndOpenFile);
    file->addAction(open);
    QAction* openPlanAction = makeAction(tr("Open &Plan…"), QStringLiteral("fileOpenPlan"));
    connect(openPlanAction, &QAction::triggered, this, &MainWindow::chooseAndOpenPlan);
    file->addAction(openPlanAction);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->menuAction()->setObjectName(QStringLiteral("fileRecent"));
    connect(recentMenu_, &QMenu::triggered, this, &MainWindow::openRecent);
    connect(recent_, &RecentFiles::changed, this, &MainWindow::rebuildRecentMenu);
    rebuildRecentMenu();
    file->addSeparator();
    QAction* saveAction = makeAction(tr("&Save"), QStringLiteral("fileSave"), QKeySequence::Save);
    connect(saveAction, &QAction::triggered, this, &MainWindow::save);
    file->addAction(saveAction);
    QAction* saveAsAction =
        makeAction(tr("Save &As…"), QStringLiteral("fileSaveAs"), QKeySequence::SaveAs);
    connect(saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);
    file->addAction(saveAsAction);
    file->addSeparator();
    QAction* quit = makeAction(tr("&Quit"), QStringLiteral("fileQuit"), QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);
    file->addAction(quit);
}

void MainWindow::createEditMenu() {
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
    for (const AddKind& a : adds) {
        QAction* add = makeAction(tr(a.text), QString::fromLatin1(a.name), a.key);
        const geometry::ShapeKind kind = a.kind;
        connect(add, &QAction::triggered, this, [this, kind] { document_->addObject(kind); });
        edit->addAction(add);
    }
    edit->addSeparator();
    QAction* duplicate = makeAction(tr("D&uplicate"), QStringLiteral("editDuplicate"),
                                    QKeySequence(Qt::CTRL | Qt::Key_D));
    connect(duplicate, &QAction::triggered, this,
            [this] { document_->duplicateEntity(document_->selection()); });
    edit->addAction(duplicate);
    QAction* rename = makeAction(tr("Re&name"), QStringLiteral("editRename"), Qt::Key_F2);
    connect(rename, &QAction::triggered, this, &MainWindow::renameSelection);
    edit->addAction(rename);
    QAction* remove = makeAction(tr("&Delete"), QStringLiteral("editDelete"), QKeySequence::Delete);
    // The 3D view and the tree both take Delete; a text field being edited keeps its own.
    remove->setShortcutContext(Qt::WindowShortcut);
    connect(remove, &QAction::triggered, this, &MainWindow::deleteSelection);
    edit->addAction(remove);
}

void MainWindow::renameSelection() {
    const QModelIndex index = treeModel_->indexOf(document_->selection());
    if (!index.isValid()) return;
    dock(QStringLiteral("sceneDock"))->show();
    dock(QStringLiteral("sceneDock"))->raise();
    tree_->setFocus();
    tree_->edit(index);
}

void MainWindow::deleteSelection() {
    const QString entity = document_->selection();
    if (document_->removeEntity(entity)) log(LogPanel::Level::Info, tr("deleted %1").arg(entity));
}

void MainWindow::createPlannerMenu() {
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
        QAction* a = makeAction(tr(p.text), QString::fromLatin1(p.name), p.key);
        connect(a, &QAction::triggered, planner_, p.slot);
        plannerMenu->addAction(a);
    }
}

void MainWindow::createViewMenu() {
    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* fit = makeAction(tr("&Fit to Scene"), QStringLiteral("viewFit"), Qt::Key_F);
    fit->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(fit);
    connect(fit, &QAction::triggered, view_, &SceneView::fitToScene);
    view->addAction(fit);
    QAction* grid = makeAction(tr("Show &Grid"), QStringLiteral("viewGrid"), Qt::Key_G);
    grid->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    grid->setCheckable(true);
    grid->setChecked(true);
    addAction(grid);
    connect(grid, &QAction::toggled, view_, &SceneView::setGridVisible);
    view->addAction(grid);
    QAction* axes = makeAction(tr("Show &Axes"), QStringLiteral("viewAxes"));
    axes->setCheckable(true);
    axes->setChecked(true);
    connect(axes, &QAction::toggled, view_, &SceneView::setAxesVisible);
    view->addAction(axes);
    view->addSeparator();
    docksMenu_ = view->addMenu(tr("&Docks"));
    for (QDockWidget* d : dockOrder_) docksMenu_->addAction(d->toggleViewAction());
    QAction* reset = makeAction(tr("&Reset Layout"), QStringLiteral("viewResetLayout"));
    connect(reset, &QAction::triggered, this, &MainWindow::resetLayout);
    view->addAction(reset);
}

void MainWindow::createHelpMenu() {
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = makeAction(tr("&About HBF Workbench"), QStringLiteral("helpAbout"));
    connect(about, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About HBF Workbench"),
                           tr("<b>HBF Workbench %1</b><p>Hybrid Backward-Forward task and motion "
                              "planning (Garrett, Lozano-Pérez, Kaelbling, IROS 2015).</p>")
                               .arg(QString::fromUtf8(hbf::versionString())));
    });
    help->addAction(about);
}

void MainWindow::createToolBar() {
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName("mainToolBar");
    // Groups of actions by object name, a separator between groups.
    const std::initializer_list<const char*> groups[] = {
        {"fileNew", "fileOpen", "fileSave"},
        {"editUndo", "editRedo"},
        {"editAddBox", "editAddCylinder", "editAddSphere", "editDuplicate", "editDelete"},
        {"viewFit", "viewGrid"},
    };
    bool first = true;
    for (const auto& group : groups) {
        if (!first) bar->addSeparator();
        first = false;
        for (const char* name : group) bar->addAction(action(QString::fromLatin1(name)));
    }
}

}  // namespace hbf::gui
