// MainWindow's menus, their actions and shortcuts (docs/gui.md, "Shortcuts"), and the toolbar.
#include "MainWindow.h"

#include "PlannerPanel.h"
#include "RecentFiles.h"
#include "SceneDocument.h"
#include "SceneTreeModel.h"
#include "SceneView.h"
#include "Settings.h"
#include "geometry/Shape.h"
#include "util/Version.h"

#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QMenuBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>
#include <QTreeView>
#include <QUndoGroup>

#include <initializer_list>

namespace hbf::gui {

namespace {
const QString kInvertWheelKey = QStringLiteral("view/invertWheelZoom");

// The platform's keys for a standard command, or `fallback` where the platform has none: a plain
// X11 session (no GNOME or KDE theme) binds no key to Save As.
QList<QKeySequence> standardKeys(QKeySequence::StandardKey key, const QKeySequence& fallback) {
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    if (keys.isEmpty()) keys << fallback;
    return keys;
}

// A dialog that stays open beside the window (Help), created once.
QDialog* helpDialog(QWidget* parent, const QString& title, QWidget* content, QSize size) {
    auto* dialog = new QDialog(parent);
    dialog->setWindowTitle(title);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(content);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    layout->addWidget(buttons);
    dialog->resize(size);
    return dialog;
}
}  // namespace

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
    QAction* newScene = makeAction(tr("&New Scene"), QStringLiteral("fileNew"));
    newScene->setShortcuts(standardKeys(QKeySequence::New, QKeySequence(Qt::CTRL | Qt::Key_N)));
    connect(newScene, &QAction::triggered, this, &MainWindow::newScene);
    file->addAction(newScene);
    QMenu* examples = file->addMenu(tr("New From &Example"));
    examples->menuAction()->setObjectName(QStringLiteral("fileExamples"));
    connect(examples, &QMenu::aboutToShow, this, [this, examples] { fillExamplesMenu(examples); });
    QAction* open = makeAction(tr("&Open…"), QStringLiteral("fileOpen"));
    open->setShortcuts(standardKeys(QKeySequence::Open, QKeySequence(Qt::CTRL | Qt::Key_O)));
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
    QAction* saveAction = makeAction(tr("&Save"), QStringLiteral("fileSave"));
    saveAction->setShortcuts(standardKeys(QKeySequence::Save, QKeySequence(Qt::CTRL | Qt::Key_S)));
    connect(saveAction, &QAction::triggered, this, &MainWindow::save);
    file->addAction(saveAction);
    QAction* saveAsAction = makeAction(tr("Save &As…"), QStringLiteral("fileSaveAs"));
    saveAsAction->setShortcuts(
        standardKeys(QKeySequence::SaveAs, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
    connect(saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);
    file->addAction(saveAsAction);
    file->addSeparator();
    QAction* quit = makeAction(tr("&Quit"), QStringLiteral("fileQuit"));
    quit->setShortcuts(standardKeys(QKeySequence::Quit, QKeySequence(Qt::CTRL | Qt::Key_Q)));
    connect(quit, &QAction::triggered, this, &QWidget::close);
    file->addAction(quit);
}

void MainWindow::createEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("editUndo"));
    undo->setShortcuts(standardKeys(QKeySequence::Undo, QKeySequence(Qt::CTRL | Qt::Key_Z)));
    QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("editRedo"));
    QList<QKeySequence> redoKeys =
        standardKeys(QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::Key_Y)))
        redoKeys << QKeySequence(Qt::CTRL | Qt::Key_Y);
    redo->setShortcuts(redoKeys);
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
    const QString name = describeEntity(entity);  // before it is gone
    if (document_->removeEntity(entity)) log(LogPanel::Level::Info, tr("deleted %1").arg(name));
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
        const auto slot = p.slot;
        connect(a, &QAction::triggered, this, [this, slot] {
            commitFocusedField();  // a value typed into Properties is part of what is planned
            (planner_->*slot)();
        });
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
    QAction* invert = makeAction(tr("&Invert Wheel Zoom"), QStringLiteral("viewInvertWheel"));
    invert->setCheckable(true);
    invert->setChecked(openSettings()->value(kInvertWheelKey, false).toBool());
    view_->setWheelZoomInverted(invert->isChecked());
    connect(invert, &QAction::toggled, this, [this](bool on) {
        view_->setWheelZoomInverted(on);
        openSettings()->setValue(kInvertWheelKey, on);
    });
    view->addAction(invert);
    view->addSeparator();
    docksMenu_ = view->addMenu(tr("&Docks"));
    for (QDockWidget* d : dockOrder_) docksMenu_->addAction(d->toggleViewAction());
    QAction* reset = makeAction(tr("&Reset Layout"), QStringLiteral("viewResetLayout"));
    connect(reset, &QAction::triggered, this, &MainWindow::resetLayout);
    view->addAction(reset);
}

void MainWindow::createHelpMenu() {
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* guide = makeAction(tr("&User Guide"), QStringLiteral("helpGuide"));
    guide->setShortcuts(standardKeys(QKeySequence::HelpContents, QKeySequence(Qt::Key_F1)));
    connect(guide, &QAction::triggered, this, &MainWindow::showUserGuide);
    help->addAction(guide);
    QAction* keys = makeAction(tr("&Keyboard Shortcuts"), QStringLiteral("helpShortcuts"));
    connect(keys, &QAction::triggered, this, &MainWindow::showShortcuts);
    help->addAction(keys);
    help->addSeparator();
    QAction* about = makeAction(tr("&About HBF Workbench"), QStringLiteral("helpAbout"));
    connect(about, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About HBF Workbench"),
                           tr("<b>HBF Workbench %1</b><p>Hybrid Backward-Forward task and motion "
                              "planning (Garrett, Lozano-Pérez, Kaelbling, IROS 2015).</p>")
                               .arg(QString::fromUtf8(hbf::versionString())));
    });
    help->addAction(about);
}

QDialog* MainWindow::showUserGuide() {
    if (!guide_) {
        auto* text = new QTextBrowser;
        text->setObjectName(QStringLiteral("userGuide"));
        text->setOpenExternalLinks(true);
        text->setSource(QUrl(QStringLiteral("qrc:/help/guide.html")));
        guide_ = helpDialog(this, tr("HBF Workbench — User Guide"), text, QSize(640, 600));
    }
    guide_->show();
    guide_->raise();
    return guide_;
}

// The shortcuts as the actions have them now (so the list cannot go out of date), menu by menu.
QDialog* MainWindow::showShortcuts() {
    if (!shortcuts_) {
        auto* table = new QTableWidget(0, 3);
        table->setObjectName(QStringLiteral("shortcutTable"));
        table->setHorizontalHeaderLabels({tr("menu"), tr("command"), tr("keys")});
        table->verticalHeader()->hide();
        table->setEditTriggers(QAbstractItemView::NoEditTriggers);
        for (QAction* m : menuBar()->actions()) {
            if (!m->menu()) continue;
            for (QAction* a : m->menu()->actions()) {
                if (a->shortcuts().isEmpty()) continue;
                QStringList keys;
                for (const QKeySequence& k : a->shortcuts())
                    keys << k.toString(QKeySequence::NativeText);
                const int row = table->rowCount();
                table->insertRow(row);
                table->setItem(row, 0, new QTableWidgetItem(m->text().remove(QLatin1Char('&'))));
                table->setItem(row, 1, new QTableWidgetItem(a->text().remove(QLatin1Char('&'))));
                table->setItem(row, 2, new QTableWidgetItem(keys.join(QStringLiteral(", "))));
            }
        }
        table->resizeColumnsToContents();
        table->horizontalHeader()->setStretchLastSection(true);
        shortcuts_ = helpDialog(this, tr("Keyboard Shortcuts"), table, QSize(520, 560));
    }
    shortcuts_->show();
    shortcuts_->raise();
    return shortcuts_;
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
        // The run's controls stay at hand when the Planner dock is scrolled, tabbed or closed.
        {"plannerRunAction", "plannerPauseAction", "plannerStepAction", "plannerCancelAction"},
    };
    bool first = true;
    for (const auto& group : groups) {
        if (!first) bar->addSeparator();
        first = false;
        for (const char* name : group) bar->addAction(action(QString::fromLatin1(name)));
    }
}

}  // namespace hbf::gui
