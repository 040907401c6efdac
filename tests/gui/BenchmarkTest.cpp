// The Benchmark dock and the charts `hbf bench --plot` writes (BenchmarkCharts.h).
#include "BenchmarkCharts.h"
#include "BenchmarkPanel.h"
#include "MainWindow.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QImage>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "ImageChecks.h"

using hbf::gui::TrialRow;

namespace {
std::vector<TrialRow> someRows() {
    std::vector<TrialRow> rows;
    for (int i = 0; i < 4; ++i)
        rows.push_back({QStringLiteral("ff"), std::uint64_t(i + 1), true, 0.1 * (i + 1), 10 + i, 5,
                        QStringLiteral("solved")});
    for (int i = 0; i < 4; ++i)
        rows.push_back({QStringLiteral("zero"), std::uint64_t(i + 1), i < 1, 2.0, 400, 300,
                        i < 1 ? QStringLiteral("solved") : QStringLiteral("timeout")});
    return rows;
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
        QCOMPARE(set->at(1), 25.0);   // zero: 1 of 4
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
        QCOMPARE(v->barSets()[2]->at(1), 400.0);  // zero max (solved only)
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

    void dockRunsTrialsInTheBackground() {
        hbf::gui::MainWindow window;
        window.show();
        QSignalSpy opened(&window, &hbf::gui::MainWindow::documentOpened);
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/pick_place_gripper.json"));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        hbf::gui::BenchmarkPanel* bench = window.benchmarkPanel();
        QVERIFY(bench->button(QStringLiteral("benchmarkRun"))->isEnabled());
        QSignalSpy done(bench, &hbf::gui::BenchmarkPanel::finished);
        QVERIFY(bench->start(3, {QStringLiteral("ff"), QStringLiteral("add")}, 10.0));
        QVERIFY(!bench->start(3, {QStringLiteral("ff")}, 10.0));  // one benchmark at a time
        QVERIFY(bench->button(QStringLiteral("benchmarkCancel"))->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 30000);
        const auto rows = bench->rows();
        QCOMPARE(rows.size(), std::size_t(6));
        for (const TrialRow& r : rows) QVERIFY2(r.solved, qPrintable(r.status));
        QBarSet* set = firstSet(bench->chart(0));
        QVERIFY(set);
        QCOMPARE(set->at(0), 100.0);
        // Seeds 1..N give the same rows again (determinism).
        QVERIFY(bench->start(3, {QStringLiteral("ff"), QStringLiteral("add")}, 10.0));
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 2, 30000);
        const auto again = bench->rows();
        for (std::size_t i = 0; i < rows.size(); ++i) QCOMPARE(again[i].visited, rows[i].visited);
        // Cancel stops a long benchmark promptly.
        QVERIFY(bench->start(500, {QStringLiteral("zero")}, 10.0));
        bench->cancel();
        QVERIFY(bench->waitForFinished(5000));
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    BenchmarkTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "BenchmarkTest.moc"
