// 3D editing: dragging the selected object along its supporting surface and turning it about z,
// each drag one undoable edit.
#include "MainWindow.h"
#include "SceneDocument.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>

using hbf::gui::MainWindow;

namespace {
void drag(hbf::gui::SceneView* view, QPoint from, QPoint to, Qt::KeyboardModifiers mods) {
    QTest::mousePress(view, Qt::LeftButton, mods, from);
    for (int i = 1; i <= 8; ++i) {
        const QPointF p = QPointF(from) + (QPointF(to - from) * (i / 8.0));
        QMouseEvent move(QEvent::MouseMove, p, view->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                         mods);
        QApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, mods, to);
}
const hbf::scene::MovableObject& objectB(MainWindow& w) {
    return *w.document()->scene().findObject("B");
}
}  // namespace

class DragTest : public QObject {
    Q_OBJECT
  private slots:
    void dragMovesAlongTheSurfaceAndTurnsAboutZ() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json"));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        auto* view = window.sceneView();
        const Eigen::Isometry3d before = objectB(window).pose.isometry();
        const Eigen::Vector3d c = before.translation();
        const QPoint at = view->project(osg::Vec3d(c.x(), c.y(), c.z())).toPoint();
        QCOMPARE(view->entityAt(at), QStringLiteral("object/B"));

        // Not selected: a drag orbits the camera and leaves B alone.
        drag(view, at, at + QPoint(60, 0), Qt::NoModifier);
        QVERIFY(objectB(window).pose.isometry().isApprox(before));
        window.document()->setSelection(QStringLiteral("object/B"));
        const QPoint at2 = view->project(osg::Vec3d(c.x(), c.y(), c.z())).toPoint();
        QCOMPARE(view->entityAt(at2), QStringLiteral("object/B"));
        QSignalSpy dragged(view, &hbf::gui::SceneView::objectDragged);
        const int steps = window.document()->undoStack()->count();
        drag(view, at2, at2 + QPoint(-40, 20), Qt::NoModifier);
        QCOMPARE(dragged.count(), 1);
        const Eigen::Isometry3d moved = objectB(window).pose.isometry();
        QVERIFY((moved.translation() - before.translation()).head<2>().norm() > 0.01);
        QCOMPARE(moved.translation().z(), before.translation().z());  // still on the table
        QVERIFY(moved.linear().isApprox(before.linear()));
        QCOMPARE(window.document()->undoStack()->count(), steps + 1);

        // Ctrl+drag turns about z only, as a second undo step.
        const Eigen::Vector3d m = moved.translation();
        const QPoint at3 = view->project(osg::Vec3d(m.x(), m.y(), m.z())).toPoint();
        QCOMPARE(view->entityAt(at3), QStringLiteral("object/B"));
        QCOMPARE(view->selectedEntity(), QStringLiteral("object/B"));
        drag(view, at3, at3 + QPoint(60, 0), Qt::ControlModifier);
        QCOMPARE(dragged.count(), 2);
        const Eigen::Isometry3d turned = objectB(window).pose.isometry();
        QVERIFY(turned.translation().isApprox(moved.translation(), 1e-9));
        const Eigen::Vector3d rpy = hbf::gui::SceneDocument::rpyOf(turned);
        QVERIFY2(std::abs(rpy.z() - hbf::gui::SceneDocument::rpyOf(moved).z() - 30.0 * M_PI / 180) <
                     1e-6,
                 qPrintable(QString::number(rpy.z())));
        QVERIFY(std::abs(rpy.x()) < 1e-9 && std::abs(rpy.y()) < 1e-9);
        QCOMPARE(window.document()->undoStack()->count(), steps + 2);

        // Undo twice: back where it was.
        window.document()->undoStack()->undo();
        QVERIFY(objectB(window).pose.isometry().isApprox(moved, 1e-9));
        window.document()->undoStack()->undo();
        QVERIFY(objectB(window).pose.isometry().isApprox(before, 1e-9));

        // A press on the selected object without moving is a click, not an edit.
        drag(view, at2, at2, Qt::NoModifier);
        QCOMPARE(window.document()->undoStack()->index(), steps);
        MainWindow::Prompts prompts;
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
    }

    // Dragging past the table's edge stops the object at the edge: its footprint stays on the
    // table top, at the same height (push_cabinet: the table top spans y in [-0.5, 0.5]).
    void dragStopsAtTheEdgeOfTheSupportingSurface() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json"));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        auto* view = window.sceneView();
        window.document()->setSelection(QStringLiteral("object/B"));
        const Eigen::Isometry3d before = objectB(window).pose.isometry();
        const Eigen::Vector3d c = before.translation();
        const QPoint at = view->project(osg::Vec3d(c.x(), c.y(), c.z())).toPoint();
        QCOMPARE(view->entityAt(at), QStringLiteral("object/B"));
        // The mouse ends 0.7 m in front of the table's front edge.
        const QPoint off = view->project(osg::Vec3d(c.x(), -1.2, c.z())).toPoint();
        drag(view, at, off, Qt::NoModifier);
        const Eigen::Isometry3d moved = objectB(window).pose.isometry();
        QCOMPARE(moved.translation().z(), before.translation().z());
        const Eigen::AlignedBox3d footprint = objectB(window).shape.shape.worldBounds(moved);
        QVERIFY2(std::abs(footprint.min().y() - -0.5) < 1e-6,
                 qPrintable(QString::number(footprint.min().y())));  // at the edge, not past it
        QVERIFY(std::abs(moved.translation().x() - c.x()) < 0.02);   // and straight ahead
        MainWindow::Prompts prompts;
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
    }

    // The clamp itself: an object on another keeps to that object's top; an object resting on
    // nothing (lifted above the table) is not clamped; a rotated support clamps in its own frame.
    void clampToSupportFollowsTheSurfaceUnderTheObject() {
        hbf::scene::Scene scene = hbf::gui::SceneDocument::readFile(
            QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json"));
        // B on top of A (A: 8 cm box at (-0.3, 0) whose top is at 0.80).
        hbf::scene::MovableObject* b = nullptr;
        for (auto& o : scene.objects) {
            if (o.id == "B") b = &o;
        }
        QVERIFY(b);
        b->pose =
            hbf::scene::ScenePose::fromRpy(Eigen::Vector3d(-0.3, 0, 0.83), Eigen::Vector3d::Zero());
        hbf::gui::SceneDocument doc(scene, {});
        Eigen::Isometry3d far = b->pose.isometry();
        far.translation().x() += 1.0;
        const Eigen::Isometry3d onA = doc.clampToSupport(QStringLiteral("object/B"), far);
        QVERIFY2(std::abs(onA.translation().x() - -0.3) < 1e-9,
                 qPrintable(QString::number(onA.translation().x())));  // A and B are as wide
        // Lifted: nothing under it, the floor has no edge.
        hbf::scene::Scene lifted = scene;
        for (auto& o : lifted.objects) {
            if (o.id == "B")
                o.pose = hbf::scene::ScenePose::fromRpy(Eigen::Vector3d(0.1, 0, 1.2),
                                                        Eigen::Vector3d::Zero());
        }
        hbf::gui::SceneDocument air(lifted, {});
        Eigen::Isometry3d away = lifted.findObject("B")->pose.isometry();
        away.translation().x() += 3.0;
        QVERIFY(air.clampToSupport(QStringLiteral("object/B"), away).isApprox(away));
        // A table turned 90 degrees about z: its 1.6 m side now runs along y.
        hbf::scene::Scene turned = hbf::gui::SceneDocument::readFile(
            QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json"));
        turned.fixtures.front().pose = hbf::scene::ScenePose::fromRpy(
            Eigen::Vector3d(0, 0, 0.37), Eigen::Vector3d(0, 0, M_PI / 2));
        hbf::gui::SceneDocument rotated(turned, {});
        Eigen::Isometry3d along = turned.findObject("B")->pose.isometry();
        along.translation() = Eigen::Vector3d(0.1, 2.0, 0.77);
        const Eigen::Isometry3d edge = rotated.clampToSupport(QStringLiteral("object/B"), along);
        QVERIFY2(std::abs(edge.translation().y() - (0.8 - 0.04)) < 1e-9,
                 qPrintable(QString::number(edge.translation().y())));
        QCOMPARE(edge.translation().z(), 0.77);
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    DragTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "DragTest.moc"
