// The Benchmark dock and the charts `hbf bench --plot` writes (BenchmarkCharts.h). The dock runs
// its trials as `hbf bench` does (bench::BenchmarkRunner): child processes of the real hbf, or of
// the stand-ins in tests/cli that crash or write an invalid plan.
#include "BenchmarkCharts.h"
#include "BenchmarkPanel.h"
#include "MainWindow.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "ImageChecks.h"

#include <cstdlib>

using hbf::bench::Trial;
using hbf::bench::TrialStatus;

namespace {
Trial row(const char* heuristic, std::uint64_t seed, TrialStatus status, double time,
          std::int64_t visited) {
    Trial t = Trial::planned(0, "p", heuristic, "gbfs", seed);
    t.status = status;
    t.timeS = time;
    t.visited = visited;
    t.expanded = visited / 2;
    return t;
}
std::vector<Trial> someRows() {
    std::vector<Trial> rows;
    for (int i = 0; i < 4; ++i)
        rows.push_back(row("ff", std::uint64_t(i + 1), TrialStatus::Solved, 0.1 * (i + 1), 10 + i));
    for (int i = 0; i < 4; ++i)
        rows.push_back(row("zero", std::uint64_t(i + 1),
                           i < 1 ? TrialStatus::Solved : TrialStatus::Timeout, 2.0, 400));
    // A plan the validator refused is not a success, whatever the planner said.
    rows.push_back(row("zero", 5, TrialStatus::Invalid, 0.5, 999));
    return rows;
}
// The dock of a window with `scene` open, its trials run by `executable`.
hbf::gui::BenchmarkPanel* openDock(hbf::gui::MainWindow& window, const char* scene,
                                   const QString& executable) {
    window.show();
    QSignalSpy opened(&window, &hbf::gui::MainWindow::documentOpened);
    window.openFile(QString::fromLatin1(scene));
    if (!opened.wait(10000) && opened.isEmpty()) return nullptr;
    hbf::gui::BenchmarkPanel* bench = window.benchmarkPanel();
    bench->setExecutable(executable);
    return bench;
}
QBarSet* firstSet(QChart* chart) {
    auto* series = qobject_cast<QBarSeries*>(chart->series().value(0));
    return series ? series->barSets().value(0) : nullptr;
}
}  // namespace

class BenchmarkTest : public QObject {
    Q_OBJECT
  private slots:
    void chartsCountWhatTheRowsSay() {
        const auto rows = someRows();
        std::unique_ptr<QChart> success(hbf::gui::makeSuccessChart(rows));
        QBarSet* set = firstSet(success.get());
        QVERIFY(set);
        QCOMPARE(set->count(), 2);
        QCOMPARE(set->at(0), 100.0);  // ff: 4 of 4
        QCOMPARE(set->at(1), 20.0);   // zero: 1 of 5 (the invalid plan is a failure)
        std::unique_ptr<QChart> runtime(hbf::gui::makeRuntimeChart(rows));
        auto* series = qobject_cast<QBarSeries*>(runtime->series().value(0));
        QCOMPARE(series->count(), 2);  // one bar set per heuristic
        double ffTrials = 0;
        for (int b = 0; b < series->barSets()[0]->count(); ++b)
            ffTrials += series->barSets()[0]->at(b);
        QCOMPARE(ffTrials, 4.0);  // every solved ff trial in some bin
        QCOMPARE(series->barSets()[0]->count(), hbf::gui::kRuntimeBins);
        std::unique_ptr<QChart> visited(hbf::gui::makeVisitedChart(rows));
        auto* v = qobject_cast<QBarSeries*>(visited->series().value(0));
        QCOMPARE(v->barSets()[1]->at(0), 11.5);   // ff mean of 10..13
        QCOMPARE(v->barSets()[2]->at(1), 400.0);  // zero max (valid plans only)
    }

    void writesThreePngs() {
        QTemporaryDir dir;
        QString error;
        const QStringList files = hbf::gui::writeBenchmarkCharts(
            someRows(), dir.filePath(QStringLiteral("plots")), QSize(600, 400), &error);
        QCOMPARE(error, QString());
        QCOMPARE(files.size(), 3);
        for (const QString& f : files) {
            const QImage image(f);
            QCOMPARE(image.size(), QSize(600, 400));
            // Bars, axes, text: not a blank page.
            QVERIFY2(hbf::gui::test::colourStats(image, 5).first > 5, qPrintable(f));
        }
        // An empty benchmark still draws (empty charts), never crashes.
        QCOMPARE(hbf::gui::writeBenchmarkCharts({}, dir.filePath(QStringLiteral("empty"))).size(),
                 3);
        QVERIFY(hbf::gui::writeBenchmarkCharts(someRows(), QStringLiteral("/proc/no/such"),
                                               QSize(10, 10), &error)
                    .isEmpty());
        QVERIFY(!error.isEmpty());
    }

    void dockRunsTrialsAsChildProcessesAndReValidatesThem() {
        hbf::gui::MainWindow window;
        hbf::gui::BenchmarkPanel* bench = openDock(
            window, HBF_SOURCE_DIR "/scenes/examples/pick_place_gripper.json", HBF_EXECUTABLE);
        QVERIFY(bench);
        QVERIFY(bench->button(QStringLiteral("benchmarkRun"))->isEnabled());
        QSignalSpy done(bench, &hbf::gui::BenchmarkPanel::finished);
        QVERIFY(bench->start(3, {QStringLiteral("ff"), QStringLiteral("add")}, 10.0, 2));
        QVERIFY(!bench->start(3, {QStringLiteral("ff")}, 10.0));  // one benchmark at a time
        QVERIFY(bench->button(QStringLiteral("benchmarkCancel"))->isEnabled());
        QVERIFY(!bench->button(QStringLiteral("benchmarkRun"))->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
        const auto rows = bench->rows();
        QCOMPARE(rows.size(), std::size_t(6));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Trial& r = rows[i];
            // Solved means: the child solved it and the independent validator accepted its plan.
            QVERIFY2(r.success(), r.message.c_str());
            QCOMPARE(r.heuristic, std::string(i < 3 ? "ff" : "add"));  // table order
            QCOMPARE(r.seed, std::uint64_t(i % 3 + 1));
            QVERIFY(r.length > 0 && r.visited > 0);
            QVERIFY(r.timeS >= 0 && r.wallS >= r.timeS);  // the planner's time, inside the child's
        }
        QCOMPARE(bench->lastResult().summary.size(), std::size_t(2));
        QBarSet* set = firstSet(bench->chart(0));
        QVERIFY(set);
        QCOMPARE(set->at(0), 100.0);
        QVERIFY(bench->button(QStringLiteral("benchmarkRun"))->isEnabled());
        // Seeds 1..N give the same rows again (determinism), whatever the number of jobs.
        QVERIFY(bench->start(3, {QStringLiteral("ff"), QStringLiteral("add")}, 10.0, 1));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 2, 60000);
        const auto again = bench->rows();
        QCOMPARE(again.size(), rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            QCOMPARE(again[i].visited, rows[i].visited);
            QCOMPARE(again[i].length, rows[i].length);
        }
    }

    void cancelKillsTheTrialsUnderWay() {
        hbf::gui::MainWindow window;
        // The stand-in never answers: only a cancel ends these trials before their 60 s budget.
        hbf::gui::BenchmarkPanel* bench =
            openDock(window, HBF_SOURCE_DIR "/scenes/examples/pick_place_gripper.json",
                     QStringLiteral(HBF_CLI_TEST_DIR "/fake_plan_hang.sh"));
        QVERIFY(bench);
        QVERIFY(bench->start(500, {QStringLiteral("zero")}, 60.0, 2));
        QTest::qWait(300);
        QElapsedTimer clock;
        clock.start();
        bench->cancel();
        QVERIFY(bench->waitForFinished(5000));
        QVERIFY(clock.elapsed() < 3000);
        QVERIFY(bench->lastResult().cancelled);
        QVERIFY(bench->rows().empty());  // the cancelled trials are dropped
        QVERIFY(bench->button(QStringLiteral("benchmarkRun"))->isEnabled());
    }

    // (QVERIFY rather than QCOMPARE on a TrialStatus: QTest would find bench::toString by
    // argument-dependent lookup and free the static text it returns.)
    void anInvalidPlanOrACrashIsAFailedTrial() {
        hbf::gui::MainWindow window;
        qputenv("HBF_REAL", HBF_EXECUTABLE);
        // A blocksworld problem is benchmarked from its file, as it is on disk.
        hbf::gui::BenchmarkPanel* bench =
            openDock(window, HBF_SOURCE_DIR "/scenes/blocksworld/sussman.json",
                     QStringLiteral(HBF_CLI_TEST_DIR "/fake_plan_invalid.sh"));
        QVERIFY(bench);
        QSignalSpy done(bench, &hbf::gui::BenchmarkPanel::finished);
        QSignalSpy messages(bench, &hbf::gui::BenchmarkPanel::message);
        QVERIFY(bench->start(2, {QStringLiteral("ff")}, 20.0, 2));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 60000);
        QCOMPARE(bench->rows().size(), std::size_t(2));
        for (const Trial& r : bench->rows()) {
            QVERIFY2(r.status == TrialStatus::Invalid, hbf::bench::toString(r.status));
            QVERIFY2(r.message.find("step 1") != std::string::npos, r.message.c_str());
        }
        QCOMPARE(firstSet(bench->chart(0))->at(0), 0.0);
        bool reported = false;
        for (const QList<QVariant>& m : messages)
            reported = reported || m.front().toString().contains(QStringLiteral("INVALID PLAN"));
        QVERIFY(reported);
        const std::string kept = bench->lastResult().keptFolder;
        QVERIFY(!kept.empty());
        QDir(QString::fromStdString(kept)).removeRecursively();

        bench->setExecutable(QStringLiteral(HBF_CLI_TEST_DIR "/fake_plan_crash.sh"));
        QVERIFY(bench->start(2, {QStringLiteral("ff")}, 20.0, 1));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 2, 60000);
        QCOMPARE(bench->rows().size(), std::size_t(2));
        for (const Trial& r : bench->rows())
            QVERIFY2(r.status == TrialStatus::Crash, hbf::bench::toString(r.status));
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    BenchmarkTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "BenchmarkTest.moc"
