#include "SceneView.h"

#include "SceneGraph.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <osg/ComputeBoundsVisitor>
#include <osg/LightModel>
#include <osgGA/OrbitManipulator>

namespace hbf::gui {

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(320, 240);

    root_ = new osg::Group;
    content_ = new osg::Group;
    content_->setName("content");
    grid_ = makeGrid(2.0f, 0.1f, osg::Vec4(0.55f, 0.57f, 0.60f, 1.f));
    axes_ = makeAxes(0.3f);
    root_->addChild(grid_);
    root_->addChild(axes_);
    root_->addChild(content_);
    root_->getOrCreateStateSet()->setAttributeAndModes(new osg::LightModel, osg::StateAttribute::ON);

    viewer_ = new osgViewer::Viewer;
    viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);
    // Qt drives the frames; OSG must not quit on Escape or run its own loop.
    viewer_->setKeyEventSetsDone(0);
    viewer_->setQuitEventSetsDone(false);
    window_ = viewer_->setUpViewerAsEmbeddedInWindow(0, 0, width(), height());
    auto* camera = viewer_->getCamera();
    camera->setClearColor(osg::Vec4(0.16f, 0.18f, 0.21f, 1.f));
    camera->setProjectionMatrixAsPerspective(40.0, 4.0 / 3.0, 0.01, 100.0);
    camera->setComputeNearFarMode(osg::CullSettings::COMPUTE_NEAR_FAR_USING_BOUNDING_VOLUMES);

    orbit_ = new osgGA::OrbitManipulator;
    orbit_->setAllowThrow(false);
    orbit_->setVerticalAxisFixed(true);
    viewer_->setCameraManipulator(orbit_, false);
    viewer_->setSceneData(root_);
    fitToScene();
}

SceneView::~SceneView() = default;

void SceneView::setContent(osg::ref_ptr<osg::Node> node) {
    content_->removeChildren(0, content_->getNumChildren());
    if (node) content_->addChild(node);
    update();
}

void SceneView::fitToScene() {
    osg::ComputeBoundsVisitor bounds;
    content_->accept(bounds);
    osg::BoundingBox box = bounds.getBoundingBox();
    if (!box.valid()) box = osg::BoundingBox(-1, -1, 0, 1, 1, 1);
    const osg::Vec3 centre = box.center();
    const double radius = std::max(0.3f, box.radius());
    const double distance = radius / std::sin(osg::DegreesToRadians(20.0)) * 1.1;
    // Look from the front-right, above: the usual view of a tabletop.
    osg::Vec3d dir(1.0, -1.4, 0.9);
    dir.normalize();
    orbit_->setTransformation(osg::Vec3d(centre) + dir * distance, osg::Vec3d(centre), osg::Vec3d(0, 0, 1));
    orbit_->setHomePosition(osg::Vec3d(centre) + dir * distance, osg::Vec3d(centre), osg::Vec3d(0, 0, 1));
    update();
}

void SceneView::setGridVisible(bool visible) {
    grid_->setNodeMask(visible ? ~0u : 0u);
    update();
}

void SceneView::setAxesVisible(bool visible) {
    axes_->setNodeMask(visible ? ~0u : 0u);
    update();
}

double SceneView::scale() const { return devicePixelRatioF(); }

osgGA::EventQueue* SceneView::eventQueue() const { return window_->getEventQueue(); }

void SceneView::initializeGL() {}

void SceneView::resizeGL(int w, int h) {
    const int pw = static_cast<int>(w * scale());
    const int ph = static_cast<int>(h * scale());
    eventQueue()->windowResize(0, 0, pw, ph);
    window_->resized(0, 0, pw, ph);
    auto* camera = viewer_->getCamera();
    camera->setViewport(0, 0, pw, ph);
    camera->setProjectionMatrixAsPerspective(40.0, ph > 0 ? double(pw) / ph : 1.0, 0.01, 100.0);
}

void SceneView::paintGL() {
    // Qt renders into its own framebuffer object, whose id changes on resize: tell OSG every frame.
    window_->setDefaultFboId(defaultFramebufferObject());
    viewer_->frame();
    ++frames_;
    emit frameRendered();
}

int SceneView::osgButton(Qt::MouseButton button, Qt::KeyboardModifiers mods) const {
    switch (button) {
        case Qt::LeftButton: return (mods & Qt::ShiftModifier) ? 2 : 1;
        case Qt::MiddleButton: return 2;
        case Qt::RightButton: return 3;
        default: return 0;
    }
}

void SceneView::mousePressEvent(QMouseEvent* event) {
    const QPointF p = event->position() * scale();
    eventQueue()->mouseButtonPress(p.x(), p.y(), osgButton(event->button(), event->modifiers()));
    update();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
    const QPointF p = event->position() * scale();
    eventQueue()->mouseButtonRelease(p.x(), p.y(), osgButton(event->button(), event->modifiers()));
    update();
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF p = event->position() * scale();
    eventQueue()->mouseMotion(p.x(), p.y());
    update();
}

void SceneView::mouseDoubleClickEvent(QMouseEvent* event) {
    const QPointF p = event->position() * scale();
    eventQueue()->mouseDoubleButtonPress(p.x(), p.y(), osgButton(event->button(), event->modifiers()));
    update();
}

void SceneView::wheelEvent(QWheelEvent* event) {
    const int dy = event->angleDelta().y();
    if (dy == 0) return;
    eventQueue()->mouseScroll(dy > 0 ? osgGA::GUIEventAdapter::SCROLL_UP : osgGA::GUIEventAdapter::SCROLL_DOWN);
    update();
}

void SceneView::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_F || event->key() == Qt::Key_Home) {
        fitToScene();
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

void SceneView::keyReleaseEvent(QKeyEvent* event) { QOpenGLWidget::keyReleaseEvent(event); }

}  // namespace hbf::gui
