#pragma once

#include <QImage>
#include <QString>
#include <QStringList>
#include <QSurfaceFormat>
#include <QWidget>

#include <functional>
#include <vector>

#include <Eigen/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/observer_ptr>
#include <osg/ref_ptr>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

class QOffscreenSurface;
class QOpenGLContext;

namespace osgGA {
class OrbitManipulator;
}

namespace hbf::gui {

// The 3D view: an OpenSceneGraph viewer (single-threaded, osgViewer::GraphicsWindowEmbedded)
// drawing into its own native OpenGL window, embedded with QWidget::createWindowContainer — not a
// QOpenGLWidget, which would make Qt composite the whole main window through OpenGL on every
// repaint of any widget (docs/gui.md, "Measured responsiveness"). The GL window is transparent for
// input, so mouse and keys reach this widget as usual and are forwarded to OSG's event queue; an
// orbit camera turns with the left button, pans with the middle (or shift+left), zooms with the
// wheel or right. Frames are drawn on demand (requestFrame()), at most one per window-system
// update request, never in a busy loop.
class SceneView : public QWidget {
    Q_OBJECT
  public:
    explicit SceneView(QWidget* parent = nullptr);
    ~SceneView() override;

    // Root of the user's content; the grid and axes are kept separately.
    osg::Group* contentRoot() const { return content_.get(); }
    void setContent(osg::ref_ptr<osg::Node> node);
    // A layer drawn over the content that clicks do not pick and setContent() keeps (the search
    // ghosts, GhostLayer.h). Call update() after changing it.
    void addLayer(osg::ref_ptr<osg::Node> node);
    void removeLayer(osg::Node* node);
    // Content entities whose id starts with one of these prefixes ("robot", "object/") are not
    // drawn nor picked, until the list changes; kept across setContent(). Plan playback uses it to
    // replace the static robot and objects with its moving ones.
    void setHiddenEntityPrefixes(const QStringList& prefixes);
    QStringList hiddenEntityPrefixes() const { return hidden_; }

    // Aim the camera so that the whole content is in view.
    void fitToScene();
    // The wheel zooms in when turned forward (away from the user), as in most 3D tools;
    // inverted, it zooms out (View > Invert Wheel Zoom, kept in the settings).
    void setWheelZoomInverted(bool inverted) { wheelInverted_ = inverted; }
    bool wheelZoomInverted() const { return wheelInverted_; }
    // The orbit camera's distance to its centre (m), as of the last frame drawn.
    double cameraDistance() const;
    void setGridVisible(bool visible);
    void setAxesVisible(bool visible);

    // Schedules one frame (several requests before it is drawn make one frame).
    void requestFrame();
    // Draws a frame into an offscreen framebuffer of the view's size and returns it (tests, frame
    // export, screenshots: the GL window is not part of QWidget::grab()).
    QImage grabFramebuffer();

    // Number of frames rendered so far (tests and the frame-time monitor read it).
    quint64 framesRendered() const { return frames_; }
    // The longest time one frame took to draw since the last reset, in ms (software GL under Xvfb
    // is slow; this separates drawing from other stalls of the event loop).
    double worstFrameMs() const { return worstFrameMs_; }
    void resetFrameTimes() { worstFrameMs_ = 0; }

    // The entity (SceneGraph.h tagEntity) drawn at this widget position, nearest first; "" for
    // none. Uses the camera as it is now, whether or not a frame has been drawn since it moved.
    QString entityAt(const QPoint& widgetPos) const;
    // Where a world point lands in widget coordinates (tests click there).
    QPointF project(const osg::Vec3d& world) const;

    QString selectedEntity() const { return selected_; }

    // 3D editing: with it on, a left drag that starts on the selected object moves it along its
    // supporting surface (its height stays), a Ctrl+left drag turns it about the vertical axis
    // through its origin. The view moves the object's drawing while dragging and reports the
    // final pose once, on release (objectDragged); the document makes it an undoable edit.
    void setObjectDragEnabled(bool enabled) { dragEnabled_ = enabled; }
    // Where a drag may put the object (SceneDocument::clampToSupport: it stays on the surface it
    // rests on); without one a drag goes wherever the mouse goes.
    using DragClamp = std::function<Eigen::Isometry3d(const QString&, const Eigen::Isometry3d&)>;
    void setDragClamp(DragClamp clamp) { dragClamp_ = std::move(clamp); }
    bool isDragging() const { return drag_ != Drag::None; }

  public slots:
    // Highlights the entity's nodes (and draws their bounds); "" clears. Emits selectionChanged
    // when the selection actually changes.
    void setSelectedEntity(const QString& entityId);
    // Re-applies the highlight after the content was rebuilt.
    void refreshSelection();

  signals:
    void frameRendered();
    // A left click (press and release without dragging) on the view; entityId is "" on empty space.
    void entityClicked(const QString& entityId, Qt::KeyboardModifiers modifiers);
    void selectionChanged(const QString& entityId);
    // A drag of `entityId` ended with the object at `pose` (world, metres and radians).
    void objectDragged(const QString& entityId, const Eigen::Isometry3d& pose);

  protected:
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

  private:
    class Surface;
    friend class Surface;
    // Makes the GL context current on the window (or an offscreen surface before the window
    // exists); false when there is no OpenGL.
    bool makeCurrent();
    // The format of the live view's window: the default one, without multisampling on a
    // software rasterizer.
    static QSurfaceFormat liveFormat();
    // Draws the pending frame on the window and swaps (the window's update request).
    void renderNow();
    void drawFrame(unsigned fbo);
    osgGA::EventQueue* eventQueue() const;
    void syncCamera() const;
    void clearHighlight();
    void applyHidden();
    int osgButton(Qt::MouseButton button, Qt::KeyboardModifiers mods) const;
    double scale() const;
    // The world point under a widget position on the horizontal plane z = height.
    bool pointOnPlane(const QPointF& widgetPos, double planeZ, osg::Vec3d& out) const;
    bool beginDrag(QMouseEvent* event);
    void continueDrag(QMouseEvent* event);
    void endDrag(QMouseEvent* event);

    enum class Drag { None, Move, Turn };
    bool dragEnabled_ = false;
    DragClamp dragClamp_;
    Drag drag_ = Drag::None;
    QString dragEntity_;
    osg::observer_ptr<osg::MatrixTransform> dragNode_;
    osg::Matrixd dragStart_;
    osg::Vec3d dragStartHit_;
    QPointF dragStartPos_;
    bool dragMoved_ = false;

    Surface* surface_ = nullptr;
    QWidget* container_ = nullptr;
    QOpenGLContext* context_ = nullptr;
    QOffscreenSurface* offscreen_ = nullptr;
    bool framePending_ = false;
    osg::ref_ptr<osgViewer::Viewer> viewer_;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
    osg::ref_ptr<osg::Group> root_;
    osg::ref_ptr<osg::Group> content_;
    osg::ref_ptr<osg::Node> grid_;
    osg::ref_ptr<osg::Node> axes_;
    osg::ref_ptr<osgGA::OrbitManipulator> orbit_;
    osg::ref_ptr<osg::Group> overlay_;  // selection bounds, drawn over the content
    osg::ref_ptr<osg::StateAttribute> highlight_;
    std::vector<osg::observer_ptr<osg::Node>> highlighted_;
    QString selected_;
    QStringList hidden_;
    QPoint pressPos_;
    bool pressed_ = false;
    bool wheelInverted_ = false;
    quint64 frames_ = 0;
    double worstFrameMs_ = 0;
};

}  // namespace hbf::gui
