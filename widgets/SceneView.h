#pragma once

#include <QOpenGLWidget>

#include <osg/Group>
#include <osg/ref_ptr>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

namespace osgGA {
class OrbitManipulator;
}

namespace hbf::gui {

// The 3D view: an OpenSceneGraph viewer embedded in a QOpenGLWidget (single-threaded viewer,
// osgViewer::GraphicsWindowEmbedded). Qt input is forwarded to OSG's event queue; an orbit camera
// turns with the left button, pans with the middle (or shift+left), zooms with the wheel or right.
// Frames are drawn on demand (update()), never in a busy loop.
class SceneView : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit SceneView(QWidget* parent = nullptr);
    ~SceneView() override;

    // Root of the user's content; the grid and axes are kept separately.
    osg::Group* contentRoot() const { return content_.get(); }
    void setContent(osg::ref_ptr<osg::Node> node);

    // Aim the camera so that the whole content is in view.
    void fitToScene();
    void setGridVisible(bool visible);
    void setAxesVisible(bool visible);

    // Number of frames rendered so far (tests and the frame-time monitor read it).
    quint64 framesRendered() const { return frames_; }

signals:
    void frameRendered();

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

private:
    osgGA::EventQueue* eventQueue() const;
    int osgButton(Qt::MouseButton button, Qt::KeyboardModifiers mods) const;
    double scale() const;

    osg::ref_ptr<osgViewer::Viewer> viewer_;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
    osg::ref_ptr<osg::Group> root_;
    osg::ref_ptr<osg::Group> content_;
    osg::ref_ptr<osg::Node> grid_;
    osg::ref_ptr<osg::Node> axes_;
    osg::ref_ptr<osgGA::OrbitManipulator> orbit_;
    quint64 frames_ = 0;
};

}  // namespace hbf::gui
