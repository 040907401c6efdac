#include "RobotNode.h"
#include "SceneGraph.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QImage>
#include <QSignalSpy>
#include <QtTest>

#include <osg/Group>

using hbf::gui::SceneView;
namespace geometry = hbf::geometry;

namespace {

// Two boxes on the floor, a sphere, a cylinder and a capsule; a translucent region and a mesh.
osg::ref_ptr<osg::Group> makeContent() {
    osg::ref_ptr<osg::Group> group = new osg::Group;
    auto add = [&](const std::string& id, const geometry::Shape& shape, const geometry::Pose& pose,
                   const osg::Vec4& colour) {
        osg::ref_ptr<osg::MatrixTransform> node = hbf::gui::makePlacedShape(shape, pose, colour);
        hbf::gui::tagEntity(node, id);
        group->addChild(node);
    };
    add("red", geometry::Shape::box(0.2, 0.2, 0.2), geometry::makePose(-0.3, 0, 0.1),
        {0.9f, 0.1f, 0.1f, 1});
    add("blue", geometry::Shape::box(0.2, 0.2, 0.2), geometry::makePose(0.3, 0, 0.1),
        {0.1f, 0.2f, 0.9f, 1});
    add("sphere", geometry::Shape::sphere(0.05), geometry::makePose(0, 0.4, 0.05),
        {0.2f, 0.8f, 0.2f, 1});
    add("cylinder", geometry::Shape::cylinder(0.05, 0.2), geometry::makePose(0, -0.4, 0.1),
        {0.8f, 0.8f, 0.2f, 1});
    add("capsule", geometry::Shape::capsule(0.04, 0.1), geometry::makePose(0.5, 0.4, 0.1),
        {0.8f, 0.3f, 0.8f, 1});
    add("region", geometry::Shape::box(0.3, 0.3, 0.01), geometry::makePose(-0.5, -0.4, 0.005),
        {0.2f, 0.9f, 0.9f, 0.35f});
    auto mesh = std::make_shared<geometry::TriangleMesh>();
    mesh->vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
    mesh->triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
    add("mesh", geometry::Shape::fromMesh(mesh, "tetra.stl"), geometry::makePose(-0.5, 0.4, 0),
        {0.6f, 0.6f, 0.6f, 1});
    return group;
}

}  // namespace

class SceneViewTest : public QObject {
    Q_OBJECT
private:
    void showAndDraw(SceneView& view) {
        view.resize(640, 480);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QSignalSpy frames(&view, &SceneView::frameRendered);
        view.requestFrame();
        QTRY_VERIFY_WITH_TIMEOUT(frames.count() >= 1, 10000);
    }

private slots:
    void clickingAnObjectSelectsIt() {
        SceneView view;
        view.setContent(makeContent());
        view.fitToScene();
        showAndDraw(view);
        const QPoint red = view.project(osg::Vec3d(-0.3, 0, 0.1)).toPoint();
        const QPoint blue = view.project(osg::Vec3d(0.3, 0, 0.1)).toPoint();
        QVERIFY(view.rect().contains(red) && view.rect().contains(blue));
        QCOMPARE(view.entityAt(red), QStringLiteral("red"));
        QCOMPARE(view.entityAt(blue), QStringLiteral("blue"));
        QCOMPARE(view.entityAt(QPoint(2, 2)), QString());

        QSignalSpy clicked(&view, &SceneView::entityClicked);
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, blue);
        QCOMPARE(clicked.count(), 1);
        QCOMPARE(clicked.front().front().toString(), QStringLiteral("blue"));
        QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
        QCOMPARE(clicked.count(), 2);
        QCOMPARE(clicked.back().front().toString(), QString());
    }

    void draggingIsNotAClick() {
        SceneView view;
        view.setContent(makeContent());
        view.fitToScene();
        showAndDraw(view);
        const QPoint red = view.project(osg::Vec3d(-0.3, 0, 0.1)).toPoint();
        QSignalSpy clicked(&view, &SceneView::entityClicked);
        QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, red);
        QMouseEvent move(QEvent::MouseMove, QPointF(red + QPoint(40, 0)),
                         view.mapToGlobal(QPointF(red + QPoint(40, 0))), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&view, &move);
        QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, red + QPoint(40, 0));
        QCOMPARE(clicked.count(), 0);
    }

    void selectionIsHighlightedAndSignalled() {
        SceneView view;
        view.setContent(makeContent());
        view.fitToScene();
        showAndDraw(view);
        const QImage before = view.grabFramebuffer();
        QSignalSpy changed(&view, &SceneView::selectionChanged);
        view.setSelectedEntity(QStringLiteral("red"));
        view.setSelectedEntity(QStringLiteral("red"));  // no change, no signal
        QCOMPARE(changed.count(), 1);
        QCOMPARE(view.selectedEntity(), QStringLiteral("red"));
        const QImage selected = view.grabFramebuffer();
        QVERIFY(selected != before);
        // The red box glows: its centre pixel is brighter than before.
        const QPoint red = view.project(osg::Vec3d(-0.3, 0, 0.1)).toPoint() * view.devicePixelRatio();
        QVERIFY(qGray(selected.pixel(red)) > qGray(before.pixel(red)));
        // Rebuilding the content keeps the selection highlighted.
        view.setContent(makeContent());
        QCOMPARE(view.selectedEntity(), QStringLiteral("red"));
        QCOMPARE(view.grabFramebuffer(), selected);
        view.setSelectedEntity({});
        QCOMPARE(changed.count(), 2);
        QCOMPARE(view.grabFramebuffer(), before);
    }

    QColor centreColour(float alpha) {
        SceneView view;
        osg::ref_ptr<osg::Group> group = new osg::Group;
        group->addChild(hbf::gui::makePlacedShape(geometry::Shape::box(1, 1, 0.01),
                                                  geometry::makePose(0, 0, 0.3),
                                                  {1.f, 0.f, 0.f, alpha}));
        view.setContent(group);
        view.setGridVisible(false);
        view.setAxesVisible(false);
        view.fitToScene();
        showAndDraw(view);
        const QImage image = view.grabFramebuffer();
        return image.pixelColor(view.project(osg::Vec3d(0, 0, 0.3)).toPoint() *
                                view.devicePixelRatio());
    }

    void translucentRegionsShowWhatIsBehind() {
        const QColor opaque = centreColour(1.f);
        const QColor translucent = centreColour(0.4f);
        // The blue-grey background shows through the translucent red, not through the opaque.
        QVERIFY2(translucent.blue() >= opaque.blue() + 8,
                 qPrintable(opaque.name() + QLatin1Char(' ') + translucent.name()));
        QVERIFY(translucent.red() > translucent.blue());
    }

    void robotIsDrawnAndFollowsItsJoints() {
        const auto model = hbf::robot::RobotModel::builtin("panda");
        hbf::gui::RobotNode robot(model, {0.85f, 0.85f, 0.88f, 1.f});
        hbf::gui::tagEntity(robot.node(), "robot");
        robot.setConfiguration(model.middleConfiguration(), geometry::Pose::Identity());
        SceneView view;
        view.setGridVisible(false);
        view.setAxesVisible(false);
        view.setContent(robot.node());
        view.fitToScene();
        showAndDraw(view);
        const QImage before = view.grabFramebuffer();
        int lit = 0;
        for (int y = 0; y < before.height(); y += 3) {
            for (int x = 0; x < before.width(); x += 3) lit += qGray(before.pixel(x, y)) > 120;
        }
        QVERIFY2(lit > 100, qPrintable(QString::number(lit)));
        // The base link sits at the origin: a click there picks the robot.
        QCOMPARE(view.entityAt(view.project(osg::Vec3d(0, 0, 0.05)).toPoint()),
                 QStringLiteral("robot"));
        Eigen::VectorXd q = model.middleConfiguration();
        q[0] += 1.0;
        q[1] += 0.5;
        robot.setConfiguration(q, geometry::Pose::Identity());
        view.requestFrame();
        QVERIFY(view.grabFramebuffer() != before);
    }

    void goalMarkerIsDrawn() {
        SceneView view;
        view.setGridVisible(false);
        view.setAxesVisible(false);
        view.setContent(hbf::gui::makeGoalMarker(osg::Vec3(0, 0, 0), 0.2f, {1.f, 0.8f, 0.f, 1.f}));
        view.fitToScene();
        showAndDraw(view);
        const QImage image = view.grabFramebuffer();
        int yellow = 0;
        for (int y = 0; y < image.height(); y += 2) {
            for (int x = 0; x < image.width(); x += 2) {
                const QColor c = image.pixelColor(x, y);
                yellow += c.red() > 120 && c.green() > 90 && c.blue() < 60;
            }
        }
        QVERIFY2(yellow > 50, qPrintable(QString::number(yellow)));
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    SceneViewTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "SceneViewTest.moc"
