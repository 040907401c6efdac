// The default layout at the size of the (virtual) screen: ctest runs this at 1280x800 and at
// 1920x1080. The live docks have room, sizes hold when a run starts, the splitters drag, the
// window never grows by itself, and the Benchmark charts have real axes at the dock's size.
#include "BenchmarkCharts.h"
#include "BenchmarkPanel.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDockWidget>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QTabWidget>
#include <QtTest>

using hbf::gui::MainWindow;

namespace {

const QString kP6 = QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p6_separate.json");

QSize screenSize() { return QGuiApplication::primaryScreen()->size(); }

void showAtScreenSize(MainWindow& window) {
    window.resize(screenSize());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTest::qWait(100);
}

QWidget* content(MainWindow& window, const char* dock) {
    QDockWidget* d = window.dock(QString::fromLatin1(dock));
    return d ? d->widget() : nullptr;
}

// Synthetic solved trials: every heuristic, runtimes spread over two orders of magnitude.
std::vector<hbf::bench::Trial> trials() {
    std::vector<hbf::bench::Trial> rows;
    int seed = 1;
    for (const char* h : {"ff", "add", "max", "zero"}) {
        for (int i = 0; i < 10; ++i) {
            hbf::bench::Trial t;
            t.heuristic = h;
            t.seed = seed++;
            t.status = hbf::bench::TrialStatus::Solved;
            t.timeS = 0.013 * (1 + i * i);
            t.visited = 100 + 37 * i;
            rows.push_back(t);
        }
    }
    return rows;
}

// Texts Qt Charts drew shortened ("…" or "...") in a chart's scene.
QStringList elidedLabels(QChart* chart) {
    QStringList out;
    for (QGraphicsItem* item : chart->scene()->items()) {
        QString text;
        if (auto* t = dynamic_cast<QGraphicsTextItem*>(item)) text = t->toPlainText();
        if (auto* t = dynamic_cast<QGraphicsSimpleTextItem*>(item)) text = t->text();
        if (item->isVisible() && (text.contains(QChar(0x2026)) || text.contains(QLatin1String("..."))))
            out << text;
    }
    return out;
}

// Drags the dock separator at `at` (window coordinates) by `delta`, as a user does.
void dragSeparator(MainWindow& window, QPoint at, QPoint delta) {
    auto send = [&window](QEvent::Type type, QPoint p, Qt::MouseButton button,
                          Qt::MouseButtons buttons) {
        QMouseEvent e(type, QPointF(p), window.mapToGlobal(QPointF(p)), button, buttons,
                      Qt::NoModifier);
        QApplication::sendEvent(&window, &e);
    };
    send(QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton);  // the cursor over the separator
    send(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    for (int i = 1; i <= 5; ++i) {
        send(QEvent::MouseMove, at + delta * i / 5, Qt::NoButton, Qt::LeftButton);
        QTest::qWait(10);
    }
    send(QEvent::MouseButtonRelease, at + delta, Qt::LeftButton, Qt::NoButton);
    QTest::qWait(50);
}

}  // namespace

class WindowLayoutTest : public QObject {
    Q_OBJECT
  private slots:
    void theLayoutFitsTheScreen() {
        MainWindow window;
        const QSize minimum = window.minimumSizeHint();
        qInfo("screen %dx%d, window minimum %dx%d", screenSize().width(), screenSize().height(),
              minimum.width(), minimum.height());
        QVERIFY(minimum.width() <= 1280 && minimum.height() <= 800);
        showAtScreenSize(window);
        QCOMPARE(window.size(), screenSize());
    }

    void theLiveDocksHaveRoom() {
        MainWindow window;
        showAtScreenSize(window);
        const QSize view = window.sceneView()->size();
        qInfo("3D view %dx%d", view.width(), view.height());
        QVERIFY(view.width() >= 500 && view.height() >= 400);
        // The search docks beside the view: tall enough for 12 rows at 1280x800.
        for (const char* name : {"backwardSearchDock", "approximatePlanDock", "forwardSearchDock"}) {
            window.dock(QString::fromLatin1(name))->raise();
            QTest::qWait(20);
            const QSize s = content(window, name)->size();
            qInfo("%s %dx%d", name, s.width(), s.height());
            QVERIFY2(s.width() >= 400 && s.height() >= 12 * 20, name);
            // Beside the 3D view, not under it.
            QVERIFY(window.dock(QString::fromLatin1(name))->x() >= window.sceneView()->width());
        }
        QVERIFY(content(window, "plannerDock")->height() >= 300);
        for (const char* name : {"logDock", "planDock", "benchmarkDock"}) {
            window.dock(QString::fromLatin1(name))->raise();
            QTest::qWait(20);
            const QSize s = content(window, name)->size();
            qInfo("%s %dx%d", name, s.width(), s.height());
            QVERIFY2(s.height() >= 180 && s.width() >= 500, name);
        }
    }

    void benchmarkChartsHaveRealAxesAtTheDocksSize() {
        MainWindow window;
        showAtScreenSize(window);
        window.dock(QStringLiteral("benchmarkDock"))->raise();
        QTest::qWait(50);
        hbf::gui::BenchmarkPanel* bench = window.benchmarkPanel();
        auto* tabs = bench->findChild<QTabWidget*>();
        QVERIFY(tabs);
        const std::vector<hbf::bench::Trial> rows = trials();
        QChart* (*makers[])(const std::vector<hbf::bench::Trial>&) = {
            &hbf::gui::makeSuccessChart, &hbf::gui::makeRuntimeChart, &hbf::gui::makeVisitedChart};
        for (int i = 0; i < 3; ++i) {
            tabs->setCurrentIndex(i);
            auto* view = qobject_cast<QChartView*>(tabs->currentWidget());
            QVERIFY(view);
            QChart* old = view->chart();
            view->setChart(makers[i](rows));  // as the dock's refresh does
            delete old;
            QTest::qWait(50);
            QChart* chart = view->chart();
            const QRectF plot = chart->plotArea();
            qInfo("chart %d: view %dx%d, plot %.0fx%.0f", i, view->width(), view->height(),
                  plot.width(), plot.height());
            QVERIFY(plot.height() >= 60 && plot.width() >= 150);
            const QStringList elided = elidedLabels(chart);
            QVERIFY2(elided.isEmpty(), qPrintable(elided.join(QStringLiteral(" | "))));
        }
    }

    void sizesHoldWhenARunStartsAndChartsAppear() {
        MainWindow window;
        showAtScreenSize(window);
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(kP6);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 20000);
        QTest::qWait(100);
        hbf::gui::PlannerPanel* panel = window.plannerPanel();
        auto* box = panel->findChild<QComboBox*>(QStringLiteral("plannerHeuristic"));
        box->setCurrentIndex(box->findData(int(hbf::planner::HeuristicKind::Zero)));
        QPushButton* pause = panel->button(QStringLiteral("plannerPause"));
        const QPoint pauseAt = pause->mapTo(&window, QPoint(0, 0));
        const int column = window.dock(QStringLiteral("plannerDock"))->width();
        const QSize size = window.size();
        panel->run();
        QTest::qWait(1500);  // long statistics lines by now
        QCOMPARE(pause->mapTo(&window, QPoint(0, 0)), pauseAt);
        QCOMPARE(window.dock(QStringLiteral("plannerDock"))->width(), column);
        panel->cancel();
        QVERIFY(panel->runner()->waitForFinished(5000));
        // Charts with many labels and a long summary do not widen the window.
        window.dock(QStringLiteral("benchmarkDock"))->raise();
        auto* tabs = window.benchmarkPanel()->findChild<QTabWidget*>();
        for (int i = 0; i < tabs->count(); ++i) {
            auto* view = qobject_cast<QChartView*>(tabs->widget(i));
            QChart* old = view->chart();
            view->setChart(hbf::gui::makeRuntimeChart(trials()));
            delete old;
        }
        window.benchmarkPanel()->findChild<QLabel*>(QStringLiteral("benchmarkSummary"))
            ->setText(QStringLiteral("40 of 40 trial(s) done, 40 solved (123.45 s of planning), "
                                     "2 INVALID plan(s), 3 crashed/hung/error"));
        QTest::qWait(100);
        QCOMPARE(window.size(), size);
    }

    void theSplittersDrag() {
        MainWindow window;
        showAtScreenSize(window);
        // Between the Planner dock and the search docks under it.
        QDockWidget* planner = window.dock(QStringLiteral("plannerDock"));
        QDockWidget* backward = window.dock(QStringLiteral("backwardSearchDock"));
        const int gapY = (planner->geometry().bottom() + backward->geometry().top()) / 2;
        qInfo("planner %d..%d, backward from %d", planner->geometry().top(),
              planner->geometry().bottom(), backward->geometry().top());
        const int h = planner->height();
        dragSeparator(window, QPoint(planner->geometry().center().x(), gapY), QPoint(0, -80));
        qInfo("planner dock %d -> %d px", h, planner->height());
        QVERIFY(planner->height() < h - 40);
        dragSeparator(window, QPoint(planner->geometry().center().x(),
                                     (planner->geometry().bottom() + backward->geometry().top()) / 2),
                      QPoint(0, 60));
        QVERIFY(planner->height() > h - 60);
        // Above the bottom tabs (Log, Plan, Benchmark).
        QDockWidget* log = window.dock(QStringLiteral("logDock"));
        const int logH = log->height();
        const int topY = (window.sceneView()->mapTo(&window, QPoint(0, window.sceneView()->height())).y() +
                          log->geometry().top()) / 2;
        dragSeparator(window, QPoint(log->geometry().center().x(), topY), QPoint(0, -60));
        qInfo("log dock %d -> %d px", logH, log->height());
        QVERIFY(log->height() > logH + 30);
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    WindowLayoutTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "WindowLayoutTest.moc"
