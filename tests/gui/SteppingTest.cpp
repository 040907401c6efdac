// Stepping through a run as a user does (Pause, F10, F11, Resume, Cancel, Step from idle) on the
// paper's p6 with H_0, and scrubbing the search history of a long run.
#include "ApproximatePlanModel.h"
#include "BackwardSearchModel.h"
#include "BackwardSearchPanel.h"
#include "ForwardSearchModel.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "PlannerRunner.h"
#include "SearchHistory.h"
#include "SurfaceFormat.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QListView>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTableView>
#include <QTreeView>
#include <QtTest>

#include <algorithm>
#include <vector>

using hbf::gui::MainWindow;
using hbf::gui::PlannerPanel;
using hbf::gui::PlannerRunner;
namespace planner = hbf::planner;

namespace {

const QString kP6 = QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p6_separate.json");

// p6 open in a shown window, with H_0 and a seed chosen.
struct P6Window {
    struct Parts {
        MainWindow& window;
        PlannerPanel* panel;
        PlannerRunner* runner;
    };
    explicit P6Window(int seed) {
        window.show();
        if (!QTest::qWaitForWindowExposed(&window)) return;
        window.activateWindow();
        QTest::qWaitForWindowActive(&window);  // shortcuts need the active window
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(kP6);
        if (!opened.wait(20000) && opened.count() == 0) return;
        PlannerPanel* panel = window.plannerPanel();
        auto* box = panel->findChild<QComboBox*>(QStringLiteral("plannerHeuristic"));
        box->setCurrentIndex(box->findData(int(planner::HeuristicKind::Zero)));
        panel->findChild<QSpinBox*>(QStringLiteral("plannerSeed"))->setValue(seed);
        ok = panel->hasProblem() && panel->options().heuristic == planner::HeuristicKind::Zero;
    }
    Parts parts() { return {window, window.plannerPanel(), window.plannerPanel()->runner()}; }

    MainWindow window;
    bool ok = false;
};

// The elapsed time the panel shows for the live search ("elapsed 1.234 s · ..."), in seconds; -1
// while the history shows a past expansion (its time is that moment's).
double shownElapsed(const PlannerPanel* panel) {
    const QString text = panel->statisticsText();
    if (text.startsWith(QLatin1Char('['))) return -1.0;
    const int at = text.indexOf(QStringLiteral("elapsed "));
    return at < 0 ? -1.0 : text.mid(at + 8).section(QLatin1Char(' '), 0, 0).toDouble();
}

// Watches the shown elapsed time on every statistics update: within a run it must never decrease.
struct ClockWatch {
    explicit ClockWatch(PlannerPanel* panel) {
        QObject::connect(panel->runner(), &PlannerRunner::started, panel, [this] { last = 0; });
        QObject::connect(panel->runner(), &PlannerRunner::statisticsChanged, panel, [this, panel] {
            const double t = shownElapsed(panel);
            if (t < 0) return;
            if (t < last) wentBack = QStringLiteral("%1 -> %2").arg(last).arg(t);
            last = std::max(last, t);
        });
    }
    double last = 0;
    QString wentBack;
};

// Presses a key on the window (its menu action when the window system gave the window no focus)
// and waits until the planner blocks again with the step's events delivered to the docks.
bool pressAndWait(MainWindow& window, Qt::Key key) {
    PlannerRunner* runner = window.plannerPanel()->runner();
    QSignalSpy blocked(runner, &PlannerRunner::plannerBlocked);
    if (QApplication::activeWindow() == &window) {
        QTest::keyClick(&window, key);
    } else {
        const char* name = key == Qt::Key_F10 ? "plannerStepAction" : "plannerStepSamplerAction";
        QAction* action = window.findChild<QAction*>(QLatin1String(name));
        if (!action || action->shortcut() != QKeySequence(key)) return false;
        action->trigger();
    }
    return blocked.wait(20000) || blocked.count() > 0;
}

// The test's data rows: one per seed; and the seed of the row running.
void addSeeds(std::initializer_list<int> seeds) {
    QTest::addColumn<int>("seed");
    for (int seed : seeds) QTest::addRow("seed %d", seed) << seed;
}
int seedOfThisRow() {
    QFETCH(int, seed);
    return seed;
}

QTableView* forwardTable(MainWindow& window) {
    return window.findChild<QTableView*>(QStringLiteral("forwardSearchTable"));
}

// Both trees hold the same rows, texts and styles (up to `budget` rows).
void compareTrees(const QAbstractItemModel& a, const QAbstractItemModel& b, const QModelIndex& pa,
                  const QModelIndex& pb, int& budget) {
    QCOMPARE(a.rowCount(pa), b.rowCount(pb));
    for (int r = 0; r < a.rowCount(pa) && budget > 0; ++r, --budget) {
        for (int c = 0; c < hbf::gui::BackwardSearchModel::ColumnCount; ++c)
            QCOMPARE(a.index(r, c, pa).data().toString(), b.index(r, c, pb).data().toString());
        compareTrees(a, b, a.index(r, 0, pa), b.index(r, 0, pb), budget);
        if (QTest::currentTestFailed()) return;
    }
}

// Runs p6 (H_0) in the window with an expansion budget and no time limit, to its end.
void runToTheEnd(MainWindow& window, int expansions) {
    PlannerPanel* panel = window.plannerPanel();
    panel->findChild<QSpinBox*>(QStringLiteral("plannerIterations"))->setValue(expansions);
    panel->findChild<QDoubleSpinBox*>(QStringLiteral("plannerTimeLimit"))->setValue(0);
    QSignalSpy finished(panel, &PlannerPanel::finished);
    panel->run();
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 800000);
}

// The history of one run against fresh models fed the same events (see the test below).
void checkHistoryOfOneRun(int seed) {
    P6Window p6(seed);
    QVERIFY(p6.ok);
    auto [window, panel, runner] = p6.parts();
    std::vector<planner::SearchEvent> stream;
    QObject::connect(panel->runner(), &PlannerRunner::eventsReady, panel,
                     [&stream](const std::vector<planner::SearchEvent>& batch) {
                         stream.insert(stream.end(), batch.begin(), batch.end());
                     });
    constexpr int kExpansions = 120;
    runToTheEnd(window, kExpansions);
    hbf::gui::SearchHistory* history = panel->history();
    QCOMPARE(history->expansionCount(), kExpansions);
    QSlider* slider = panel->historySlider();
    QVERIFY(slider->isEnabled());
    QCOMPARE(slider->value(), kExpansions);
    auto* backward = window.backwardSearchPanel()->model();
    auto* forward = forwardTable(window)->model();
    const int liveConstraints = backward->constraintCount();
    for (int k : {1, 2, 7, 60, 119, 3}) {
        slider->setValue(k);
        QVERIFY(!history->isLive());
        QCOMPARE(history->shownExpansion(), k);
        const std::vector<planner::SearchEvent> prefix(
            stream.begin(),
            stream.begin() + static_cast<std::ptrdiff_t>(history->eventsThrough(k)));
        hbf::gui::BackwardSearchModel freshBackward;
        freshBackward.addEvents(prefix);
        hbf::gui::ForwardSearchModel freshForward;
        freshForward.addEvents(prefix);
        hbf::gui::ApproximatePlanModel freshApproximate;
        freshApproximate.addEvents(prefix);
        QCOMPARE(backward->constraintCount(), freshBackward.constraintCount());
        QCOMPARE(backward->actionCount(), freshBackward.actionCount());
        QCOMPARE(backward->countsText(), freshBackward.countsText());
        QVERIFY(backward->constraintCount() <= liveConstraints);
        int budget = 20000;
        compareTrees(*backward, freshBackward, {}, {}, budget);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(forward->rowCount(), k);
        QCOMPARE(freshForward.rowCount(), k);
        for (int r = 0; r < k; ++r) {
            for (int c = 0; c < hbf::gui::ForwardSearchModel::ColumnCount; ++c)
                QCOMPARE(forward->index(r, c).data(), freshForward.index(r, c).data());
        }
        auto* approximate =
            window.findChild<QListView*>(QStringLiteral("approximatePlanList"))->model();
        QCOMPARE(static_cast<hbf::gui::ApproximatePlanModel*>(approximate)->caption(),
                 freshApproximate.caption());
        QCOMPARE(approximate->rowCount(), freshApproximate.rowCount());
        // The panel's statistics are those right after expansion k.
        QCOMPARE(history->statisticsAfter(k).expansions, std::int64_t(k));
        QVERIFY2(panel->statisticsText().contains(QStringLiteral("expansions %1 ").arg(k)),
                 qPrintable(panel->statisticsText()));
    }
    slider->setValue(kExpansions);  // the right end: live again
    QVERIFY(history->isLive());
    QCOMPARE(backward->constraintCount(), liveConstraints);
    QCOMPARE(forward->rowCount(), kExpansions);
}

}  // namespace

class SteppingTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QVERIFY(QFile::exists(kP6)); }

    // The user's sequence: Run, Pause, Step ×3, Step sampler ×3, Resume, Cancel.
    void pausedRunStepsExactlyAndTheClockNeverGoesBack_data() { addSeeds({1, 2, 3}); }
    void pausedRunStepsExactlyAndTheClockNeverGoesBack() {
        P6Window p6(seedOfThisRow());
        QVERIFY(p6.ok);
        auto [window, panel, runner] = p6.parts();
        ClockWatch clock(panel);
        QSignalSpy finished(panel, &PlannerPanel::finished);
        QTest::mouseClick(panel->button(QStringLiteral("plannerRun")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(runner->statistics().expansions >= 2, 30000);
        {
            QSignalSpy blocked(runner, &PlannerRunner::plannerBlocked);
            QTest::mouseClick(panel->button(QStringLiteral("plannerPause")), Qt::LeftButton);
            QVERIFY(blocked.wait(20000) || blocked.count() > 0);
        }
        QCOMPARE(runner->state(), PlannerRunner::RunState::Paused);
        // Paused: the clock stands still.
        const double pausedAt = shownElapsed(panel);
        QTest::qWait(300);
        QCOMPARE(shownElapsed(panel), pausedAt);

        QTableView* table = forwardTable(window);
        QVERIFY(table);
        for (int i = 0; i < 3; ++i) {
            const auto before = runner->statistics().expansions;
            const int rows = table->model()->rowCount();
            QVERIFY(pressAndWait(window, Qt::Key_F10));
            QCOMPARE(runner->statistics().expansions, before + 1);
            QCOMPARE(table->model()->rowCount(), rows + 1);
            QVERIFY(runner->isActive());
        }
        for (int i = 0; i < 3; ++i) {
            const auto before = runner->statistics().samplerCalls;
            QVERIFY(pressAndWait(window, Qt::Key_F11));
            QCOMPARE(runner->statistics().samplerCalls, before + 1);
            QVERIFY(runner->isActive());
            // The Planner dock and the Backward search dock count the same graph.
            const auto* graph = window.backwardSearchPanel()->model();
            QCOMPARE(runner->statistics().graphConstraints, std::int64_t(graph->constraintCount()));
            QCOMPARE(runner->statistics().graphActions, std::int64_t(graph->actionCount()));
        }
        const double steppedAt = shownElapsed(panel);
        QTest::qWait(200);
        QCOMPARE(shownElapsed(panel), steppedAt);  // still paused after the steps
        // Paused, the history scrubs back; a step returns to the live search and takes its step.
        QSlider* slider = panel->historySlider();
        QVERIFY(slider->isEnabled());
        const int recorded = panel->history()->expansionCount();
        QCOMPARE(recorded, table->model()->rowCount());
        slider->setValue(recorded - 2);
        QCOMPARE(table->model()->rowCount(), recorded - 2);
        QVERIFY(panel->statisticsText().startsWith(QStringLiteral("[history: after expansion")));
        QVERIFY(pressAndWait(window, Qt::Key_F10));
        QVERIFY(panel->history()->isLive());
        QCOMPARE(table->model()->rowCount(), recorded + 1);
        const auto expansions = runner->statistics().expansions;
        QTest::mouseClick(panel->button(QStringLiteral("plannerPause")), Qt::LeftButton);  // Resume
        QCOMPARE(runner->state(), PlannerRunner::RunState::Running);
        QTRY_VERIFY_WITH_TIMEOUT(runner->statistics().expansions > expansions, 20000);
        QTest::mouseClick(panel->button(QStringLiteral("plannerCancel")), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 5000);
        const auto result = finished.front().front().value<planner::Result>();
        QCOMPARE(result.status, planner::PlanStatus::Cancelled);
        QVERIFY2(clock.wentBack.isEmpty(), qPrintable(clock.wentBack));
        // "Cancelled after X s" is the clock the panel showed: never less than what it showed.
        QVERIFY2(
            result.stats.timeSeconds + 1e-3 >= clock.last,
            qPrintable(QStringLiteral("%1 < %2").arg(result.stats.timeSeconds).arg(clock.last)));
        QVERIFY(shownElapsed(panel) + 1e-3 >= clock.last);
        auto* status = panel->findChild<QLabel*>(QStringLiteral("plannerStatus"));
        QVERIFY2(status->text().startsWith(QStringLiteral("cancelled after ")),
                 qPrintable(status->text()));
    }

    // Step on an idle panel starts a paused run; Step sampler then makes one sampler call.
    void stepFromIdleStartsAPausedRun_data() { addSeeds({1, 4}); }
    void stepFromIdleStartsAPausedRun() {
        P6Window p6(seedOfThisRow());
        QVERIFY(p6.ok);
        auto [window, panel, runner] = p6.parts();
        ClockWatch clock(panel);
        QVERIFY(pressAndWait(window, Qt::Key_F10));
        QCOMPARE(runner->state(), PlannerRunner::RunState::Paused);
        QCOMPARE(runner->statistics().expansions, std::int64_t(1));
        QCOMPARE(forwardTable(window)->model()->rowCount(), 1);
        const auto calls = runner->statistics().samplerCalls;
        QVERIFY(pressAndWait(window, Qt::Key_F11));
        QCOMPARE(runner->statistics().samplerCalls, calls + 1);
        QVERIFY(pressAndWait(window, Qt::Key_F10));
        QCOMPARE(runner->statistics().expansions, std::int64_t(2));
        QCOMPARE(forwardTable(window)->model()->rowCount(), 2);
        // Step sampler from idle too: a new run after this one.
        QSignalSpy finished(panel, &PlannerPanel::finished);
        panel->cancel();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 5000);
        QVERIFY(pressAndWait(window, Qt::Key_F11));
        QCOMPARE(runner->state(), PlannerRunner::RunState::Paused);
        QCOMPARE(runner->statistics().samplerCalls, std::int64_t(1));
        QCOMPARE(runner->statistics().expansions, std::int64_t(0));
        panel->cancel();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 5000);
        QVERIFY2(clock.wentBack.isEmpty(), qPrintable(clock.wentBack));
    }

    // After a run, the history shows the search as a fresh set of models fed the events up to
    // that expansion shows it.
    void historyShowsTheSearchAsItWas() {
        for (int seed : {1, 2}) {
            checkHistoryOfOneRun(seed);
            if (QTest::currentTestFailed()) return;
        }
    }
    // Scrubbing a long run stays interactive: each move of the slider, drawn, well under 100 ms.
    // A run of minutes on a loaded machine: it runs only when named on the command line (ctest's
    // gui_stepping_scrub does), so that gui_stepping stays short.
    void scrubbingAP6RunOf5000ExpansionsStaysInteractive() {
        if (!QCoreApplication::arguments().contains(
                QString::fromLatin1(QTest::currentTestFunction())))
            QSKIP("a long run: ctest runs it as gui_stepping_scrub");
        P6Window p6(1);
        QVERIFY(p6.ok);
        auto [window, panel, runner] = p6.parts();
        window.resize(1280, 800);
        constexpr int kExpansions = 5000;
        QElapsedTimer runClock;
        runClock.start();
        runToTheEnd(window, kExpansions);
        hbf::gui::SearchHistory* history = panel->history();
        qInfo("p6 H_0 run of %d expansions: %.1f s in the window; history %.1f MB%s",
              history->expansionCount(), runClock.elapsed() / 1000.0, history->bytes() / 1e6,
              history->isTruncated() ? " (truncated)" : "");
        QCOMPARE(history->expansionCount(), kExpansions);
        QSlider* slider = panel->historySlider();
        QVERIFY(slider->isEnabled());
        QTreeView* tree = window.backwardSearchPanel()->graphView();
        QTableView* table = forwardTable(window);
        auto* list = window.findChild<QListView*>(QStringLiteral("approximatePlanList"));
        std::vector<int> positions;
        for (int k = kExpansions - 1; k > kExpansions - 21; --k)
            positions.push_back(k);                                     // single steps
        for (int k = 4500; k >= 500; k -= 500) positions.push_back(k);  // jumps
        for (int k = 1; k <= 20; ++k) positions.push_back(k);
        for (int k = 2500; k <= 2520; ++k) positions.push_back(k);
        positions.push_back(kExpansions);  // live again
        std::vector<double> ms;
        for (int k : positions) {
            QElapsedTimer t;
            t.start();
            slider->setValue(k);
            QCoreApplication::processEvents();
            tree->viewport()->repaint();
            table->viewport()->repaint();
            list->viewport()->repaint();
            ms.push_back(double(t.nsecsElapsed()) / 1e6);
            QCOMPARE(table->model()->rowCount(), k);
        }
        QVERIFY(history->isLive());
        std::vector<double> sorted = ms;
        std::sort(sorted.begin(), sorted.end());
        const double median = sorted[sorted.size() / 2];
        const double p95 = sorted[sorted.size() * 95 / 100];
        const double worst = sorted.back();
        qInfo(
            "history scrub, %zu moves drawn: median %.1f ms, 95th percentile %.1f ms, worst %.1f "
            "ms "
            "(graph: %d constraints, %d actions, %d rows)",
            ms.size(), median, p95, worst, window.backwardSearchPanel()->model()->constraintCount(),
            window.backwardSearchPanel()->model()->actionCount(),
            window.backwardSearchPanel()->model()->occurrenceCount());
        std::vector<std::size_t> slowest(ms.size());
        for (std::size_t i = 0; i < ms.size(); ++i) slowest[i] = i;
        std::sort(slowest.begin(), slowest.end(),
                  [&](std::size_t x, std::size_t y) { return ms[x] > ms[y]; });
        for (std::size_t i = 0; i < 3 && i < slowest.size(); ++i)
            qInfo("slow move %zu: to expansion %d, %.1f ms", i + 1, positions[slowest[i]],
                  ms[slowest[i]]);
        // 100 ms is the goal; the bounds leave room for a loaded 2-core test machine.
        QVERIFY2(median < 100, qPrintable(QString::number(median)));
        QVERIFY2(worst < 500, qPrintable(QString::number(worst)));
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    SteppingTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "SteppingTest.moc"
