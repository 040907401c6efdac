#pragma once

#include "LogPanel.h"

#include <QHash>
#include <QMainWindow>
#include <QString>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;

namespace hbf::gui {

class RecentFiles;
class SceneView;

// The workbench window: the 3D view in the centre, the docks around it (docs/gui.md), the
// window-level actions, menus, toolbar and status bar. Dock layout and window geometry are saved
// to the settings on close and restored on construction (Settings.h).
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // Bumped whenever the set of docks changes, so that an old saved layout is ignored.
    static constexpr int kLayoutVersion = 1;

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    SceneView* sceneView() const { return view_; }
    // Shows the given scene file's name in the title (the file itself is loaded by the document layer).
    void setScenePath(const QString& path);
    QString scenePath() const { return scenePath_; }

    // The dock with this object name ("sceneDock", "propertiesDock", "goalsDock", "plannerDock",
    // "backwardSearchDock", "approximatePlanDock", "forwardSearchDock", "planDock",
    // "benchmarkDock", "logDock"), or nullptr.
    QDockWidget* dock(const QString& objectName) const { return docks_.value(objectName); }
    QList<QDockWidget*> docks() const;
    // The action with this object name (e.g. "fileOpen", "editUndo", "viewFit"), or nullptr.
    QAction* action(const QString& objectName) const;

    LogPanel* logPanel() const { return log_; }
    void log(LogPanel::Level level, const QString& message);
    RecentFiles* recentFiles() const { return recent_; }

    // Writes the dock layout and geometry to the settings (also done on close).
    void saveLayout() const;
    // Puts every dock back where a fresh install has it.
    void resetLayout();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createDocks();
    void createActions();
    void rebuildRecentMenu();
    void restoreLayout();
    QDockWidget* addDock(const QString& title, const QString& objectName, QWidget* content,
                         Qt::DockWidgetArea area);

    SceneView* view_ = nullptr;
    LogPanel* log_ = nullptr;
    RecentFiles* recent_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* docksMenu_ = nullptr;
    QLabel* plannerStatus_ = nullptr;
    QHash<QString, QDockWidget*> docks_;
    QList<QDockWidget*> dockOrder_;
    QByteArray defaultLayout_;
    QString scenePath_;
};

}  // namespace hbf::gui
