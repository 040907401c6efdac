// "Why it failed" (issue 6): a run that cannot reach its goal shows, in the Backward search dock,
// the unreachable goal, its frontier and the samplers' rejections by reason; selecting a row
// highlights the object or region it names in the 3D view. Also while a run is paused.
#include "BackwardSearchPanel.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QTreeView>
#include <QtTest>

using hbf::gui::BackwardSearchPanel;
using hbf::gui::MainWindow;

namespace {
const QString kTiny = QStringLiteral(HBF_SOURCE_DIR "/tests/data/gui/unreachable_tiny_region.json");

// Every row of a tree model, depth first.
QList<QModelIndex> allRows(const QAbstractItemModel* model, const QModelIndex& parent = {}) {
    QList<QModelIndex> out;
    for (int r = 0; r < model->rowCount(parent); ++r) {
        const QModelIndex i = model->index(r, 0, parent);
        out << i << allRows(model, i);
    }
    return out;
}

void openAndPrepare(MainWindow& window, double timeLimit) {
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy opened(&window, &MainWindow::documentOpened);
    window.openFile(kTiny);
    QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
    auto* limit =
        window.plannerPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("plannerTimeLimit"));
    QVERIFY(limit);
    limit->setValue(timeLimit);
}
}  // namespace

class WhyItFailedTest : public QObject {
    Q_OBJECT
  private slots:
    void aRunWithoutAPlanShowsWhatBlocksTheGoal() {
        MainWindow window;
        openAndPrepare(window, 1.5);
        BackwardSearchPanel* panel = window.backwardSearchPanel();
        QAbstractItemModelTester tester(panel->failureModel(),
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        QSignalSpy finished(window.plannerPanel(), &hbf::gui::PlannerPanel::finished);
        window.plannerPanel()->run();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 15000);
        const auto result = finished.front().front().value<hbf::planner::Result>();
        QVERIFY(!result.solved());
        // The view switches to the failure report by itself.
        QCOMPARE(panel->mode(), BackwardSearchPanel::Mode::WhyFailed);
        const QStandardItemModel* m = panel->failureModel();
        QVERIFY(m->rowCount() >= 1);
        const QString goal = m->index(0, 0).data().toString();
        QVERIFY2(
            goal.contains(QStringLiteral("not reachable")) && goal.contains(QStringLiteral("tiny")),
            qPrintable(goal));
        // The frontier, a sampler, and its rejections counted by reason.
        bool sampler = false, rejection = false;
        QModelIndex regionRow;
        for (const QModelIndex& i : allRows(m)) {
            const QString text = i.data().toString();
            if (text.startsWith(QStringLiteral("sampler "))) sampler = true;
            if (text.startsWith(QStringLiteral("rejected: "))) {
                rejection = true;
                QVERIFY(i.siblingAtColumn(1).data().toString().toLongLong() > 0);
            }
        }
        QVERIFY2(sampler, qPrintable(panel->failureSummary()));
        QVERIFY2(rejection, qPrintable(panel->failureSummary()));
        QVERIFY(panel->failureSummary().contains(QStringLiteral("rejected")));

        // Selecting the goal row highlights the region it names, in the 3D view and the tree.
        panel->failureView()->setCurrentIndex(m->index(0, 0));
        QCOMPARE(window.document()->selection(), QStringLiteral("region/tiny"));
        QCOMPARE(window.sceneView()->selectedEntity(), QStringLiteral("region/tiny"));
        // A rejection row (no entity of its own) highlights what its constraint names.
        window.document()->setSelection({});
        for (const QModelIndex& i : allRows(m)) {
            if (i.data().toString().startsWith(QStringLiteral("rejected: "))) {
                panel->failureView()->setCurrentIndex(i);
                break;
            }
        }
        QVERIFY(!window.document()->selection().isEmpty());
        // Back to the whole graph and again: the report stays.
        panel->setMode(BackwardSearchPanel::Mode::Graph);
        panel->setMode(BackwardSearchPanel::Mode::WhyFailed);
        QVERIFY(m->rowCount() >= 1);
    }

    void aPausedRunShowsWhatBlocksItSoFar() {
        MainWindow window;
        openAndPrepare(window, 30.0);
        BackwardSearchPanel* panel = window.backwardSearchPanel();
        hbf::gui::PlannerPanel* planner = window.plannerPanel();
        planner->step();  // a paused run, one expansion
        QTRY_VERIFY_WITH_TIMEOUT(
            planner->runner()->state() == hbf::gui::PlannerRunner::RunState::Paused &&
                panel->model()->reachabilityState() != hbf::planner::kNoId,
            10000);
        panel->setMode(BackwardSearchPanel::Mode::WhyFailed);
        QTRY_VERIFY(panel->failureModel()->rowCount() >= 1);
        const QString heading = panel->findChild<QLabel*>(QStringLiteral("failureHeading"))->text();
        QVERIFY2(heading.startsWith(QStringLiteral("Paused")), qPrintable(heading));
        QVERIFY2(panel->failureSummary().contains(QStringLiteral("tiny")),
                 qPrintable(panel->failureSummary()));
        planner->cancel();
        QVERIFY(planner->runner()->waitForFinished(5000));
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    WhyItFailedTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "WhyItFailedTest.moc"
