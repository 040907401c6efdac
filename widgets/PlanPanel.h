#pragma once

#include "PlanAnimation.h"
#include "PlannerRunner.h"
#include "SceneView.h"
#include "manipulation/TabletopProblem.h"
#include "planio/ActionWords.h"
#include "planner/model/PlannerOptions.h"
#include "planner/Result.h"
#include "scene/Scene.h"

#include <QElapsedTimer>
#include <QImage>
#include <QPointer>
#include <QSize>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <memory>

class QComboBox;
class QHBoxLayout;
class QLabel;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QSlider;
class QSpinBox;

namespace hbf::gui {

class SceneView;

// Where an exported plan says it comes from (planio::PlanOrigin, from the GUI's side).
struct PlanSource {
    QString scenePath;  // the scene file, "" for an untitled scene
    bool sceneUnmodified =
        false;  // the run planned exactly the file's bytes (the hash is meaningful)
    double timeLimitSeconds = 0;
    std::int64_t iterationLimit = 0;
    planner::PlannerOptions options;
    // Rebuilds the run's problem (blocksworld export; tabletop export builds it from the scene).
    PlannerRunner::ProblemFactory factory;
};

// The Plan dock: the final plan as a list of actions in words (planio::describePlan: "Push B 18 cm
// towards +y", "Pick A (top grasp)"), the selected action's raw name and values in a details pane
// and in the list's tooltips, and a timeline — play, pause, step to the next
// action, scrub, speed — that plays it in the 3D view: the robot follows its trajectories, a held
// object follows the hand, a pushed object slides (PlanAnimation). While it plays (or after a
// scrub) the view shows the run's scene with the playback's robot and objects instead of the
// document's; Stop, an edit or a new run returns to the document. Export writes the plan file
// (planio::exportPlan + savePlan, docs/plan-format.md) and the animation as numbered PNG frames.
class PlanPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kTickMs = 33;  // playback timer (about 30 frames per second)

    explicit PlanPanel(SceneView* view, QWidget* parent = nullptr);
    ~PlanPanel() override;

    // A run ended: its plan (or why there is none). `scene` is the run's scene (null for a
    // blocksworld problem, which is listed but not animated).
    void setResult(const planner::Result& result, std::shared_ptr<const scene::Scene> scene,
                   PlanSource source);
    // A plan from elsewhere (a plan file): listed (in `words`, when given) and animated; nothing
    // to export.
    void setAnimation(std::unique_ptr<PlanAnimation> animation,
                      std::vector<planio::ActionWords> words = {});
    // The words of a tabletop plan file planned in `scene` (for setAnimation). Throws what the plan
    // reader and the domain builder throw.
    static std::vector<planio::ActionWords> describePlanFile(const scene::Scene& scene,
                                                             const std::string& planFile);
    void clear(const QString& text = {});

    const PlanAnimation* animation() const { return animation_.get(); }
    const planner::Result* result() const { return result_ ? result_.get() : nullptr; }
    QListWidget* list() const { return list_; }
    // The listed plan's actions in words (empty without a plan).
    const std::vector<planio::ActionWords>& words() const { return words_; }
    // The details pane: the raw name and values of the selected action.
    QPlainTextEdit* details() const { return details_; }
    QPushButton* button(const QString& objectName) const;
    QSlider* scrubber() const { return scrub_; }

    double time() const { return time_; }
    double speed() const { return speed_; }
    bool isPlaying() const { return timer_.isActive(); }
    // The playback layer is in the view (the static robot and objects are hidden).
    bool isShowing() const { return showing_; }

    // Writes the plan file of the last run; "" on success, else the message (file and reason).
    QString exportJson(const QString& path);
    // Renders the animation into DIR/frame_00000.png, ... at `fps`, one frame per event-loop turn
    // (the window stays responsive); framesExported reports the end. False (and `error`) when it
    // cannot start: no animation, or the folder cannot be made.
    bool exportFrames(const QString& dir, double fps, QString* error = nullptr);
    bool isExporting() const { return exportTimer_.isActive(); }

  public slots:
    void play();
    void pause();
    void togglePlay();
    // To the start of the next action (the end after the last).
    void stepForward();
    void seek(double seconds);
    void setSpeed(double factor);
    // Back to the document's scene in the view (the timeline keeps its place).
    void stopPlayback();

  signals:
    void timeChanged(double seconds);
    void message(const QString& text);
    void framesExported(int frames, const QString& dir, const QString& error);

  private:
    QHBoxLayout* createPlaybackBar();
    QHBoxLayout* createExportBar();
    void connectPlayback();
    void connectExport();
    void tick();
    void exportTick();
    void showPlayback(bool on);
    void applyFrame();
    void updateControls();
    void fillList(const std::vector<std::string>& names);
    void showDetails(int row);
    std::vector<planio::ActionWords> describeResult();

    QPointer<SceneView> view_;  // the window's view may go first when the window is destroyed
    QListWidget* list_ = nullptr;
    QPlainTextEdit* details_ = nullptr;
    std::vector<planio::ActionWords> words_;
    // The run's tabletop problem rebuilt from its scene (names, templates and world of the plan
    // file and of the words); null for a blocksworld run.
    std::unique_ptr<manipulation::TabletopProblem> resultProblem_;
    QPushButton* play_ = nullptr;
    QPushButton* step_ = nullptr;
    QPushButton* stop_ = nullptr;
    QPushButton* exportJson_ = nullptr;
    QPushButton* exportFrames_ = nullptr;
    QSpinBox* fps_ = nullptr;
    QSlider* scrub_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QTimer timer_;
    QElapsedTimer clock_;
    std::unique_ptr<PlanAnimation> animation_;
    std::unique_ptr<PlaybackLayer> layer_;
    std::unique_ptr<planner::Result> result_;
    std::shared_ptr<const scene::Scene> resultScene_;
    PlanSource source_;
    double time_ = 0;
    double speed_ = 1.0;
    bool showing_ = false;
    // Frame export in progress.
    QTimer exportTimer_;
    QString exportDir_;
    double exportFps_ = 10;
    int exportFrame_ = 0, exportCount_ = 0;
};

}  // namespace hbf::gui
