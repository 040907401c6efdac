// One document, one run (docs/gui.md): what the docks show after a run belongs to the scene it
// ran on. Another scene clears it; an edit marks it stale until the next run or an undo back.
// And the keys a Qt user expects, also with the focus in a Properties field.
#include "ApproximatePlanModel.h"
#include "BackwardSearchPanel.h"
#include "BenchmarkPanel.h"
#include "EntityId.h"
#include "ForwardSearchModel.h"
#include "GhostController.h"
#include "MainWindow.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "PropertiesPanel.h"
#include "SceneDocument.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHelpEvent>
#include <QLabel>
#include <QListView>
#include <QListWidget>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QToolTip>
#include <QUndoStack>
#include <QtTest>

using hbf::gui::BackwardSearchPanel;
using hbf::gui::MainWindow;

namespace {

const QString kPushCabinet = QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json");
const QString kP1 = QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p1_push.json");
const QString kP6 = QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p6_separate.json");
const QString kTiny = QStringLiteral(HBF_SOURCE_DIR "/tests/data/gui/unreachable_tiny_region.json");

void open(MainWindow& window, const QString& path) {
    QSignalSpy opened(&window, &MainWindow::documentOpened);
    QVERIFY(window.openFile(path));
    QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 20000);
}

hbf::planner::Result runToEnd(MainWindow& window) {
    QSignalSpy finished(window.plannerPanel(), &hbf::gui::PlannerPanel::finished);
    window.plannerPanel()->run();
    if (!finished.wait(60000)) return {};
    return finished.front().front().value<hbf::planner::Result>();
}

int rows(const QString& tableName, const MainWindow& window) {
    auto* view = window.findChild<QAbstractItemView*>(tableName);
    return view ? view->model()->rowCount() : -1;
}

// The stale banners shown now, by dock object name.
QStringList staleDocks(const MainWindow& window) {
    QStringList out;
    for (QDockWidget* d : window.docks()) {
        auto* banner = d->findChild<QLabel*>(QStringLiteral("staleBanner"));
        if (banner && !banner->isHidden()) out << d->objectName();
    }
    return out;
}

void discardOnClose(MainWindow& window) {
    MainWindow::Prompts prompts;
    prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
    window.setPrompts(prompts);
}

// A shown, active window (window shortcuts need an active window) that discards on close.
void showActive(MainWindow& window) {
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    discardOnClose(window);
}

// Focuses a Properties field and types `text` over its value, without Enter.
QDoubleSpinBox* typeInto(MainWindow& window, const char* field, const QString& text) {
    QDoubleSpinBox* spin = window.propertiesPanel()->field(QString::fromLatin1(field));
    if (!spin) return nullptr;
    spin->setFocus();
    if (!QTest::qWaitFor([spin] { return spin->hasFocus(); })) return nullptr;
    spin->selectAll();
    QTest::keyClicks(spin, text);
    return spin;
}

// A creating action cut off in the Forward search table shows all of its text as a tooltip.
void checkElidedCellsHaveTooltips(MainWindow& window, QTableView* table) {
    window.dock(QStringLiteral("forwardSearchDock"))->raise();
    QTest::qWait(50);
    const int column = hbf::gui::ForwardSearchModel::CreatingAction;
    for (int r = 0; r < table->model()->rowCount(); ++r) {
        const QModelIndex i = table->model()->index(r, column);
        const QString text = i.data().toString();
        const QRect cell = table->visualRect(i);
        if (cell.isEmpty() || table->fontMetrics().horizontalAdvance(text) <= cell.width()) continue;
        QHelpEvent help(QEvent::ToolTip, cell.center(),
                        table->viewport()->mapToGlobal(cell.center()));
        QApplication::sendEvent(table->viewport(), &help);
        QTRY_COMPARE(QToolTip::text(), text);
        QToolTip::hideText();
        return;
    }
    QFAIL("no creating action is cut off at the default width");
}

// p6 with H_0 runs until cancelled (docs/benchmarks.md: H_0 does not solve it).
void openP6WithHZero(MainWindow& window) {
    window.show();
    discardOnClose(window);
    open(window, kP6);
    auto* box = window.plannerPanel()->findChild<QComboBox*>(QStringLiteral("plannerHeuristic"));
    box->setCurrentIndex(box->findData(int(hbf::planner::HeuristicKind::Zero)));
}

// "N constraints" at the start of the Backward search dock's counts.
int backwardConstraints(const MainWindow& window) {
    const QString text = window.backwardSearchPanel()->model()->countsText();
    const auto m = QRegularExpression(QStringLiteral("^(\\d+) constraints")).match(text);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

}  // namespace

class DocumentRunTest : public QObject {
    Q_OBJECT
  private slots:
    void aSecondSceneShowsNothingOfTheFirstRun() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        discardOnClose(window);
        open(window, kPushCabinet);
        QVERIFY(runToEnd(window).solved());
        // The first run is on every dock: graph, forward states, approximate plan, plan, status.
        QVERIFY(window.backwardSearchPanel()->model()->rowCount() > 0);
        QVERIFY(rows(QStringLiteral("forwardSearchTable"), window) > 0);
        QVERIFY(rows(QStringLiteral("planList"), window) > 1);
        auto* status = window.plannerPanel()->findChild<QLabel*>(QStringLiteral("plannerStatus"));
        QVERIFY(status->text().startsWith(QStringLiteral("solved")));
        // A ghost of a forward state, and a benchmark trial of this scene.
        auto* forward = window.findChild<QTableView*>(QStringLiteral("forwardSearchTable"));
        checkElidedCellsHaveTooltips(window, forward);
        forward->setCurrentIndex(forward->model()->index(forward->model()->rowCount() - 1, 0));
        QTRY_VERIFY(window.ghostController()->layer()->robotGhosts() > 0);
        auto* legend = window.findChild<QLabel*>(QStringLiteral("ghostLegend"));
        QVERIFY(legend && !legend->isHidden());
        QVERIFY2(legend->text().startsWith(QStringLiteral("Ghosts: ")), qPrintable(legend->text()));
        QVERIFY(legend->toolTip().contains(QStringLiteral("cyan")));
        // Playing the plan hides the search's ghosts (no translucent arm over the playback).
        window.planPanel()->seek(1.0);
        QCOMPARE(window.ghostController()->layer()->robotGhosts(), 0);
        QVERIFY(legend->isHidden());
        forward->setCurrentIndex(forward->model()->index(0, 0));
        QTRY_VERIFY(window.ghostController()->layer()->robotGhosts() > 0);
        hbf::gui::BenchmarkPanel* bench = window.benchmarkPanel();
        bench->setExecutable(QStringLiteral(HBF_EXECUTABLE));
        QVERIFY(bench->start(1, {QStringLiteral("ff")}, 30, 1));
        QVERIFY(bench->waitForFinished(60000));
        QCOMPARE(bench->rows().size(), std::size_t(1));

        open(window, kP1);
        QVERIFY(!window.plannerPanel()->runner()->isActive());
        QCOMPARE(status->text(), QString());
        QVERIFY2(window.plannerPanel()->statisticsText().contains(QStringLiteral("expansions 0")),
                 qPrintable(window.plannerPanel()->statisticsText()));
        QCOMPARE(window.backwardSearchPanel()->model()->rowCount(), 0);
        QCOMPARE(window.backwardSearchPanel()->failureModel()->rowCount(), 0);
        QCOMPARE(window.backwardSearchPanel()->mode(), BackwardSearchPanel::Mode::Graph);
        QCOMPARE(rows(QStringLiteral("forwardSearchTable"), window), 0);
        QCOMPARE(rows(QStringLiteral("approximatePlanList"), window), 0);
        QCOMPARE(window.ghostController()->layer()->robotGhosts(), 0);
        QVERIFY(!window.ghostController()->layer()->scene());
        QVERIFY(legend->isHidden());
        auto* plan = window.findChild<QListWidget*>(QStringLiteral("planList"));
        QCOMPARE(plan->count(), 1);  // the "no plan yet" line
        QVERIFY2(!plan->item(0)->text().startsWith(QStringLiteral("1.")),
                 qPrintable(plan->item(0)->text()));
        QVERIFY(bench->rows().empty());
        QCOMPARE(bench->findChild<QLabel*>(QStringLiteral("benchmarkSummary"))->text(),
                 QStringLiteral("No trials yet."));
        QVERIFY(!window.runIsStale() && !window.trialsAreStale());
        QVERIFY(staleDocks(window).isEmpty());
    }

    void openingDuringARunCancelsItAndClears() {
        MainWindow window;
        openP6WithHZero(window);
        window.plannerPanel()->run();
        QTRY_VERIFY_WITH_TIMEOUT(window.backwardSearchPanel()->model()->rowCount() > 0, 20000);
        open(window, kPushCabinet);
        QVERIFY(!window.plannerPanel()->runner()->isActive());
        QCOMPARE(window.backwardSearchPanel()->model()->rowCount(), 0);
        QCOMPARE(rows(QStringLiteral("forwardSearchTable"), window), 0);
        QTest::qWait(200);  // nothing of the cancelled run arrives later
        QCOMPARE(window.backwardSearchPanel()->model()->rowCount(), 0);
        QCOMPARE(rows(QStringLiteral("forwardSearchTable"), window), 0);
    }

    void anEditAfterARunMarksItStaleAndAnUndoBackClearsTheMark() {
        MainWindow window;
        window.show();
        discardOnClose(window);
        open(window, kPushCabinet);
        QVERIFY(runToEnd(window).solved());
        QVERIFY(!window.runIsStale());
        QVERIFY(staleDocks(window).isEmpty());
        hbf::gui::SceneDocument* doc = window.document();
        const auto& o = doc->scene().objects.front();
        const QString entity = hbf::gui::EntityId::object(o.id);
        QVERIFY(doc->setPose(entity, o.pose.isometry().translation() + Eigen::Vector3d(0.02, 0, 0),
                             hbf::gui::SceneDocument::rpyOf(o.pose.isometry()), false));
        QVERIFY(window.runIsStale());
        const QStringList expected{"plannerDock",         "backwardSearchDock",
                                   "approximatePlanDock", "forwardSearchDock", "planDock"};
        QStringList stale = staleDocks(window);
        stale.sort();
        QStringList want = expected;
        want.sort();
        QCOMPARE(stale, want);
        // The ghosts of the old scene's values are gone with the edit.
        QCOMPARE(window.ghostController()->layer()->robotGhosts(), 0);
        doc->undoStack()->undo();
        QVERIFY(!window.runIsStale());
        QVERIFY(staleDocks(window).isEmpty());
        doc->undoStack()->redo();
        QVERIFY(window.runIsStale());
        // A run of the edited scene is current again.
        QVERIFY(runToEnd(window).solved());
        QVERIFY(!window.runIsStale());
        QVERIFY(staleDocks(window).isEmpty());
    }

    void aSolvedRunLeavesWhyItFailed() {
        MainWindow window;
        window.show();
        discardOnClose(window);
        open(window, kTiny);
        window.plannerPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("plannerTimeLimit"))
            ->setValue(1.5);
        QVERIFY(!runToEnd(window).solved());
        QCOMPARE(window.backwardSearchPanel()->mode(), BackwardSearchPanel::Mode::WhyFailed);
        // The user makes the region big enough and runs again.
        QVERIFY(window.document()->setRegionBounds(QStringLiteral("region/tiny"),
                                                   Eigen::Vector3d(0.2, -0.1, 0),
                                                   Eigen::Vector3d(0.4, 0.1, 0)));
        QVERIFY(runToEnd(window).solved());
        QCOMPARE(window.backwardSearchPanel()->mode(), BackwardSearchPanel::Mode::Graph);
    }

    // The Planner dock's graph size and the Backward search dock's count are one number, also
    // while paused between expansions (nodes come from sampler calls too).
    void plannerAndBackwardSearchCountTheSameConstraints() {
        MainWindow window;
        openP6WithHZero(window);
        hbf::gui::PlannerRunner* runner = window.plannerPanel()->runner();
        for (int round = 0; round < 3; ++round) {
            if (round == 0) window.plannerPanel()->run();
            else runner->resume();
            QTest::qWait(400 + 300 * round);
            runner->pause();
            QTRY_COMPARE_WITH_TIMEOUT(runner->state(), hbf::gui::PlannerRunner::RunState::Paused,
                                      5000);
            QTest::qWait(3 * hbf::gui::PlannerRunner::kBatchIntervalMs);  // the last batches
            const int backward = backwardConstraints(window);
            QVERIFY(backward > 0);
            QCOMPARE(int(runner->statistics().graphConstraints), backward);
        }
        runner->cancel();
        QVERIFY(runner->waitForFinished(5000));
    }

    void theStatusBarNamesWhatIsSelected() {
        MainWindow window;
        window.show();
        discardOnClose(window);
        open(window, kPushCabinet);
        window.document()->setSelection(hbf::gui::EntityId::goal(0));
        const QString text = window.statusBar()->currentMessage();
        QVERIFY2(text.startsWith(QStringLiteral("Selected goal 1 (")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("goal/")), qPrintable(text));
        window.document()->setSelection(QStringLiteral("object/B"));
        QCOMPARE(window.statusBar()->currentMessage(), QStringLiteral("Selected object B"));
    }

    void coloursAreSavedWithShortDecimals() {
        MainWindow window;
        discardOnClose(window);
        window.document()->setSelection(window.document()->entities().last());
        window.propertiesPanel()->applyColor(QColor::fromRgbF(2.f / 3.f, 0.25f, 1.f / 3.f));
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("colour.json"));
        QVERIFY(window.saveTo(file));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray json = f.readAll();
        QVERIFY2(json.contains("0.667"), json.constData());
        QVERIFY(json.contains("0.333"));
        QVERIFY2(!json.contains("0.6666"), json.constData());
    }

    // Ctrl+Z / Ctrl+Shift+Z with the focus in a Properties field: the typed value is applied,
    // then the document's undo runs (the field's own text undo does not swallow the key).
    void undoAndRedoWorkFromAPropertiesField() {
        MainWindow window;
        showActive(window);
        hbf::gui::SceneDocument* doc = window.document();
        const QString box = doc->addObject(hbf::geometry::ShapeKind::Box);  // an undo step
        QVERIFY(!box.isEmpty());
        const double x0 = doc->scene().objects.back().pose.isometry().translation().x();
        QDoubleSpinBox* x = typeInto(window, "x", QStringLiteral("0.5"));
        QVERIFY(x);
        QCOMPARE(doc->scene().objects.back().pose.isometry().translation().x(), x0);  // typed only
        QTest::keySequence(x, QKeySequence::Undo);
        // Applied, then undone: the box is where it was, the move can be redone.
        QCOMPARE(doc->scene().objects.back().pose.isometry().translation().x(), x0);
        QVERIFY(doc->undoStack()->canRedo());
        QCOMPARE(doc->undoStack()->redoText(), QStringLiteral("Move %1").arg(box.mid(7)));
        QTest::keySequence(x, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
        QCOMPARE(doc->scene().objects.back().pose.isometry().translation().x(), 0.5);
        // Undo twice from the field: the move, then the add.
        const int objects = int(doc->scene().objects.size());
        window.propertiesPanel()->field(QStringLiteral("x"))->setFocus();
        QTest::keySequence(QApplication::focusWidget(), QKeySequence::Undo);
        QTest::keySequence(QApplication::focusWidget(), QKeySequence::Undo);
        QCOMPARE(int(doc->scene().objects.size()), objects - 1);
    }

    void enterInAFieldAppliesItAndReturnsTheFocusToTheView() {
        MainWindow window;
        showActive(window);
        hbf::gui::SceneDocument* doc = window.document();
        QVERIFY(!doc->addObject(hbf::geometry::ShapeKind::Box).isEmpty());
        QDoubleSpinBox* y = typeInto(window, "y", QStringLiteral("0.1"));
        QVERIFY(y);
        QTest::keyClick(y, Qt::Key_Return);
        QCOMPARE(doc->scene().objects.back().pose.isometry().translation().y(), 0.1);
        QTRY_COMPARE(window.focusWidget(), static_cast<QWidget*>(window.sceneView()));
    }

    void saveAsHasCtrlShiftSAndWorksFromAField() {
        MainWindow window;
        showActive(window);
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("saved_as.json"));
        MainWindow::Prompts prompts;
        prompts.saveFileName = [file] { return file; };
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
        QAction* saveAs = window.action(QStringLiteral("fileSaveAs"));
        QVERIFY(saveAs->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
        // Every documented key is bound (none left empty by the platform's key theme).
        for (const char* name : {"fileNew", "fileOpen", "fileSave", "fileQuit", "editUndo",
                                 "editRedo", "helpGuide"})
            QVERIFY2(!window.action(QString::fromLatin1(name))->shortcut().isEmpty(), name);
        QVERIFY(!window.document()->addObject(hbf::geometry::ShapeKind::Sphere).isEmpty());
        QDoubleSpinBox* z = typeInto(window, "radius", QStringLiteral("0.04"));
        QVERIFY(z);
        QTest::keySequence(z, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
        QVERIFY(QFile::exists(file));
        QVERIFY(!window.document()->isModified());
        QCOMPARE(window.document()->scene().objects.back().shape.shape.radius, 0.04);
    }

    void wheelForwardZoomsInUnlessInverted() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        hbf::gui::SceneView* view = window.sceneView();
        auto wheel = [view](int dy) {
            QSignalSpy frames(view, &hbf::gui::SceneView::frameRendered);
            const QPointF c = QPointF(view->rect().center());
            QWheelEvent e(c, view->mapToGlobal(c), QPoint(), QPoint(0, dy), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(view, &e);
            if (frames.count() == 0) frames.wait(10000);
            return view->cameraDistance();
        };
        QSignalSpy frames(view, &hbf::gui::SceneView::frameRendered);
        view->requestFrame();
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1, 10000);
        const double d0 = view->cameraDistance();
        const double d1 = wheel(120);
        QVERIFY2(d1 < d0, qPrintable(QStringLiteral("%1 -> %2").arg(d0).arg(d1)));
        QVERIFY(wheel(-120) > d1);
        window.action(QStringLiteral("viewInvertWheel"))->setChecked(true);
        const double d2 = view->cameraDistance();
        QVERIFY(wheel(120) > d2);
        window.action(QStringLiteral("viewInvertWheel"))->setChecked(false);  // the settings
    }

    void helpHasAUserGuideAndTheShortcuts() {
        MainWindow window;
        QDialog* guide = window.showUserGuide();
        auto* text = guide->findChild<QTextBrowser*>(QStringLiteral("userGuide"));
        QVERIFY(text);
        QVERIFY2(text->toPlainText().contains(QStringLiteral("Why it failed")),
                 qPrintable(text->toPlainText().left(200)));
        QVERIFY(text->toPlainText().contains(QStringLiteral("ghosts")));
        QDialog* keys = window.showShortcuts();
        auto* table = keys->findChild<QTableWidget*>(QStringLiteral("shortcutTable"));
        QVERIFY(table && table->rowCount() >= 15);
        bool saveAs = false;
        for (int r = 0; r < table->rowCount(); ++r)
            saveAs |= table->item(r, 1)->text().startsWith(QStringLiteral("Save As")) &&
                      table->item(r, 2)->text().contains(QStringLiteral("Ctrl+Shift+S"));
        QVERIFY(saveAs);
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    DocumentRunTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "DocumentRunTest.moc"
