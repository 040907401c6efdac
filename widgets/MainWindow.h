#pragma once

#include <QMainWindow>
#include <QString>

namespace hbf::gui {

class SceneView;

// The workbench window: the 3D view in the centre. Docks (scene, planner, search views) are added
// by the workbench issue (docs/gui.md); this class owns the window-level actions.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    SceneView* sceneView() const { return view_; }
    // Shows the given scene file's name in the title (the file itself is loaded by the document layer).
    void setScenePath(const QString& path);

private:
    void createActions();

    SceneView* view_ = nullptr;
    QString scenePath_;
};

}  // namespace hbf::gui
