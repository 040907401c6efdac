#include "MainWindow.h"

#include "SceneGraph.h"
#include "SceneView.h"
#include "util/Version.h"

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

namespace hbf::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    view_ = new SceneView(this);
    setCentralWidget(view_);
    // The default tabletop: a 1.2 m x 0.8 m table whose top is at 0.74 m.
    view_->setContent(makeTable(0.f, 0.f, 1.2f, 0.8f, 0.74f));
    view_->fitToScene();
    createActions();
    setScenePath({});
    resize(1200, 800);
    statusBar()->showMessage(tr("Ready"));
}

void MainWindow::setScenePath(const QString& path) {
    scenePath_ = path;
    const QString name = path.isEmpty() ? tr("untitled") : QFileInfo(path).fileName();
    setWindowTitle(QStringLiteral("%1 — HBF Workbench").arg(name));
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* fit = view->addAction(tr("&Fit to Scene"), view_, &SceneView::fitToScene);
    fit->setShortcut(Qt::Key_F);
    QAction* grid = view->addAction(tr("Show &Grid"));
    grid->setCheckable(true);
    grid->setChecked(true);
    connect(grid, &QAction::toggled, view_, &SceneView::setGridVisible);
    QAction* axes = view->addAction(tr("Show &Axes"));
    axes->setCheckable(true);
    axes->setChecked(true);
    connect(axes, &QAction::toggled, view_, &SceneView::setAxesVisible);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About HBF Workbench"), this, [this] {
        QMessageBox::about(this, tr("About HBF Workbench"),
                           tr("<b>HBF Workbench %1</b><p>Hybrid Backward-Forward task and motion "
                              "planning (Garrett, Lozano-Pérez, Kaelbling, IROS 2015).</p>")
                               .arg(QString::fromUtf8(hbf::versionString())));
    });

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName("mainToolBar");
    bar->addAction(fit);
}

}  // namespace hbf::gui
