#include "MainWindow.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QImage>
#include <QSet>
#include <QSignalSpy>
#include <QtTest>

using hbf::gui::MainWindow;

class MainWindowTest : public QObject {
    Q_OBJECT
private slots:
    void rendersTheTableNotABlankFrame() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* view = window.sceneView();
        QSignalSpy frames(view, &hbf::gui::SceneView::frameRendered);
        view->update();
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1, 10000);
        const QImage image = view->grabFramebuffer();
        QVERIFY(!image.isNull());
        QVERIFY(image.width() > 100 && image.height() > 100);
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 7) {
            for (int x = 0; x < image.width(); x += 7) colours.insert(image.pixel(x, y));
        }
        // Background, grid, table top and legs at least: far more than one colour.
        QVERIFY2(colours.size() > 10, qPrintable(QStringLiteral("only %1 colours").arg(colours.size())));
        // The table is drawn: some pixel is brownish (r > g > b).
        bool wood = false;
        for (int y = 0; y < image.height() && !wood; y += 3) {
            for (int x = 0; x < image.width() && !wood; x += 3) {
                const QColor c = image.pixelColor(x, y);
                wood = c.red() > 90 && c.red() > c.green() + 20 && c.green() > c.blue() + 10;
            }
        }
        QVERIFY2(wood, "no table-coloured pixel in the frame");
    }

    void titleShowsTheFileName() {
        MainWindow window;
        window.setScenePath(QStringLiteral("/tmp/some/push_cabinet.json"));
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("push_cabinet.json")));
    }

    void orbitingChangesTheFrame() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* view = window.sceneView();
        QSignalSpy frames(view, &hbf::gui::SceneView::frameRendered);
        view->update();
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1, 10000);
        const QImage before = view->grabFramebuffer();
        const QPoint c = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, c);
        for (int i = 1; i <= 10; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(i * 15, 0)), view->mapToGlobal(QPointF(c + QPoint(i * 15, 0))),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, c + QPoint(150, 0));
        const QImage after = view->grabFramebuffer();
        QVERIFY(before != after);
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    MainWindowTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "MainWindowTest.moc"
