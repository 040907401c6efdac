#include "EntityId.h"
#include "EventProfiler.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "RecentFiles.h"
#include "SceneDocument.h"
#include "SceneTreeModel.h"
#include "SceneView.h"
#include "Settings.h"
#include "SurfaceFormat.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/TabletopProblem.h"
#include "planner/Planner.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneLoader.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QListView>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QTableView>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QSet>
#include <QSignalSpy>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>
#include <algorithm>
#include <functional>
#include <tuple>
#include <vector>

#include "ImageChecks.h"

using hbf::gui::MainWindow;

namespace {

// H_0 does not solve p6 (docs/benchmarks.md): with it a run on p6 lasts until it is cancelled or
// its time limit (H_FF solves p6 in well under a second now).
void chooseHeuristicZero(hbf::gui::PlannerPanel* panel) {
    auto* box = panel->findChild<QComboBox*>(QStringLiteral("plannerHeuristic"));
    QVERIFY(box);
    box->setCurrentIndex(box->findData(int(hbf::planner::HeuristicKind::Zero)));
    QCOMPARE(panel->options().heuristic, hbf::planner::HeuristicKind::Zero);
}

struct Ticks {
    double worst = 0;
    double p99 = 0;
    double median = 0;
    quint64 frames = 0;
    double worstFrameMs = 0;
};

static Ticks summarise(std::vector<double> ticks) {
    Ticks t;
    if (ticks.empty()) return t;
    std::sort(ticks.begin(), ticks.end());
    t.worst = ticks.back();
    t.p99 = ticks[std::min(ticks.size() - 1, std::size_t(double(ticks.size()) * 0.99))];
    t.median = ticks[ticks.size() / 2];
    return t;
}

static void logSlowest(const char* phase) {
    auto* app = hbf::gui::test::ProfilingApplication::instance();
    if (!app) return;
    app->stopProfiling();
    for (const auto& d : app->slowest(8))
        qInfo("p6 %s: %.1f ms in %s", phase, d.ms, qPrintable(d.what));
}

}  // namespace

// The asan and tsan test presets set HBF_SANITIZER: instrumented code runs several times slower,
// so the wall-clock guards (not the checks of what happened) are loosened by this factor there.
static double sanitizerSlowdown() { return qEnvironmentVariableIsSet("HBF_SANITIZER") ? 20.0 : 1.0; }

class MainWindowTest : public QObject {
    Q_OBJECT
  private slots:
    void rendersTheTableNotABlankFrame() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* view = window.sceneView();
        QSignalSpy frames(view, &hbf::gui::SceneView::frameRendered);
        view->requestFrame();
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1, 10000);
        const QImage image = view->grabFramebuffer();
        QVERIFY(!image.isNull());
        QVERIFY(image.width() > 100 && image.height() > 100);
        const int colours = hbf::gui::test::colourStats(image, 7).first;
        // Background, grid, table top and legs at least: far more than one colour.
        QVERIFY2(colours > 10, qPrintable(QStringLiteral("only %1 colours").arg(colours)));
        // The table is drawn: some pixel is brownish (r > g > b).
        bool wood = false;
        for (int y = 0; y < image.height() && !wood; y += 3) {
            for (int x = 0; x < image.width() && !wood; x += 3) {
                const QColor c = image.pixelColor(x, y);
                wood = c.red() > 90 && c.red() > c.green() + 20 && c.green() > c.blue() + 10;
            }
        }
        QVERIFY2(wood, "no table-coloured pixel in the frame");
    }

    // An edit that leaves an object floating is said at once: the Scene tree marks the object
    // with the finding in its tooltip, the status bar counts it, the Log says it once; undoing
    // the edit clears it. A robot moved into the table is an error.
    void editsThatBreakTheSceneAreSaidAtOnce() {
        MainWindow window;
        window.show();
        hbf::gui::SceneDocument* doc = window.document();
        auto* label = window.findChild<QLabel*>(QStringLiteral("sceneCheck"));
        QVERIFY(label);
        QVERIFY(label->isHidden());  // the default scene is sound
        // A box added by the window stands on the table: still sound.
        QVERIFY(!doc->addObject(hbf::geometry::ShapeKind::Box).isEmpty());
        QVERIFY(label->isHidden());
        QCOMPARE(doc->scene().objects.size(), std::size_t(1));
        const QString a = hbf::gui::EntityId::object(doc->scene().objects.front().id);
        const std::string id = doc->scene().objects.front().id;
        Eigen::Vector3d xyz = doc->scene().objects.front().pose.xyz();
        QVERIFY(doc->setPose(a, xyz + Eigen::Vector3d(0, 0, 0.05),
                             doc->scene().objects.front().pose.rpy()));
        QVERIFY(window.sceneTreeModel()->findingsOf(id).contains(QStringLiteral("floats 5 cm")));
        QVERIFY(!label->isHidden());
        QVERIFY(label->text().contains(QStringLiteral("1 warning")));
        const QModelIndex row = window.sceneTreeModel()->indexOf(a);
        QVERIFY(row.data(Qt::ToolTipRole).toString().contains(QStringLiteral("floats 5 cm")));
        QVERIFY(row.data(Qt::ForegroundRole).isValid());
        doc->undoStack()->undo();
        QVERIFY(window.sceneTreeModel()->findingsOf(id).isEmpty());
        QVERIFY(label->isHidden());
        QVERIFY(!row.data(Qt::ForegroundRole).isValid());
    }

    void titleShowsTheFileName() {
        MainWindow window;
        window.setScenePath(QStringLiteral("/tmp/some/push_cabinet.json"));
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("push_cabinet.json")));
        // The modified marker is Qt's "[*]" placeholder, shown once the window is modified.
        QVERIFY(window.windowTitle().contains(QStringLiteral("[*]")));
        window.setWindowModified(true);
        QVERIFY(window.isWindowModified());
        window.setScenePath({});
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("untitled")));
    }

    void settingsAreIsolatedInTests() {
        QVERIFY(hbf::gui::settingsIsolated());
        auto settings = hbf::gui::openSettings();
        QVERIFY(settings->fileName().startsWith(QDir::tempPath()));
        QVERIFY(!settings->fileName().contains(QDir::homePath() + QStringLiteral("/.config")));
    }

    void hasEveryDockAndTheyAreMovable() {
        MainWindow window;
        const QStringList names{"sceneDock",          "propertiesDock",
                                "goalsDock",          "plannerDock",
                                "backwardSearchDock", "approximatePlanDock",
                                "forwardSearchDock",  "planDock",
                                "benchmarkDock",      "logDock"};
        QCOMPARE(window.docks().size(), names.size());
        for (const QString& name : names) {
            QDockWidget* dock = window.dock(name);
            QVERIFY2(dock, qPrintable(name));
            QVERIFY(dock->features().testFlag(QDockWidget::DockWidgetMovable));
            QVERIFY(dock->features().testFlag(QDockWidget::DockWidgetFloatable));
            QVERIFY(dock->widget());
        }
    }

    void dockLayoutIsRememberedBetweenSessions() {
        {
            MainWindow window;
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.dock(QStringLiteral("benchmarkDock"))->hide();
            window.dock(QStringLiteral("goalsDock"))->setFloating(true);
            window.removeDockWidget(window.dock(QStringLiteral("logDock")));
            window.addDockWidget(Qt::TopDockWidgetArea, window.dock(QStringLiteral("logDock")));
            window.dock(QStringLiteral("logDock"))->show();
            window.close();
        }
        {
            MainWindow window;
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            QVERIFY(window.dock(QStringLiteral("benchmarkDock"))->isHidden());
            QVERIFY(window.dock(QStringLiteral("goalsDock"))->isFloating());
            QCOMPARE(window.dockWidgetArea(window.dock(QStringLiteral("logDock"))),
                     Qt::TopDockWidgetArea);
            window.resetLayout();
            QVERIFY(!window.dock(QStringLiteral("benchmarkDock"))->isHidden());
            QVERIFY(!window.dock(QStringLiteral("goalsDock"))->isFloating());
            QCOMPARE(window.dockWidgetArea(window.dock(QStringLiteral("logDock"))),
                     Qt::BottomDockWidgetArea);
            window.close();
        }
    }

    void recentFilesAreKeptNewestFirstAndListedInTheMenu() {
        MainWindow window;
        window.recentFiles()->clear();
        for (int i = 0; i < hbf::gui::RecentFiles::kMaxFiles + 3; ++i) {
            window.recentFiles()->add(QStringLiteral("/tmp/scene%1.json").arg(i));
        }
        window.recentFiles()->add(QStringLiteral("/tmp/scene5.json"));
        const QStringList files = window.recentFiles()->files();
        QCOMPARE(files.size(), hbf::gui::RecentFiles::kMaxFiles);
        QCOMPARE(files.front(), QStringLiteral("/tmp/scene5.json"));
        QCOMPARE(files.count(QStringLiteral("/tmp/scene5.json")), 1);
        // A second window (the next session) reads the same list.
        hbf::gui::RecentFiles again;
        QCOMPARE(again.files(), files);
        QAction* first = window.action(QStringLiteral("fileRecent1"));
        QVERIFY(first);
        QCOMPARE(first->data().toString(), QStringLiteral("/tmp/scene5.json"));
        window.recentFiles()->clear();
        QVERIFY(!window.action(QStringLiteral("fileRecent1")));
    }

    void actionsHaveShortcuts() {
        MainWindow window;
        QCOMPARE(window.action(QStringLiteral("fileQuit"))->shortcut(),
                 QKeySequence(QKeySequence::Quit));
        QCOMPARE(window.action(QStringLiteral("viewFit"))->shortcut(), QKeySequence(Qt::Key_F));
    }

    void blocksworldProblemOpensInThePlannerAndRunsFromTheMenu() {
        MainWindow window;
        window.show();
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/blocksworld/sussman.json"));
        QTRY_COMPARE(opened.count(), 1);
        hbf::gui::PlannerPanel* panel = window.plannerPanel();
        QVERIFY(panel->hasProblem());
        QSignalSpy finished(panel, &hbf::gui::PlannerPanel::finished);
        window.action(QStringLiteral("plannerRunAction"))->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        auto* plan = window.findChild<QListWidget*>(QStringLiteral("planList"));
        QVERIFY(plan && plan->count() > 0);
        QVERIFY2(plan->item(0)->text().startsWith(QStringLiteral("1. ")),
                 qPrintable(plan->item(0)->text()));
        QVERIFY2(window.logPanel()->text().contains(QStringLiteral("solved after")),
                 qPrintable(window.logPanel()->text()));
        auto* forward = window.findChild<QTableView*>(QStringLiteral("forwardSearchTable"));
        QVERIFY(forward && forward->model()->rowCount() > 0);
        QCOMPARE(forward->model()->index(0, 6).data().toString(),
                 QStringLiteral("(initial state)"));
        auto* approximate = window.findChild<QListView*>(QStringLiteral("approximatePlanList"));
        QVERIFY(approximate);
    }

    // Determinism (issue 7, docs/reliability.md): the workbench's run on a file and a headless
    // solve of the same file with the run's options give the same plan, action by action and
    // waypoint by waypoint.
    void guiPlanEqualsTheHeadlessPlan() {
        for (const char* relative : {"scenes/examples/push_cabinet.json", "scenes/examples/kitchen.json",
                                     "scenes/paper/p3_regrasp.json"}) {
            const QString path = QStringLiteral(HBF_SOURCE_DIR "/") + QLatin1String(relative);
            MainWindow window;
            QSignalSpy opened(&window, &MainWindow::documentOpened);
            window.openFile(path);
            QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 20000);
            hbf::gui::PlannerPanel* panel = window.plannerPanel();
            QSignalSpy finished(panel, &hbf::gui::PlannerPanel::finished);
            panel->run();
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
            const auto gui = finished.front().front().value<hbf::planner::Result>();
            QVERIFY2(gui.solved(), relative);

            auto problem = hbf::manipulation::buildProblem(
                hbf::scene::loadScene(path.toStdString(), hbf::scene::fullLoadOptions()));
            hbf::planner::Control control;
            if (panel->runTimeLimit() > 0) control.setTimeLimit(panel->runTimeLimit());
            const hbf::planner::Result headless =
                hbf::planner::Planner(panel->runOptions()).solve(*problem, control);
            QVERIFY2(headless.solved(), relative);
            QCOMPARE(gui.plan.size(), headless.plan.size());
            for (size_t i = 0; i < gui.plan.size(); ++i) {
                QCOMPARE(gui.plan[i].name, headless.plan[i].name);
                const auto* a =
                    dynamic_cast<const hbf::manipulation::ManipulationPayload*>(gui.plan[i].payload.get());
                const auto* b = dynamic_cast<const hbf::manipulation::ManipulationPayload*>(
                    headless.plan[i].payload.get());
                QVERIFY(a && b);
                QCOMPARE(a->path.size(), b->path.size());
                for (size_t k = 0; k < a->path.size(); ++k) QVERIFY(a->path[k] == b->path[k]);
            }
            qInfo("%s: the workbench's plan and the headless one: %zu identical actions", relative,
                  gui.plan.size());
        }
    }

    void statusLineFollowsPauseAndResume() {
        MainWindow window;
        window.show();
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p6_separate.json"));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 20000);
        hbf::gui::PlannerPanel* panel = window.plannerPanel();
        chooseHeuristicZero(panel);
        auto* status = panel->findChild<QLabel*>(QStringLiteral("plannerStatus"));
        QVERIFY(status);
        QSignalSpy finished(panel, &hbf::gui::PlannerPanel::finished);
        QTest::mouseClick(panel->button(QStringLiteral("plannerRun")), Qt::LeftButton);
        QCOMPARE(status->text(), QStringLiteral("Running…"));
        QTest::mouseClick(panel->button(QStringLiteral("plannerPause")), Qt::LeftButton);
        QTRY_VERIFY2(status->text().startsWith(QStringLiteral("Paused")),
                     qPrintable(status->text()));
        QTest::mouseClick(panel->button(QStringLiteral("plannerPause")), Qt::LeftButton);
        QTRY_COMPARE(status->text(), QStringLiteral("Running…"));
        QTest::mouseClick(panel->button(QStringLiteral("plannerCancel")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 5000);
        QVERIFY2(status->text().startsWith(QStringLiteral("cancelled")),
                 qPrintable(status->text()));
    }

    void tabletopSceneIsPlannedFromTheWindowLikeHeadless() {
        const QString file = QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json");
        // Headless: the same scene, problem and options on this thread.
        const hbf::scene::Scene scene = hbf::gui::SceneDocument::readFile(file);
        auto problem = hbf::manipulation::buildProblem(scene);
        hbf::planner::Control control;
        hbf::planner::PlannerOptions options;  // the panel's defaults: gbfs, H_FF, seed 1
        const hbf::planner::Result headless =
            hbf::planner::Planner(options).solve(*problem, control);
        QVERIFY(headless.solved());

        MainWindow window;
        window.show();
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(file);
        QTRY_COMPARE(opened.count(), 1);
        hbf::gui::PlannerPanel* panel = window.plannerPanel();
        QVERIFY(panel->hasProblem());
        QSignalSpy finished(panel, &hbf::gui::PlannerPanel::finished);
        QTest::mouseClick(panel->button(QStringLiteral("plannerRun")), Qt::LeftButton);
        // Editing while the run goes never touches the run's copy of the scene.
        window.document()->addObject(hbf::geometry::ShapeKind::Box);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        const auto result = finished.front().front().value<hbf::planner::Result>();
        QVERIFY(result.solved());
        QCOMPARE(result.plan.size(), headless.plan.size());
        for (std::size_t i = 0; i < result.plan.size(); ++i)
            QCOMPARE(result.plan[i].name, headless.plan[i].name);
        auto* plan = window.findChild<QListWidget*>(QStringLiteral("planList"));
        QCOMPARE(plan->count(), int(headless.plan.size()));
        MainWindow::Prompts prompts;
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
    }

    // Orbits and clicks in the view for `ms`, timing the event loop with a 10 ms timer. Each input
    // event is its own turn of the event loop, as events from the window system are: a press, a
    // move, a release, then a click (press and release), 30 ms apart.
    Ticks exerciseView(hbf::gui::SceneView* view, int ms, const std::function<bool()>& keepGoing,
                       const char* phase) {
        QElapsedTimer tick;
        tick.start();
        std::vector<double> ticks;
        QTimer timer;
        timer.setInterval(10);
        connect(&timer, &QTimer::timeout, this, [&] {
            ticks.push_back(double(tick.nsecsElapsed()) / 1e6);
            tick.restart();
        });
        if (auto* app = hbf::gui::test::ProfilingApplication::instance()) app->startProfiling();
        timer.start();
        const QPoint c = view->rect().center();
        QElapsedTimer clock;
        clock.start();
        const quint64 framesBefore = view->framesRendered();
        view->resetFrameTimes();
        while (clock.elapsed() < ms && keepGoing()) {
            const bool oneTurn = qEnvironmentVariableIsSet("HBF_TICKS_ONE_TURN");
            QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, c);
            if (!oneTurn) QTest::qWait(5);
            QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(20, 0)),
                             view->mapToGlobal(QPointF(c + QPoint(20, 0))), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
            if (!oneTurn) QTest::qWait(5);
            QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, c + QPoint(20, 0));
            if (!oneTurn) QTest::qWait(5);
            QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, c);
            QTest::qWait(30);
        }
        timer.stop();
        logSlowest(phase);
        Ticks t = summarise(ticks);
        t.frames = view->framesRendered() - framesBefore;
        t.worstFrameMs = view->worstFrameMs();
        return t;
    }

    void windowStaysResponsiveWhileP6Plans() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p6_separate.json"));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        hbf::gui::SceneView* view = window.sceneView();
        // Orbiting and selecting, as before 3D dragging existed: a press on the selected object
        // would drag it (an edit per press); gui_drag covers that.
        view->setObjectDragEnabled(false);
        {
            // One edit of p6 (what a drag's release costs): rebuild of the view and the problem.
            const auto& o = window.document()->scene().objects.front();
            QElapsedTimer edit;
            edit.start();
            window.document()->setPose(
                hbf::gui::EntityId::object(o.id),
                o.pose.isometry().translation() + Eigen::Vector3d(0.001, 0, 0),
                hbf::gui::SceneDocument::rpyOf(o.pose.isometry()), false);
            qInfo("p6: one pose edit took %lld ms", static_cast<long long>(edit.elapsed()));
            window.document()->undoStack()->undo();
        }
        // Baseline: the same interaction with no run (the software GL of the test machine is slow).
        const Ticks idle = exerciseView(
            view, 1500, [] { return true; }, "idle");
        hbf::gui::PlannerPanel* panel = window.plannerPanel();
        chooseHeuristicZero(panel);
        panel->run();
        QVERIFY(panel->runner()->isActive());
        const Ticks run = exerciseView(
            view, 2000, [panel] { return panel->runner()->isActive(); }, "planning");
        qInfo(
            "p6: event-loop ticks, orbiting and selecting: idle worst %.1f ms, p99 %.1f ms, "
            "median %.1f ms (%llu frames, worst frame %.1f ms); while planning worst %.1f ms, "
            "p99 %.1f ms, median %.1f ms (%llu frames, worst frame %.1f ms, %lld expansions); "
            "worst batch gap %.1f ms",
            idle.worst, idle.p99, idle.median, static_cast<unsigned long long>(idle.frames),
            idle.worstFrameMs, run.worst, run.p99, run.median,
            static_cast<unsigned long long>(run.frames), run.worstFrameMs,
            static_cast<long long>(panel->runner()->statistics().expansions),
            panel->runner()->worstBatchGapMs());
        QVERIFY(run.frames > 0);
        // The goal is 50 ms. On the shared 2-core test machine the numbers depend
        // on the other processes' load, so the test only guards against freezes; the numbers
        // above are what docs/gui.md reports. A single tick of 1017 ms was seen with the whole
        // suite running beside it (ctest -j2, load 8), so the guard is on p99 (a freeze shows in
        // many ticks) with a looser bound on the single worst tick.
        QVERIFY2(run.p99 < 1000 * sanitizerSlowdown(), qPrintable(QString::number(run.p99)));
        QVERIFY2(run.worst < 3000 * sanitizerSlowdown(), qPrintable(QString::number(run.worst)));
        QElapsedTimer cancel;
        cancel.start();
        panel->cancel();
        QVERIFY(panel->runner()->waitForFinished(3000));
        qInfo("p6: cancel returned after %lld ms", static_cast<long long>(cancel.elapsed()));
    }

    // A dock's repaint must not go through OpenGL: with the 3D view a QOpenGLWidget, Qt composited
    // the whole window with GL on every repaint of any widget (the planner's statistics, 20 times
    // a second), 70 ms a time under load on the test machine; with the view in its own native GL
    // window a label's repaint is a plain raster flush of its rectangle.
    void repaintingADockDoesNotCompositeTheWindowWithOpenGL() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p6_separate.json"));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        QTest::qWait(300);
        auto* label = window.findChild<QLabel*>(QStringLiteral("plannerStatus"));
        QVERIFY(label);
        auto* app = hbf::gui::test::ProfilingApplication::instance();
        QVERIFY(app);
        const quint64 frames = window.sceneView()->framesRendered();
        app->startProfiling();
        for (int i = 0; i < 20; ++i) {
            label->setText(QString::number(i));
            QTest::qWait(50);
        }
        app->stopProfiling();
        double total = 0;
        for (const auto& d : app->slowest(1000)) total += d.ms;
        qInfo("20 repaints of a label: %.1f ms in deliveries over 2 ms", total);
        QCOMPARE(window.sceneView()->framesRendered(), frames);  // the 3D view did not redraw
        QVERIFY2(total / 20 < 25 * sanitizerSlowdown(), qPrintable(QString::number(total)));
    }

    void logKeepsMessages() {
        MainWindow window;
        window.log(hbf::gui::LogPanel::Level::Error, QStringLiteral("scene.json:3: bad field"));
        QCOMPARE(window.logPanel()->lineCount(), 1);
        QVERIFY(
            window.logPanel()->text().contains(QStringLiteral("error: scene.json:3: bad field")));
    }

    void orbitingChangesTheFrame() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* view = window.sceneView();
        QSignalSpy frames(view, &hbf::gui::SceneView::frameRendered);
        view->requestFrame();
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1, 10000);
        const QImage before = view->grabFramebuffer();
        const QPoint c = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, c);
        for (int i = 1; i <= 10; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(i * 15, 0)),
                             view->mapToGlobal(QPointF(c + QPoint(i * 15, 0))), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, c + QPoint(150, 0));
        const QImage after = view->grabFramebuffer();
        QVERIFY(before != after);
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    hbf::gui::test::ProfilingApplication app(argc, argv);
    MainWindowTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "MainWindowTest.moc"
