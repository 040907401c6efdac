// Issue 6, "works on every scene in scenes/": each bundled tabletop scene (scenes/examples/,
// scenes/paper/) opens in the window and draws a frame that is not blank; the small ones are then
// planned from the window (the Planner dock's Run, its default settings) to a solution and their
// plan is played in the 3D view, whose frames change as it plays. One data row per scene; ctest
// runs each row as its own test (gui_every_scene_<name>) so each stays well under 10 s.
#include "MainWindow.h"
#include "PlanAnimation.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QListWidget>
#include <QSet>
#include <QSignalSpy>
#include <QtTest>

#include "ImageChecks.h"

using hbf::gui::MainWindow;
using hbf::gui::test::colourStats;
using hbf::gui::test::frameDifference;

class EverySceneTest : public QObject {
    Q_OBJECT
  private slots:
    void opensDrawsPlansAndPlays_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<bool>("plan");
        const QDir root(QStringLiteral(HBF_SOURCE_DIR "/scenes"));
        // Planned from the window: the scenes the planner solves in well under a second.
        const QStringList small = {QStringLiteral("push_cabinet"),
                                   QStringLiteral("pick_place_gripper"),
                                   QStringLiteral("pick_place_panda"), QStringLiteral("p1_push"),
                                   QStringLiteral("p2_distractors")};
        for (const QString& folder : {QStringLiteral("examples"), QStringLiteral("paper")}) {
            const QDir dir(root.filePath(folder));
            for (const QString& name : dir.entryList({QStringLiteral("*.json")}, QDir::Files)) {
                const QString base = QFileInfo(name).completeBaseName();
                QTest::newRow(qPrintable(base)) << dir.filePath(name) << small.contains(base);
            }
        }
    }

    void opensDrawsPlansAndPlays() {
        QFETCH(QString, file);
        QFETCH(bool, plan);
        MainWindow window;
        QString error;
        MainWindow::Prompts prompts;
        prompts.error = [&error](const QString&, const QString& text) { error = text; };
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        QSignalSpy failed(&window, &MainWindow::openFailed);
        window.openFile(file);
        QTRY_VERIFY_WITH_TIMEOUT(opened.count() + failed.count() == 1, 10000);
        QVERIFY2(failed.isEmpty(), qPrintable(error));

        auto* view = window.sceneView();
        const QImage scene = view->grabFramebuffer();
        QVERIFY(!scene.isNull());
        const auto [colours, covered] = colourStats(scene, 5);
        // Background, grid, table, objects, robot: many colours, and a good part of the view.
        QVERIFY2(colours > 20, qPrintable(QString::number(colours)));
        QVERIFY2(covered > 0.1, qPrintable(QString::number(covered)));
        if (!plan) return;

        hbf::gui::PlannerPanel* planner = window.plannerPanel();
        QVERIFY(planner->hasProblem());
        QSignalSpy finished(planner, &hbf::gui::PlannerPanel::finished);
        planner->run();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 8000);
        const auto result = finished.front().front().value<hbf::planner::Result>();
        QVERIFY2(result.solved(), qPrintable(QString::fromStdString(result.message)));
        hbf::gui::PlanPanel* panel = window.planPanel();
        QVERIFY(panel->animation());
        QCOMPARE(panel->list()->count(), int(result.plan.size()));

        // Play: the timeline moves and so does what the view draws.
        const double total = panel->animation()->duration();
        QVERIFY(total > 0);
        panel->seek(0);
        const QImage start = view->grabFramebuffer();
        panel->setSpeed(4.0);
        panel->play();
        QVERIFY(panel->isPlaying());
        QTRY_VERIFY_WITH_TIMEOUT(panel->time() > std::min(0.5, total / 2), 5000);
        panel->pause();
        const QImage playing = view->grabFramebuffer();
        QVERIFY2(frameDifference(start, playing) > 0.0005,
                 qPrintable(QString::number(frameDifference(start, playing))));
        panel->seek(total);
        QVERIFY(frameDifference(start, view->grabFramebuffer()) > 0.0005);
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    EverySceneTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "EverySceneTest.moc"
