#pragma once

#include "LogPanel.h"

#include <QFutureWatcher>
#include <QHash>
#include <QImage>
#include <QKeySequence>
#include <QMainWindow>
#include <QMessageBox>
#include <QString>

#include <functional>
#include <memory>

class QAction;
class QDialog;
class QDockWidget;
class QLabel;
class QListView;
class QMenu;
class QTableView;
class QTreeView;
class QUndoGroup;

namespace hbf::blocksworld {
struct BlocksWorldSpec;
}

namespace hbf::scene {
struct Scene;
}

namespace hbf::gui {

class ApproximatePlanModel;
class Autosave;
class BackwardSearchPanel;
class BenchmarkPanel;
class ForwardSearchModel;
class GhostController;
class GoalsPanel;
class PlanPanel;
class PlannerPanel;
class PropertiesPanel;
class RecentFiles;
class SceneDocument;
class SceneRenderer;
class SceneTreeModel;
class SceneView;
struct SceneLoadResult;

// The workbench window: the 3D view in the centre, the docks around it (docs/gui.md), the
// window-level actions, menus, toolbar and status bar. Dock layout and window geometry are saved
// to the settings on close and restored on construction (Settings.h).
class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    // Bumped whenever the set of docks changes, so that an old saved layout is ignored.
    static constexpr int kLayoutVersion = 2;
    // The default layout (px): the side columns' widths, the heights of the Scene tree, the
    // Planner dock and the bottom tabs; the padding of a table cell sized to its content.
    static constexpr int kLeftColumnWidth = 240;
    static constexpr int kRightColumnWidth = 430;
    static constexpr int kSceneTreeHeight = 260;
    static constexpr int kPlannerHeight = 370;
    static constexpr int kBottomHeight = 230;
    static constexpr int kCellPadding = 14;

    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    SceneView* sceneView() const { return view_; }
    // The window as it looks, the 3D view included (QWidget::grab() leaves out the view's native
    // OpenGL window): --screenshot and tests.
    QImage screenshot();
    // Shows the given scene file's name in the title (openFile() calls it; so can a caller that
    // names the window after a file without loading it).
    void setScenePath(const QString& path);
    QString scenePath() const { return scenePath_; }

    // The open scene; never null (a new window holds an untitled default scene).
    SceneDocument* document() const { return document_; }
    SceneTreeModel* sceneTreeModel() const { return treeModel_; }
    QTreeView* sceneTree() const { return tree_; }
    PropertiesPanel* propertiesPanel() const { return properties_; }
    Autosave* autosave() const { return autosave_; }
    PlannerPanel* plannerPanel() const { return planner_; }
    BackwardSearchPanel* backwardSearchPanel() const { return backward_; }
    GhostController* ghostController() const { return ghosts_; }
    GoalsPanel* goalsPanel() const { return goals_; }
    PlanPanel* planPanel() const { return plan_; }
    BenchmarkPanel* benchmarkPanel() const { return bench_; }

    // Reads a scene file in the background and shows it when read (documentOpened), or shows its
    // error (file:line:column: field: message) and keeps the current scene (openFailed). Asks
    // first when the current scene has unsaved changes. Returns false when the user cancelled.
    bool openFile(const QString& path);
    // An untitled copy of a scene file (File > New From Example).
    bool openCopy(const QString& path);
    bool newScene();
    // Reads a plan file of the open scene into the Plan dock (File > Open Plan), checked against
    // the scene file's hash while the scene is unmodified. False, with the reason shown, when the
    // plan does not fit.
    bool openPlan(const QString& path);
    // Saves to the document's file, or asks for one. False when it failed or was cancelled.
    bool save();
    bool saveAs();
    bool saveTo(const QString& path);
    // Offers the autosaved copies of sessions that ended without saving (called at start-up).
    void offerRecovery();
    // Installs a document recovered from an autosave.
    void adoptDocument(SceneDocument* document);

    // The questions the window asks (tests replace them; defaults are message boxes).
    struct Prompts {
        // Unsaved changes in `name`: Save, Discard or Cancel.
        std::function<QMessageBox::StandardButton(const QString& name)> unsavedChanges;
        std::function<void(const QString& title, const QString& text)> error;
        // Recover the autosaved copy described by `text`?
        std::function<bool(const QString& text)> recover;
        // A file name to save to ("" cancels).
        std::function<QString()> saveFileName;
    };
    void setPrompts(Prompts prompts);
    // True when there is nothing unsaved, or the user saved or discarded it.
    bool maybeSave();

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

    // One document, one run: what the run-derived docks (Planner, Backward search, Approximate
    // plan, Forward search, Plan, and the ghosts) and the Benchmark dock show belongs to the open
    // document. Opening another scene clears them; an edit after a run marks them stale, with a
    // banner in each ("from the scene before your last edit"), until the next run or an undo back.
    bool runIsStale() const { return runStale_; }
    bool trialsAreStale() const { return trialsStale_; }
    // The Help menu's dialogs (non-modal, kept; returned for tests).
    QDialog* showUserGuide();
    QDialog* showShortcuts();
    // How the status bar names an entity: "object B", "goal 2 (A in region target)", "the robot".
    QString describeEntity(const QString& entity) const;

    // Writes the dock layout and geometry to the settings (also done on close).
    void saveLayout() const;
    // Puts every dock back where a fresh install has it.
    void resetLayout();

  signals:
    void documentOpened(const QString& path);
    void openFailed(const QString& path, const QString& message);

  protected:
    void closeEvent(QCloseEvent* event) override;
    // The first show sizes the docks (unless a saved layout was restored): resizeDocks() before
    // the window is laid out is scaled away.
    void showEvent(QShowEvent* event) override;
    // Undo and Redo reach the document from a focused spin box (its typed value committed first).
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    // The docks (MainWindowDocks.cpp), one function per dock.
    QDockWidget* addDock(const QString& title, const QString& objectName, QWidget* content,
                         Qt::DockWidgetArea area);
    void createDocks();
    void createSceneDock();
    void createPlannerDock();
    void createSearchDocks();
    void createBackwardSearchDock();
    void createApproximatePlanDock();
    void createForwardSearchDock();
    void createPlanDock();
    void arrangeDocks();
    void sizeDocks();
    // A dock's content under a banner that says when it shows a stale run (MainWindowRun.cpp).
    QWidget* withBanner(QWidget* content, bool trials);
    void forgetRun();
    void updateStaleness();
    void connectRunOwnership();
    void commitFocusedField();

    // The menus and the toolbar (MainWindowActions.cpp), one function per menu.
    QAction* makeAction(const QString& text, const QString& objectName,
                        const QKeySequence& key = {});
    void createActions();
    void createFileMenu();
    void createEditMenu();
    void createPlannerMenu();
    void createViewMenu();
    void createHelpMenu();
    void createToolBar();
    void renameSelection();
    void deleteSelection();

    // The file commands (MainWindowFiles.cpp).
    void installDefaultPrompts();
    void chooseAndOpenFile();
    void chooseAndOpenPlan();
    void fillExamplesMenu(QMenu* examples);
    void openRecent(QAction* action);
    void rebuildRecentMenu();
    void startLoading(const QString& path, bool asCopy);
    void finishLoading();
    void showBlocksworldProblem(const blocksworld::BlocksWorldSpec& spec, const QString& path);

    void setDocument(SceneDocument* document);
    void rebuildView();
    void updateTitle();
    void updatePlannerProblem();
    // The initial-state checks of the document's scene (manipulation::checkInitialState), after
    // every edit: the Scene tree marks the bodies named, the status bar counts them, the Log
    // gets each new one once. A run started on a scene with an error says so first.
    void checkScene();
    void warnIfSceneHasErrors();
    void updateEditActions();
    void showError(const QString& title, const QString& text);
    void restoreLayout();

    SceneView* view_ = nullptr;
    LogPanel* log_ = nullptr;
    RecentFiles* recent_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* docksMenu_ = nullptr;
    QLabel* plannerStatus_ = nullptr;
    QLabel* ghostLegend_ = nullptr;
    QLabel* sceneCheck_ = nullptr;
    QStringList sceneFindings_;  // "error: ..." / "warning: ...", as last checked
    QLabel* approximateCaption_ = nullptr;
    QList<QLabel*> runBanners_, trialBanners_;
    // The scene of the run the docks show (null: none, or a problem without a scene).
    std::shared_ptr<const scene::Scene> shownRunScene_;
    bool runStale_ = false;
    bool trialsStale_ = false;
    QDialog* guide_ = nullptr;
    QDialog* shortcuts_ = nullptr;
    QHash<QString, QDockWidget*> docks_;
    QList<QDockWidget*> dockOrder_;
    QByteArray defaultLayout_;
    QString scenePath_;
    SceneDocument* document_ = nullptr;
    std::unique_ptr<SceneRenderer> renderer_;
    SceneTreeModel* treeModel_ = nullptr;
    QTreeView* tree_ = nullptr;
    PropertiesPanel* properties_ = nullptr;
    Autosave* autosave_ = nullptr;
    PlannerPanel* planner_ = nullptr;
    BackwardSearchPanel* backward_ = nullptr;
    GhostController* ghosts_ = nullptr;
    GoalsPanel* goals_ = nullptr;
    PlanPanel* plan_ = nullptr;
    BenchmarkPanel* bench_ = nullptr;
    ApproximatePlanModel* approximateModel_ = nullptr;
    QListView* approximateList_ = nullptr;
    ForwardSearchModel* forwardModel_ = nullptr;
    QTableView* forwardTable_ = nullptr;
    // The document's file and whether it was saved, when the current run started (plan export).
    QString runScenePath_;
    bool runSceneUnmodified_ = false;
    QUndoGroup* undoGroup_ = nullptr;
    Prompts prompts_;
    QFutureWatcher<SceneLoadResult>* loader_ = nullptr;
    QString loadingPath_;
    bool loadingAsCopy_ = false;
    bool fitOnNextBuild_ = true;
    bool sizeDocksOnShow_ = true;
};

}  // namespace hbf::gui
