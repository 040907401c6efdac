// The Backward search dock with a graph of more than 10,000 nodes (issue 6: "stays responsive with
// 10,000 nodes and more"). A synthetic relaxed connectivity graph — goal constraints, sampled
// achievers, their preconditions, shared constraints, a few constraints with hundreds of achievers,
// and a reachability update per batch — is delivered in planner-sized batches through the runner's
// eventsReady signal, the same path the planner's events take to the panel's model, its filter
// proxy and its tree view. Checked with QAbstractItemModelTester; timed per batch and per filter.
#include "BackwardSearchPanel.h"
#include "EventProfiler.h"
#include "PlannerRunner.h"
#include "SurfaceFormat.h"

#include <QAbstractItemModelTester>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTreeView>
#include <QtTest>

#include <algorithm>
#include <memory>
#include <vector>

namespace planner = hbf::planner;
using hbf::gui::BackwardSearchModel;
using hbf::gui::BackwardSearchPanel;
using hbf::gui::PlannerRunner;

namespace {

struct Graph {
    std::vector<std::vector<planner::SearchEvent>> batches;
    int constraints = 0;
    int actions = 0;
    int bigConstraints = 0;  // constraints given kBigFanout achievers
};

constexpr int kBigFanout = 300;

// Grows a graph breadth-first from three goals until it has `nodes` nodes, in batches of about
// `perBatch` events, each batch ending with a reachability event (as the planner's graph grows
// for one forward state, then is styled for it). Deterministic (a fixed linear congruential
// sequence), so every run feeds the same events.
Graph makeGraph(int nodes, int perBatch) {
    Graph g;
    std::uint64_t seed = 12345;
    auto next = [&seed](int n) {
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        return int((seed >> 33) % std::uint64_t(n));
    };
    std::vector<planner::SearchEvent> batch;
    std::vector<int> frontier;
    auto addConstraint = [&](bool goal) {
        const int id = g.constraints++;
        planner::ConstraintNodeAdded c;
        c.id = id;
        c.goal = goal;
        c.text = "InRegion(obj" + std::to_string(id % 97) + ", region" + std::to_string(id % 13) +
                 ") #" + std::to_string(id);
        batch.emplace_back(std::move(c));
        frontier.push_back(id);
        return id;
    };
    int batchNo = 0;
    auto endBatch = [&] {
        planner::GraphReachability r;
        r.state = batchNo;
        // What is reachable moves from batch to batch, as it does from state to state.
        for (int c = 0; c < g.constraints; ++c) {
            if ((c + batchNo) % 3 != 0) r.reached.push_back(c);
            if ((c + batchNo) % 7 == 0) r.satisfied.push_back(c);
        }
        for (int a = 0; a < g.actions; ++a)
            if ((a + batchNo) % 4 != 0) r.reachedActions.push_back(a);
        batch.emplace_back(std::move(r));
        g.batches.push_back(std::move(batch));
        batch.clear();
        ++batchNo;
    };
    for (int i = 0; i < 3; ++i) addConstraint(true);
    std::size_t head = 0;
    while (g.constraints + g.actions < nodes && head < frontier.size()) {
        const int constraint = frontier[head++];
        const bool big = constraint % 150 == 7;
        g.bigConstraints += big;
        const int achievers = big ? kBigFanout : 1 + next(4);
        for (int k = 0; k < achievers && g.constraints + g.actions < nodes; ++k) {
            planner::ActionNodeAdded a;
            a.id = g.actions++;
            a.name = "pick(obj" + std::to_string(constraint % 97) + ", g" + std::to_string(k) +
                     ") #" + std::to_string(a.id);
            const int pre = 1 + next(3);
            for (int p = 0; p < pre; ++p) {
                // Half the preconditions are shared with earlier actions, as in the planner.
                a.preconditions.push_back(next(2) == 0 && g.constraints > 10
                                              ? next(g.constraints)
                                              : addConstraint(false));
            }
            a.effects.push_back("pose(obj" + std::to_string(constraint % 97) + ") = p" +
                                std::to_string(a.id));
            batch.emplace_back(std::move(a));
            batch.emplace_back(planner::AchieverEdgeAdded{g.actions - 1, constraint});
            if (int(batch.size()) >= perBatch) endBatch();
        }
    }
    endBatch();
    return g;
}

int totalRows(const QAbstractItemModel& m, const QModelIndex& parent = {}) {
    int n = 0;
    for (int r = 0; r < m.rowCount(parent); ++r) n += 1 + totalRows(m, m.index(r, 0, parent));
    return n;
}

struct Timing {
    double worst = 0, median = 0, total = 0;
};

Timing summarise(std::vector<double> ms) {
    Timing t;
    if (ms.empty()) return t;
    std::sort(ms.begin(), ms.end());
    t.worst = ms.back();
    t.median = ms[ms.size() / 2];
    for (double m : ms) t.total += m;
    return t;
}

}  // namespace

class BackwardSearchScaleTest : public QObject {
    Q_OBJECT
  private slots:
    // Model and proxy are consistent through 12,000 nodes arriving batch by batch, with
    // reachability restyling every batch; large subtrees arrive collapsed; the filter finds.
    void twelveThousandNodesThroughTheRunnersEvents() {
        const Graph graph = makeGraph(12000, 600);
        QVERIFY(graph.constraints + graph.actions >= 12000);
        PlannerRunner runner;
        BackwardSearchPanel panel;
        panel.attach(&runner);
        panel.resize(500, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        // QAbstractItemModelTester re-checks the whole tree on every insert signal (quadratic in
        // the rows), so it watches a smaller graph of the same shape arrive batch by batch (every
        // batch's inserts and restyling); then the 12,000-node graph arrives unwatched, and the
        // testers check the whole of it once and watch the filter and the reset that follow.
        using Tester = QAbstractItemModelTester;
        const auto mode = Tester::FailureReportingMode::QtTest;
        {
            Tester modelTester(panel.model(), mode);
            Tester proxyTester(panel.proxy(), mode);
            for (const auto& batch : makeGraph(300, 50).batches) {
                emit runner.eventsReady(batch);
                QCoreApplication::processEvents();
            }
            QVERIFY(panel.model()->occurrenceCount() >= 300);
            emit runner.started();  // a new run: the model resets
            QCOMPARE(panel.model()->occurrenceCount(), 0);
        }
        for (const auto& batch : graph.batches) {
            emit runner.eventsReady(batch);
            QCoreApplication::processEvents();
        }
        auto modelTester = std::make_unique<Tester>(panel.model(), mode);
        auto proxyTester = std::make_unique<Tester>(panel.proxy(), mode);
        const BackwardSearchModel& model = *panel.model();
        QCOMPARE(model.constraintCount(), graph.constraints);
        QCOMPARE(model.actionCount(), graph.actions);
        QCOMPARE(model.rowCount(), 3);  // the goals
        QCOMPARE(model.reachabilityState(), planner::StateId(graph.batches.size() - 1));
        QVERIFY(model.occurrenceCount() >= graph.constraints + graph.actions);
        QCOMPARE(totalRows(model), model.occurrenceCount());
        // The small nodes near the top arrive open, a constraint with hundreds of achievers
        // arrives collapsed with its count showing.
        QTreeView* view = panel.graphView();
        int openSmall = 0;
        for (int g = 0; g < panel.proxy()->rowCount(); ++g) {
            const QModelIndex goal = panel.proxy()->index(g, 0);
            if (panel.proxy()->rowCount(goal) <= BackwardSearchPanel::kAutoExpandChildren &&
                view->isExpanded(goal))
                ++openSmall;
        }
        QVERIFY(openSmall > 0);
        int bigSeen = 0;
        for (int c = 7; c < graph.constraints; c += 150) {
            const QModelIndex source = model.indexOfConstraint(c);
            if (!source.isValid() || model.rowCount(source) < kBigFanout) continue;
            ++bigSeen;
            QVERIFY(!view->isExpanded(panel.proxy()->mapFromSource(source)));
        }
        QVERIFY(bigSeen > 0);
        // The filter keeps the matches and their ancestors only.
        panel.filterEdit()->setText(QStringLiteral("#5000"));
        QTRY_VERIFY_WITH_TIMEOUT(
            panel.proxy()->rowCount() < model.rowCount() || totalRows(*panel.proxy()) < 200, 5000);
        QVERIFY(totalRows(*panel.proxy()) < 200);
        QVERIFY(totalRows(*panel.proxy()) > 0);
        panel.filterEdit()->clear();
        QTRY_COMPARE_WITH_TIMEOUT(panel.proxy()->rowCount(), 3, 5000);
        // A new run clears it all.
        emit runner.started();
        QCOMPARE(model.occurrenceCount(), 0);
    }

    // The GUI thread's time per batch (model update, proxy, tree view layout and repaint) and per
    // filter, with 12,000 nodes; the numbers go to docs/gui.md. The bounds only catch freezes: the
    // machine the tests run on is shared and its load moves every number.
    void timesEachBatchAndTheFilter() {
        const Graph graph = makeGraph(12000, 600);
        PlannerRunner runner;
        BackwardSearchPanel panel;
        panel.attach(&runner);
        panel.resize(500, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        std::vector<double> perBatch;
        for (const auto& batch : graph.batches) {
            QElapsedTimer clock;
            clock.start();
            emit runner.eventsReady(batch);
            QCoreApplication::processEvents();  // the view's layout and repaint
            perBatch.push_back(double(clock.nsecsElapsed()) / 1e6);
        }
        const Timing batches = summarise(perBatch);
        auto* app = hbf::gui::test::ProfilingApplication::instance();
        QVERIFY(app);
        auto filterOnce = [&](const QString& text) {
            app->startProfiling();
            panel.filterEdit()->setText(text);
            QTest::qWait(400);  // the filter waits 200 ms for the typing to stop
            app->stopProfiling();
            const auto slowest = app->slowest(1);
            return slowest.empty() ? 0.0 : slowest.front().ms;
        };
        const double filterMs = filterOnce(QStringLiteral("obj42,"));
        const int matched = totalRows(*panel.proxy());
        const double clearMs = filterOnce(QString());
        qInfo(
            "backward search, %d constraints + %d actions (%d rows) in %zu batches: per batch "
            "worst %.1f ms, median %.1f ms, all %.0f ms; filter 'obj42,' %.1f ms (%d rows "
            "shown), clearing it %.1f ms",
            graph.constraints, graph.actions, panel.model()->occurrenceCount(),
            graph.batches.size(), batches.worst, batches.median, batches.total, filterMs, matched,
            clearMs);
        QVERIFY(matched > 0);
        QVERIFY2(batches.worst < 1000, qPrintable(QString::number(batches.worst)));
        QVERIFY2(filterMs < 2000, qPrintable(QString::number(filterMs)));
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    hbf::gui::test::ProfilingApplication app(argc, argv);
    BackwardSearchScaleTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "BackwardSearchScaleTest.moc"
