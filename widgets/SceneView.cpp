#include "SceneView.h"

#include "SceneGraph.h"

#include <QElapsedTimer>
#include <QExposeEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QResizeEvent>
#include <QWheelEvent>
#include <QWindow>
#include <cmath>

#include <osg/ComputeBoundsVisitor>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightModel>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/NodeVisitor>
#include <osgGA/OrbitManipulator>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

namespace {

// Collects the nodes tagged with one entity id.
class FindEntity : public osg::NodeVisitor {
  public:
    explicit FindEntity(std::string id)
        : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), id_(std::move(id)) {}
    void apply(osg::Node& node) override {
        if (hbf::gui::entityOf(&node) == id_) {
            found.push_back(&node);
            return;
        }
        traverse(node);
    }
    std::vector<osg::Node*> found;

  private:
    std::string id_;
};

// OSG multiplies row vectors: its matrix is the transpose of Eigen's.
Eigen::Isometry3d toEigen(const osg::Matrixd& m) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) pose.linear()(r, c) = m(c, r);
        pose.translation()(r) = m(3, r);
    }
    return pose;
}

osg::ref_ptr<osg::Node> makeBoundsOutline(const osg::BoundingBox& box, const osg::Vec4& colour) {
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
    const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                              {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) {
        v->push_back(box.corner(static_cast<unsigned>(e[0])));
        v->push_back(box.corner(static_cast<unsigned>(e[1])));
    }
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setVertexArray(v);
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    c->push_back(colour);
    g->setColorArray(c, osg::Array::BIND_OVERALL);
    g->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(v->size())));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(g);
    return geode;
}

}  // namespace

namespace hbf::gui {

// The native OpenGL window the view draws in. It takes no input (the SceneView widget under it
// gets the mouse and keys, so focus and shortcuts stay in the widget world) and draws on its
// update requests and when it is exposed.
class SceneView::Surface : public QWindow {
  public:
    Surface(SceneView* view, const QSurfaceFormat& format) : view_(view) {
        setSurfaceType(QSurface::OpenGLSurface);
        setFormat(format);
        setFlag(Qt::WindowTransparentForInput, true);
    }

  protected:
    void exposeEvent(QExposeEvent*) override {
        if (isExposed()) view_->renderNow();
    }
    bool event(QEvent* event) override {
        if (event->type() == QEvent::UpdateRequest) {
            view_->renderNow();
            return true;
        }
        return QWindow::event(event);
    }

  private:
    SceneView* view_;
};

SceneView::SceneView(QWidget* parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(320, 240);
    surface_ = new Surface(this, liveFormat());
    container_ = QWidget::createWindowContainer(surface_, this);
    container_->setAttribute(Qt::WA_TransparentForMouseEvents);
    container_->setFocusPolicy(Qt::NoFocus);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(container_);

    root_ = new osg::Group;
    content_ = new osg::Group;
    content_->setName("content");
    grid_ = makeGrid(2.0f, 0.1f, osg::Vec4(0.55f, 0.57f, 0.60f, 1.f));
    axes_ = makeAxes(0.3f);
    root_->addChild(grid_);
    root_->addChild(axes_);
    root_->addChild(content_);
    overlay_ = new osg::Group;
    overlay_->setName("selectionOverlay");
    {
        osg::StateSet* state = overlay_->getOrCreateStateSet();
        state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
        state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
        state->setAttributeAndModes(new osg::LineWidth(2.f));
        state->setRenderBinDetails(100, "RenderBin");
    }
    root_->addChild(overlay_);
    {
        // The selection glows: an emissive material that keeps the drawable's own colour.
        auto* material = new osg::Material;
        material->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
        material->setEmission(osg::Material::FRONT_AND_BACK, osg::Vec4(0.28f, 0.24f, 0.04f, 1.f));
        highlight_ = material;
    }
    root_->getOrCreateStateSet()->setAttributeAndModes(new osg::LightModel,
                                                       osg::StateAttribute::ON);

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

SceneView::~SceneView() {
    // OSG releases its GL objects with the viewer: give it the context while it does.
    if (context_ && makeCurrent()) {
        viewer_ = nullptr;
        context_->doneCurrent();
    }
}

QSurfaceFormat SceneView::liveFormat() {
    // A software rasterizer (Mesa's llvmpipe under Xvfb, a VM without a GPU) spends most of a
    // multisampled frame on the samples: the live view then draws without them (measured in
    // docs/gui.md); grabs (screenshots, frame export, hbf render) keep the default's.
    static const QSurfaceFormat format = [] {
        QSurfaceFormat f = QSurfaceFormat::defaultFormat();
        QOpenGLContext probe;
        probe.setFormat(f);
        QOffscreenSurface surface;
        surface.setFormat(f);
        surface.create();
        if (probe.create() && probe.makeCurrent(&surface)) {
            const auto* text = probe.functions()->glGetString(GL_RENDERER);
            const QString renderer =
                text ? QString::fromLatin1(reinterpret_cast<const char*>(text)) : QString();
            if (renderer.contains(QLatin1String("llvmpipe")) ||
                renderer.contains(QLatin1String("softpipe")) ||
                renderer.contains(QLatin1String("swrast")))
                f.setSamples(0);
            probe.doneCurrent();
        }
        return f;
    }();
    return format;
}

bool SceneView::makeCurrent() {
    if (!context_) {
        context_ = new QOpenGLContext(this);
        context_->setFormat(surface_->format());
        if (!context_->create()) return false;
    }
    if (surface_->handle()) return context_->makeCurrent(surface_);
    if (!offscreen_) {
        offscreen_ = new QOffscreenSurface(nullptr, this);
        offscreen_->setFormat(context_->format());
        offscreen_->create();
    }
    return context_->makeCurrent(offscreen_);
}

void SceneView::requestFrame() {
    if (framePending_) return;
    framePending_ = true;
    surface_->requestUpdate();
}

void SceneView::drawFrame(unsigned fbo) {
    window_->setDefaultFboId(fbo);
    QElapsedTimer clock;
    clock.start();
    viewer_->frame();
    worstFrameMs_ = std::max(worstFrameMs_, double(clock.nsecsElapsed()) / 1e6);
    ++frames_;
}

void SceneView::renderNow() {
    framePending_ = false;
    if (!surface_->isExposed() || !makeCurrent()) return;
    drawFrame(context_->defaultFramebufferObject());
    context_->swapBuffers(surface_);
    emit frameRendered();
}

QImage SceneView::grabFramebuffer() {
    if (!makeCurrent()) return {};
    const QSize size = (QSizeF(width(), height()) * scale()).toSize().expandedTo(QSize(1, 1));
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
    format.setSamples(std::max(0, QSurfaceFormat::defaultFormat().samples()));
    QOpenGLFramebufferObject fbo(size, format);
    if (!fbo.isValid()) return {};
    fbo.bind();
    drawFrame(fbo.handle());
    QImage image = fbo.toImage();
    fbo.release();
    window_->setDefaultFboId(context_->defaultFramebufferObject());
    emit frameRendered();
    return image.convertToFormat(QImage::Format_RGB32);
}

void SceneView::setContent(osg::ref_ptr<osg::Node> node) {
    clearHighlight();
    content_->removeChildren(0, content_->getNumChildren());
    if (node) content_->addChild(node);
    applyHidden();
    refreshSelection();
    requestFrame();
}

void SceneView::addLayer(osg::ref_ptr<osg::Node> node) {
    if (node) root_->insertChild(root_->getChildIndex(overlay_.get()), node);
    requestFrame();
}

void SceneView::removeLayer(osg::Node* node) {
    if (node) root_->removeChild(node);
    requestFrame();
}

void SceneView::setHiddenEntityPrefixes(const QStringList& prefixes) {
    if (prefixes == hidden_) return;
    hidden_ = prefixes;
    applyHidden();
    requestFrame();
}

void SceneView::applyHidden() {
    class Apply : public osg::NodeVisitor {
      public:
        explicit Apply(const QStringList& prefixes)
            : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), prefixes_(prefixes) {}
        void apply(osg::Node& node) override {
            const std::string id = hbf::gui::entityOf(&node);
            if (!id.empty()) {
                const QString entity = QString::fromStdString(id);
                bool hide = false;
                for (const QString& p : prefixes_) hide = hide || entity.startsWith(p);
                node.setNodeMask(hide ? 0u : ~0u);
                return;
            }
            traverse(node);
        }

      private:
        const QStringList& prefixes_;
    } visitor(hidden_);
    // Node masks of 0 stop ordinary visitors, so this one must see every node.
    visitor.setNodeMaskOverride(~0u);
    content_->accept(visitor);
}

void SceneView::clearHighlight() {
    for (auto& weak : highlighted_) {
        osg::ref_ptr<osg::Node> node;
        if (weak.lock(node) && node->getStateSet()) {
            node->getStateSet()->removeAttribute(highlight_.get());
        }
    }
    highlighted_.clear();
    overlay_->removeChildren(0, overlay_->getNumChildren());
}

void SceneView::setSelectedEntity(const QString& entityId) {
    if (entityId == selected_) return;
    selected_ = entityId;
    refreshSelection();
    emit selectionChanged(selected_);
}

void SceneView::refreshSelection() {
    clearHighlight();
    if (!selected_.isEmpty()) {
        FindEntity find(selected_.toStdString());
        content_->accept(find);
        osg::BoundingBox world;
        for (osg::Node* node : find.found) {
            node->getOrCreateStateSet()->setAttributeAndModes(
                highlight_.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
            highlighted_.emplace_back(node);
            osg::ComputeBoundsVisitor bounds;
            node->accept(bounds);
            const osg::BoundingBox local = bounds.getBoundingBox();
            if (!local.valid()) continue;
            const osg::NodePathList paths = node->getParentalNodePaths();
            // The bounds visitor already applied the node's own transform; add its parents'.
            osg::NodePath path = paths.empty() ? osg::NodePath{} : paths.front();
            if (!path.empty()) path.pop_back();
            const osg::Matrix toWorld = osg::computeLocalToWorld(path);
            for (unsigned i = 0; i < 8; ++i) world.expandBy(local.corner(i) * toWorld);
        }
        if (world.valid()) {
            overlay_->addChild(makeBoundsOutline(world, osg::Vec4(1.f, 0.85f, 0.2f, 1.f)));
        }
    }
    requestFrame();
}

void SceneView::syncCamera() const {
    auto* camera = viewer_->getCamera();
    camera->setViewMatrix(orbit_->getInverseMatrix());
}

QString SceneView::entityAt(const QPoint& widgetPos) const {
    syncCamera();
    auto* camera = viewer_->getCamera();
    const double x = widgetPos.x() * scale();
    // OSG's window coordinates start at the bottom left.
    const double y = (height() - widgetPos.y()) * scale();
    // A ray through the pixel in world coordinates, intersected with the content only (not the
    // grid, axes or selection overlay).
    const osg::Matrixd vpw = camera->getViewMatrix() * camera->getProjectionMatrix() *
                             camera->getViewport()->computeWindowMatrix();
    const osg::Matrixd inverse = osg::Matrixd::inverse(vpw);
    const osg::Vec3d nearPoint = osg::Vec3d(x, y, 0.0) * inverse;
    const osg::Vec3d farPoint = osg::Vec3d(x, y, 1.0) * inverse;
    osg::ref_ptr<osgUtil::LineSegmentIntersector> picker =
        new osgUtil::LineSegmentIntersector(osgUtil::Intersector::MODEL, nearPoint, farPoint);
    osgUtil::IntersectionVisitor visitor(picker.get());
    content_->accept(visitor);
    if (!picker->containsIntersections()) return {};
    for (const auto& hit : picker->getIntersections()) {
        const std::string id = hbf::gui::entityOf(hit.nodePath);
        if (!id.empty()) return QString::fromStdString(id);
    }
    return {};
}

QPointF SceneView::project(const osg::Vec3d& world) const {
    syncCamera();
    auto* camera = viewer_->getCamera();
    const osg::Matrixd m = camera->getViewMatrix() * camera->getProjectionMatrix() *
                           camera->getViewport()->computeWindowMatrix();
    const osg::Vec3d w = world * m;
    return {w.x() / scale(), height() - w.y() / scale()};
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
    orbit_->setTransformation(osg::Vec3d(centre) + dir * distance, osg::Vec3d(centre),
                              osg::Vec3d(0, 0, 1));
    orbit_->setHomePosition(osg::Vec3d(centre) + dir * distance, osg::Vec3d(centre),
                            osg::Vec3d(0, 0, 1));
    requestFrame();
}

void SceneView::setGridVisible(bool visible) {
    grid_->setNodeMask(visible ? ~0u : 0u);
    requestFrame();
}

void SceneView::setAxesVisible(bool visible) {
    axes_->setNodeMask(visible ? ~0u : 0u);
    requestFrame();
}

double SceneView::scale() const {
    return devicePixelRatioF();
}

osgGA::EventQueue* SceneView::eventQueue() const {
    return window_->getEventQueue();
}

void SceneView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    const int pw = static_cast<int>(width() * scale());
    const int ph = static_cast<int>(height() * scale());
    eventQueue()->windowResize(0, 0, pw, ph);
    window_->resized(0, 0, pw, ph);
    auto* camera = viewer_->getCamera();
    camera->setViewport(0, 0, pw, ph);
    camera->setProjectionMatrixAsPerspective(40.0, ph > 0 ? double(pw) / ph : 1.0, 0.01, 100.0);
    requestFrame();
}

int SceneView::osgButton(Qt::MouseButton button, Qt::KeyboardModifiers mods) const {
    switch (button) {
        case Qt::LeftButton:
            return (mods & Qt::ShiftModifier) ? 2 : 1;
        case Qt::MiddleButton:
            return 2;
        case Qt::RightButton:
            return 3;
        default:
            return 0;
    }
}

bool SceneView::pointOnPlane(const QPointF& widgetPos, double planeZ, osg::Vec3d& out) const {
    syncCamera();
    auto* camera = viewer_->getCamera();
    const double x = widgetPos.x() * scale();
    const double y = (height() - widgetPos.y()) * scale();
    const osg::Matrixd inverse =
        osg::Matrixd::inverse(camera->getViewMatrix() * camera->getProjectionMatrix() *
                              camera->getViewport()->computeWindowMatrix());
    const osg::Vec3d a = osg::Vec3d(x, y, 0.0) * inverse;
    const osg::Vec3d b = osg::Vec3d(x, y, 1.0) * inverse;
    const double dz = b.z() - a.z();
    if (std::abs(dz) < 1e-12) return false;  // looking along the plane
    const double t = (planeZ - a.z()) / dz;
    if (t < 0) return false;  // the plane is behind the camera
    out = a + (b - a) * t;
    return true;
}

bool SceneView::beginDrag(QMouseEvent* event) {
    if (!dragEnabled_ || event->button() != Qt::LeftButton ||
        (event->modifiers() & Qt::ShiftModifier))
        return false;
    if (selected_.isEmpty() || !selected_.startsWith(QStringLiteral("object/"))) return false;
    if (entityAt(event->position().toPoint()) != selected_) return false;
    FindEntity find(selected_.toStdString());
    content_->accept(find);
    osg::MatrixTransform* node = find.found.empty() ? nullptr
                                 : find.found.front()->asTransform()
                                     ? find.found.front()->asTransform()->asMatrixTransform()
                                     : nullptr;
    if (!node) return false;
    dragNode_ = node;
    dragStart_ = node->getMatrix();
    dragEntity_ = selected_;
    dragStartPos_ = event->position();
    dragMoved_ = false;
    drag_ = (event->modifiers() & Qt::ControlModifier) ? Drag::Turn : Drag::Move;
    if (drag_ == Drag::Move &&
        !pointOnPlane(event->position(), dragStart_.getTrans().z(), dragStartHit_)) {
        drag_ = Drag::None;
        return false;
    }
    return true;
}

void SceneView::continueDrag(QMouseEvent* event) {
    osg::ref_ptr<osg::MatrixTransform> node;
    if (!dragNode_.lock(node)) {
        drag_ = Drag::None;
        return;
    }
    if ((event->position() - dragStartPos_).manhattanLength() > 4) dragMoved_ = true;
    if (!dragMoved_) return;
    const osg::Vec3d origin = dragStart_.getTrans();
    if (drag_ == Drag::Move) {
        osg::Vec3d hit;
        if (!pointOnPlane(event->position(), origin.z(), hit)) return;
        const osg::Vec3d d = hit - dragStartHit_;
        osg::Matrixd m = dragStart_ * osg::Matrixd::translate(d.x(), d.y(), 0.0);
        if (dragClamp_) m = toOsg(dragClamp_(dragEntity_, toEigen(m)));
        node->setMatrix(m);
    } else {
        // Half a degree per pixel, right turns counter-clockwise seen from above.
        const double angle =
            osg::DegreesToRadians(0.5 * (event->position().x() - dragStartPos_.x()));
        node->setMatrix(dragStart_ * osg::Matrixd::translate(-origin) *
                        osg::Matrixd::rotate(angle, osg::Vec3d(0, 0, 1)) *
                        osg::Matrixd::translate(origin));
    }
    requestFrame();
}

void SceneView::endDrag(QMouseEvent* event) {
    continueDrag(event);
    const Drag was = drag_;
    drag_ = Drag::None;
    osg::ref_ptr<osg::MatrixTransform> node;
    if (was == Drag::None || !dragMoved_ || !dragNode_.lock(node)) return;
    emit objectDragged(dragEntity_, toEigen(node->getMatrix()));
}

void SceneView::mousePressEvent(QMouseEvent* event) {
    if (beginDrag(event)) {
        pressed_ = false;
        return;  // the camera stays where it is
    }
    if (event->button() == Qt::LeftButton) {
        pressed_ = true;
        pressPos_ = event->position().toPoint();
    }
    const QPointF p = event->position() * scale();
    eventQueue()->mouseButtonPress(p.x(), p.y(), osgButton(event->button(), event->modifiers()));
    requestFrame();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
    if (drag_ != Drag::None && event->button() == Qt::LeftButton) {
        endDrag(event);
        requestFrame();
        return;
    }
    const QPointF p = event->position() * scale();
    eventQueue()->mouseButtonRelease(p.x(), p.y(), osgButton(event->button(), event->modifiers()));
    if (event->button() == Qt::LeftButton && pressed_) {
        pressed_ = false;
        // A press and release within a few pixels is a click (select); more is an orbit drag.
        if ((event->position().toPoint() - pressPos_).manhattanLength() <= 4) {
            emit entityClicked(entityAt(event->position().toPoint()), event->modifiers());
        }
    }
    requestFrame();
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
    if (drag_ != Drag::None) {
        continueDrag(event);
        return;
    }
    const QPointF p = event->position() * scale();
    eventQueue()->mouseMotion(p.x(), p.y());
    requestFrame();
}

void SceneView::mouseDoubleClickEvent(QMouseEvent* event) {
    const QPointF p = event->position() * scale();
    eventQueue()->mouseDoubleButtonPress(p.x(), p.y(),
                                         osgButton(event->button(), event->modifiers()));
    requestFrame();
}

double SceneView::cameraDistance() const {
    return orbit_->getDistance();
}

void SceneView::wheelEvent(QWheelEvent* event) {
    const int dy = event->angleDelta().y();
    if (dy == 0) return;
    // OSG's orbit manipulator moves the eye away on SCROLL_UP; a wheel turned forward (dy > 0)
    // zooms in unless inverted.
    const bool zoomIn = (dy > 0) != wheelInverted_;
    eventQueue()->mouseScroll(zoomIn ? osgGA::GUIEventAdapter::SCROLL_DOWN
                                     : osgGA::GUIEventAdapter::SCROLL_UP);
    requestFrame();
}

void SceneView::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_F || event->key() == Qt::Key_Home) {
        fitToScene();
        return;
    }
    QWidget::keyPressEvent(event);
}

void SceneView::keyReleaseEvent(QKeyEvent* event) {
    QWidget::keyReleaseEvent(event);
}

}  // namespace hbf::gui
