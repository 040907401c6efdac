#include "ApproximatePlanModel.h"
#include "BackwardSearchPanel.h"
#include "ForwardSearchModel.h"
#include "PlannerPanel.h"
#include "PlannerRunner.h"
#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "planner/Planner.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

using hbf::gui::PlannerRunner;
namespace planner = hbf::planner;
namespace blocksworld = hbf::blocksworld;

namespace {

QString problemPath(const char* name) {
    return QDir(QStringLiteral(HBF_SOURCE_DIR)).filePath(QStringLiteral("scenes/blocksworld/") + QLatin1String(name));
}

PlannerRunner::ProblemFactory factoryFor(const blocksworld::BlocksWorldSpec& spec) {
    return [spec] { return blocksworld::BlocksWorldDomain(spec).makeProblem(); };
}

std::vector<std::string> names(const std::vector<planner::Action>& plan) {
    std::vector<std::string> out;
    for (const auto& a : plan) out.push_back(a.name);
    return out;
}

}  // namespace

class PlannerRunnerTest : public QObject {
    Q_OBJECT
private slots:
    void runsInTheBackgroundAndMatchesTheHeadlessPlan() {
        const auto spec = blocksworld::BlocksWorldLoader::loadFile(problemPath("sussman.json").toStdString());
        planner::PlannerOptions options;
        options.seed = 7;
        // Headless, on this thread.
        auto problem = blocksworld::BlocksWorldDomain(spec).makeProblem();
        planner::Control control;
        const planner::Result headless = planner::Planner(options).solve(*problem, control);
        QVERIFY(headless.solved());

        PlannerRunner runner;
        hbf::gui::ForwardSearchModel forward;
        QAbstractItemModelTester forwardTester(&forward, QAbstractItemModelTester::FailureReportingMode::QtTest);
        hbf::gui::ApproximatePlanModel approximate;
        QAbstractItemModelTester approximateTester(&approximate, QAbstractItemModelTester::FailureReportingMode::QtTest);
        connect(&runner, &PlannerRunner::started, &forward, &hbf::gui::ForwardSearchModel::clear);
        connect(&runner, &PlannerRunner::eventsReady, &forward, &hbf::gui::ForwardSearchModel::addEvents);
        connect(&runner, &PlannerRunner::eventsReady, &approximate, &hbf::gui::ApproximatePlanModel::addEvents);
        QSignalSpy batches(&runner, &PlannerRunner::eventsReady);
        QSignalSpy finished(&runner, &PlannerRunner::finished);
        QVERIFY(runner.start(factoryFor(spec), options, 30, -1));
        QVERIFY(runner.isActive());
        QVERIFY(!runner.start(factoryFor(spec), options, 30, -1));  // one run at a time
        QVERIFY(runner.waitForFinished(20000));
        QCOMPARE(finished.count(), 1);
        const auto result = finished.front().front().value<planner::Result>();
        QVERIFY(result.solved());
        QCOMPARE(names(result.plan), names(headless.plan));
        QVERIFY(batches.count() >= 1);
        QVERIFY(runner.eventCount() > 0);
        QCOMPARE(runner.statistics().expansions, headless.stats.expansions);
        QCOMPARE(runner.state(), PlannerRunner::RunState::Finished);
        // One row per expansion, in order; the first is the initial state.
        QCOMPARE(forward.rowCount(), int(headless.stats.expansions));
        QCOMPARE(forward.index(0, hbf::gui::ForwardSearchModel::CreatingAction).data().toString(),
                 QStringLiteral("(initial state)"));
        QVERIFY(!approximate.caption().isEmpty());
    }

    void pausedRunStepsOneExpansionAtATimeAndCancels() {
        const auto spec = blocksworld::restackSpec(10, 5);
        PlannerRunner runner;
        int expanded = 0;
        connect(&runner, &PlannerRunner::eventsReady, this, [&](const std::vector<planner::SearchEvent>& events) {
            for (const auto& e : events) expanded += std::holds_alternative<planner::StateExpanded>(e);
        });
        QVERIFY(runner.start(factoryFor(spec), {}, -1, -1, PlannerRunner::Start::Paused));
        QCOMPARE(runner.state(), PlannerRunner::RunState::Paused);
        QTest::qWait(150);
        QCOMPARE(expanded, 0);
        runner.stepExpansion();
        QTRY_COMPARE_WITH_TIMEOUT(expanded, 1, 5000);
        QTest::qWait(150);
        QCOMPARE(expanded, 1);  // still paused after the step
        runner.stepExpansion();
        QTRY_COMPARE_WITH_TIMEOUT(expanded, 2, 5000);
        QSignalSpy finished(&runner, &PlannerRunner::finished);
        QElapsedTimer clock;
        clock.start();
        runner.cancel();
        QVERIFY(runner.waitForFinished(2000));
        QVERIFY2(clock.elapsed() < 500, qPrintable(QString::number(clock.elapsed())));
        QCOMPARE(finished.front().front().value<planner::Result>().status, planner::PlanStatus::Cancelled);
    }

    void guiStaysResponsiveDuringALongRun() {
        const auto spec = blocksworld::restackSpec(40, 20);
        PlannerRunner runner;
        QVERIFY(runner.start(factoryFor(spec), {}, 3.0, -1));
        // Measure the event loop: a 10 ms timer's worst late tick while the planner works.
        QElapsedTimer clock;
        clock.start();
        QElapsedTimer tick;
        tick.start();
        double worstTickMs = 0;
        QTimer timer;
        timer.setInterval(10);
        connect(&timer, &QTimer::timeout, this, [&] {
            worstTickMs = std::max(worstTickMs, double(tick.nsecsElapsed()) / 1e6);
            tick.restart();
        });
        timer.start();
        while (runner.isActive() && clock.elapsed() < 1500) QTest::qWait(20);
        timer.stop();
        qInfo("worst event-loop tick during a run: %.1f ms (10 ms timer); worst batch gap %.1f ms",
              worstTickMs, runner.worstBatchGapMs());
        // 50 ms is the goal; the bound leaves room for a loaded 2-core test machine.
        QVERIFY2(worstTickMs < 100, qPrintable(QString::number(worstTickMs)));
        runner.cancel();
        QVERIFY(runner.waitForFinished(2000));
    }

    // A solved run leaves "why it failed" (picked for an earlier run) for the graph.
    void solvedRunShowsTheGraphNotWhyItFailed() {
        const auto spec = blocksworld::BlocksWorldLoader::loadFile(problemPath("sussman.json").toStdString());
        PlannerRunner runner;
        hbf::gui::BackwardSearchPanel backward;
        backward.attach(&runner);
        backward.setMode(hbf::gui::BackwardSearchPanel::Mode::WhyFailed);
        QSignalSpy finished(&runner, &PlannerRunner::finished);
        QVERIFY(runner.start(factoryFor(spec), {}, 30, -1));
        QVERIFY(runner.waitForFinished(20000));
        QVERIFY(finished.front().front().value<planner::Result>().solved());
        QCOMPARE(backward.mode(), hbf::gui::BackwardSearchPanel::Mode::Graph);
    }

    void panelRunsAndReportsStatistics() {
        hbf::gui::PlannerPanel panel;
        QVERIFY(!panel.button(QStringLiteral("plannerRun"))->isEnabled());
        const auto spec = blocksworld::BlocksWorldLoader::loadFile(problemPath("sussman.json").toStdString());
        panel.setProblem(QStringLiteral("sussman"), factoryFor(spec));
        QVERIFY(panel.button(QStringLiteral("plannerRun"))->isEnabled());
        QSignalSpy finished(&panel, &hbf::gui::PlannerPanel::finished);
        QTest::mouseClick(panel.button(QStringLiteral("plannerRun")), Qt::LeftButton);
        QVERIFY(!panel.button(QStringLiteral("plannerRun"))->isEnabled());
        QVERIFY(panel.button(QStringLiteral("plannerCancel"))->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QVERIFY(finished.front().front().value<planner::Result>().solved());
        QVERIFY(panel.button(QStringLiteral("plannerRun"))->isEnabled());
        QVERIFY2(!panel.statisticsText().contains(QStringLiteral("expansions 0 ")), qPrintable(panel.statisticsText()));
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    PlannerRunnerTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "PlannerRunnerTest.moc"
