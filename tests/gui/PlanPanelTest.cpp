// The Plan dock: the plan's timeline (PlanAnimation), playing it in the 3D view, exporting it.
#include "MainWindow.h"
#include "PlanAnimation.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SceneView.h"
#include "SurfaceFormat.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/TabletopProblem.h"
#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "planio/ActionWords.h"
#include "planio/PlanExport.h"
#include "planio/PlanReader.h"
#include "planner/Planner.h"

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "ImageChecks.h"

using hbf::gui::MainWindow;
using hbf::gui::PlanAnimation;
using hbf::gui::test::frameDifference;
using hbf::manipulation::ManipulationActionKind;
using hbf::manipulation::ManipulationPayload;

namespace {
const QString kPushCabinet = QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json");

}  // namespace

class PlanPanelTest : public QObject {
    Q_OBJECT
    std::shared_ptr<const hbf::scene::Scene> scene_;
    hbf::planner::Result result_;

  private slots:
    void initTestCase() {
        scene_ = std::make_shared<const hbf::scene::Scene>(
            hbf::gui::SceneDocument::readFile(kPushCabinet));
        auto problem = hbf::manipulation::buildProblem(*scene_);
        hbf::planner::Control control;
        result_ = hbf::planner::Planner(hbf::planner::PlannerOptions{}).solve(*problem, control);
        QVERIFY(result_.solved());
    }

    // Replays `file`'s headless plan through PlanAnimation; says whether it pushed and carried.
    static void checkTimeline(const std::shared_ptr<const hbf::scene::Scene>& scene_,
                              const hbf::planner::Result& result_, bool& sawPush, bool& sawHeld) {
        std::vector<std::shared_ptr<const hbf::planner::ActionPayload>> payloads;
        std::vector<std::string> names;
        for (const auto& a : result_.plan) {
            payloads.push_back(a.payload);
            names.push_back(a.name);
        }
        const PlanAnimation anim(scene_, payloads, names);
        QCOMPARE(anim.actionCount(), int(result_.plan.size()));
        QVERIFY(anim.duration() > 0);
        // Starts where the scene starts.
        const auto first = anim.frameAt(0);
        QCOMPARE(first.action, 0);
        for (std::size_t i = 0; i < scene_->objects.size(); ++i)
            QVERIFY(first.objects[i].isApprox(scene_->objects[i].pose.isometry(), 1e-9));
        sawPush = sawHeld = false;
        for (int i = 0; i < anim.actionCount(); ++i) {
            const auto* p =
                dynamic_cast<const ManipulationPayload*>(payloads[std::size_t(i)].get());
            QVERIFY(p);
            QCOMPARE(anim.actionAt(anim.actionStart(i) + 1e-6), i);
            const double mid = anim.actionStart(i) + anim.actionDuration(i) / 2;
            const auto f = anim.frameAt(mid);
            const auto end = anim.frameAt(anim.actionStart(i) + anim.actionDuration(i) - 1e-6);
            // The robot ends the action at its path's last configuration.
            if (!p->path.empty()) QVERIFY((end.q - p->path.back()).norm() < 1e-3);
            if (p->kind == ManipulationActionKind::Push) {
                sawPush = true;
                const auto& pose = f.objects[std::size_t(p->object)];
                // The pushed object slides: between its poses before and after, at neither end.
                const double total =
                    (p->objectAfter.translation() - p->objectBefore.translation()).norm();
                QVERIFY(total > 1e-3);
                QVERIFY((pose.translation() - p->objectBefore.translation()).norm() > 1e-4);
                QVERIFY((pose.translation() - p->objectAfter.translation()).norm() > 1e-4);
                QVERIFY(end.objects[std::size_t(p->object)].translation().isApprox(
                    p->objectAfter.translation(), 1e-2));
            }
            if (p->kind == ManipulationActionKind::MoveHolding && p->held) {
                sawHeld = true;
                // The held object is at the hand: tool pose * grasp.
                QCOMPARE(f.held, p->held->object);
                const auto tool = anim.robot().toolPose(f.q, scene_->robot.base.isometry());
                QVERIFY(
                    f.objects[std::size_t(p->held->object)].isApprox(tool * p->held->grasp, 1e-9));
            }
            if (p->kind == ManipulationActionKind::Pick) {
                // Still on the table as the gripper closes, in the hand once it has.
                const auto early = anim.frameAt(anim.actionStart(i) + 1e-6);
                QCOMPARE(early.held, -1);
                QVERIFY(early.objects[std::size_t(p->object)].isApprox(p->objectBefore, 1e-9));
                QCOMPARE(end.held, p->object);
            }
            if (p->kind == ManipulationActionKind::Place) {
                QCOMPARE(end.held, -1);
                QVERIFY(end.objects[std::size_t(p->object)].isApprox(p->objectAfter, 1e-9));
            }
        }
        // After the end: clamped to the final world.
        QCOMPARE(anim.frameAt(anim.duration() + 5).time, anim.duration());
    }

    void timelineSlidesPushedObjects() {
        bool push = false, held = false;
        checkTimeline(scene_, result_, push, held);
        QVERIFY2(push, "push_cabinet's plan pushes B aside");
    }

    void timelineCarriesHeldObjects() {
        const auto scene =
            std::make_shared<const hbf::scene::Scene>(hbf::gui::SceneDocument::readFile(
                QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/pick_place_gripper.json")));
        auto problem = hbf::manipulation::buildProblem(*scene);
        hbf::planner::Control control;
        const auto result =
            hbf::planner::Planner(hbf::planner::PlannerOptions{}).solve(*problem, control);
        QVERIFY(result.solved());
        bool push = false, held = false;
        checkTimeline(scene, result, push, held);
        QVERIFY2(held, "pick_place_gripper's plan carries A");
    }

    void aNonTabletopPlanIsRefusedWithAReason() {
        std::vector<std::shared_ptr<const hbf::planner::ActionPayload>> payloads{nullptr};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, PlanAnimation(scene_, payloads, {"x"}));
    }

    void playsThePlanInTheViewAndExportsIt() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(kPushCabinet);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        hbf::gui::PlannerPanel* planner = window.plannerPanel();
        QSignalSpy finished(planner, &hbf::gui::PlannerPanel::finished);
        planner->run();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        hbf::gui::PlanPanel* panel = window.planPanel();
        QVERIFY(panel->animation());
        QCOMPARE(panel->list()->count(), int(result_.plan.size()));
        QVERIFY(panel->button(QStringLiteral("planPlay"))->isEnabled());
        QVERIFY(!panel->isShowing());

        // Scrubbing to three moments: the robot and the objects move, so the frames differ.
        auto* view = window.sceneView();
        const double total = panel->animation()->duration();
        panel->seek(0);
        QVERIFY(panel->isShowing());
        QVERIFY(view->hiddenEntityPrefixes().contains(QStringLiteral("robot")));
        const QImage start = view->grabFramebuffer();
        panel->seek(total / 2);
        const QImage middle = view->grabFramebuffer();
        panel->seek(total);
        const QImage end = view->grabFramebuffer();
        QVERIFY2(frameDifference(start, middle) > 0.001,
                 qPrintable(QString::number(frameDifference(start, middle))));
        QVERIFY2(frameDifference(middle, end) > 0.001,
                 qPrintable(QString::number(frameDifference(middle, end))));
        QVERIFY(frameDifference(start, end) > 0.001);
        // The list follows the timeline; a row click seeks to its action.
        QCOMPARE(panel->list()->currentRow(), panel->animation()->actionCount() - 1);
        panel->list()->setCurrentRow(1);
        QCOMPARE(panel->time(), panel->animation()->actionStart(1));
        // Step goes to the next action's start.
        panel->stepForward();
        QCOMPARE(panel->time(), panel->animation()->actionStart(2));

        // Play advances time at the chosen speed, and the view draws new frames.
        panel->seek(0);
        panel->setSpeed(4.0);
        QSignalSpy ticks(panel, &hbf::gui::PlanPanel::timeChanged);
        const quint64 frames = view->framesRendered();
        panel->play();
        QVERIFY(panel->isPlaying());
        QTRY_VERIFY_WITH_TIMEOUT(panel->time() > 0.5, 5000);
        QVERIFY(ticks.count() >= 2);
        QTRY_VERIFY(view->framesRendered() > frames + 1);
        panel->pause();
        QVERIFY(!panel->isPlaying());

        // An edit returns the view to the document.
        window.document()->addObject(hbf::geometry::ShapeKind::Box);
        QVERIFY(!panel->isShowing());
        QVERIFY(view->hiddenEntityPrefixes().isEmpty());

        // Export: the plan file reads back with the same actions; frames are numbered PNGs.
        QTemporaryDir dir;
        const QString json = dir.filePath(QStringLiteral("plan.json"));
        QCOMPARE(panel->exportJson(json), QString());
        const auto file = hbf::planio::loadPlan(json.toStdString());
        QCOMPARE(file.actions.size(), result_.plan.size());
        QCOMPARE(file.status, std::string("solved"));
        QVERIFY(!file.sceneHash.empty());  // the run planned the file's exact bytes
        QVERIFY(file.actions.front().motion.has_value());
        QVERIFY(
            !panel->exportJson(dir.filePath(QStringLiteral("no/such/folder/plan.json"))).isEmpty());

        QSignalSpy exported(panel, &hbf::gui::PlanPanel::framesExported);
        const QString frames_dir = dir.filePath(QStringLiteral("frames"));
        QString error;
        QVERIFY2(panel->exportFrames(frames_dir, 2.0, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(exported.count(), 1, 20000);
        QCOMPARE(exported.front().at(2).toString(), QString());
        const int count = exported.front().at(0).toInt();
        QCOMPARE(count, int(std::floor(total * 2.0)) + 1);
        const QStringList pngs =
            QDir(frames_dir).entryList({QStringLiteral("frame_*.png")}, QDir::Files, QDir::Name);
        QCOMPARE(pngs.size(), count);
        const QImage firstPng(QDir(frames_dir).filePath(pngs.front()));
        const QImage lastPng(QDir(frames_dir).filePath(pngs.back()));
        QVERIFY(!firstPng.isNull());
        QVERIFY(frameDifference(firstPng, lastPng) > 0.001);

        MainWindow::Prompts prompts;
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
    }

    void aPlanFileOpensInThePlanDock() {
        MainWindow window;
        window.show();
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(kPushCabinet);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        QString shown;
        MainWindow::Prompts prompts;
        prompts.error = [&shown](const QString&, const QString& text) { shown = text; };
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
        QVERIFY(window.openPlan(
            QStringLiteral(HBF_SOURCE_DIR "/tests/data/gui/push_cabinet.plan.json")));
        QCOMPARE(window.planPanel()->animation()->actionCount(), 4);
        QCOMPARE(window.planPanel()->list()->count(), 4);
        // The file's actions read as words too: two moves to a push, two pushes.
        QCOMPARE(window.planPanel()->words().size(), std::size_t(4));
        QVERIFY(window.planPanel()->list()->item(0)->text().startsWith(
            QStringLiteral("1. Move to push ")));
        QVERIFY(
            window.planPanel()->list()->item(3)->text().contains(QStringLiteral(" cm towards ")));
        window.planPanel()->seek(1.0);
        QVERIFY(window.planPanel()->isShowing());
        // A plan of another scene is refused with the reason; the dock keeps what it had.
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/pick_place_gripper.json"));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, 10000);
        QVERIFY(!window.openPlan(
            QStringLiteral(HBF_SOURCE_DIR "/tests/data/gui/push_cabinet.plan.json")));
        QVERIFY2(shown.contains(QStringLiteral("scene_hash")), qPrintable(shown));
    }

    // The words the panel lists for a run of `scene` (seed `seed`) are describePlan's of the
    // headless plan file; the tooltip and the details pane give the planner's name and values.
    static void checkWords(const QString& scenePath, std::uint64_t seed) {
        const auto scene =
            std::make_shared<const hbf::scene::Scene>(hbf::gui::SceneDocument::readFile(scenePath));
        const hbf::manipulation::TabletopProblem tp =
            hbf::manipulation::buildTabletopProblem(*scene);
        hbf::planner::PlannerOptions options;
        options.seed = seed;
        hbf::planner::Control control;
        const auto result = hbf::planner::Planner(options).solve(*tp.problem, control);
        QVERIFY(result.solved());
        const auto expected = hbf::planio::describePlan(
            hbf::planio::exportPlan(*tp.problem, result, options, {}, &tp.domain->world()),
            &tp.domain->world());
        hbf::gui::SceneView view;
        hbf::gui::PlanPanel panel(&view);
        hbf::gui::PlanSource source;
        source.options = options;
        panel.setResult(result, scene, source);
        QCOMPARE(panel.list()->count(), int(result.plan.size()));
        QCOMPARE(panel.words().size(), result.plan.size());
        for (int i = 0; i < panel.list()->count(); ++i) {
            const std::string& name = result.plan[std::size_t(i)].name;
            const auto& words = expected[std::size_t(i)];
            QCOMPARE(panel.list()->item(i)->text(),
                     QStringLiteral("%1. %2").arg(i + 1).arg(QString::fromStdString(words.text)));
            QVERIFY(words.text != name);
            QVERIFY(panel.list()->item(i)->toolTip().startsWith(QString::fromStdString(name)));
            QVERIFY(panel.list()->item(i)->toolTip().contains(QStringLiteral("starts at")));
            panel.list()->setCurrentRow(i);
            QCOMPARE(panel.details()->toPlainText(), QString::fromStdString(words.details));
        }
    }

    void listsEachActionInWords() {
        for (std::uint64_t seed : {1, 2, 3}) {
            checkWords(QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p1_push.json"), seed);
            checkWords(QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p4_stacking.json"), seed);
        }
        // A blocksworld run (no scene): words from the names, through the run's factory.
        const auto spec = hbf::blocksworld::BlocksWorldLoader::loadFile(
            HBF_SOURCE_DIR "/scenes/blocksworld/sussman.json");
        hbf::gui::PlanSource source;
        source.factory = [spec] { return hbf::blocksworld::BlocksWorldDomain(spec).makeProblem(); };
        auto problem = source.factory();
        hbf::planner::Control control;
        const auto result =
            hbf::planner::Planner(hbf::planner::PlannerOptions{}).solve(*problem, control);
        QVERIFY(result.solved());
        hbf::gui::SceneView view;
        hbf::gui::PlanPanel panel(&view);
        panel.setResult(result, nullptr, source);
        QCOMPARE(panel.words().size(), result.plan.size());
        QCOMPARE(panel.list()->item(0)->text(), QStringLiteral("1. Unstack c from a"));
        QVERIFY(panel.list()->item(0)->toolTip().startsWith(QStringLiteral("unstack(c, a)")));
    }

    void noPlanMeansNothingToPlay() {
        hbf::gui::SceneView view;
        hbf::gui::PlanPanel panel(&view);
        hbf::planner::Result failed;
        failed.status = hbf::planner::PlanStatus::Timeout;
        panel.setResult(failed, scene_, {});
        QVERIFY(!panel.animation());
        QVERIFY(
            panel.list()->item(0)->text().contains(QStringLiteral("timeout"), Qt::CaseInsensitive));
        QVERIFY(!panel.button(QStringLiteral("planPlay"))->isEnabled());
        QVERIFY(!panel.button(QStringLiteral("planExportJson"))->isEnabled());
        QString error;
        QVERIFY(!panel.exportFrames(QDir::tempPath(), 10, &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(!panel.exportJson(QDir::temp().filePath(QStringLiteral("x.json"))).isEmpty());
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    PlanPanelTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "PlanPanelTest.moc"
