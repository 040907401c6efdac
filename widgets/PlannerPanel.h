#pragma once

#include "PlannerRunner.h"
#include "SearchHistory.h"
#include "planner/Result.h"
#include "scene/Scene.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLayout;
class QGroupBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace hbf::gui {

class ParamEditor;

// The Planner dock: what will be planned, the planner's settings (search, heuristic, seed, time
// and expansion budgets), Run / Pause / Resume / Step / Step sampler / Cancel, and live
// statistics (elapsed, expansions, states visited, sampler calls, graph size, best h), and the
// History slider: while the run is paused or after it, it scrubs back through the expansions and
// the search docks show the search as it was then (SearchHistory); its right end is the live
// search. The run happens in a PlannerRunner; the panel only reads its batched statistics.
class PlannerPanel : public QWidget {
    Q_OBJECT
  public:
    explicit PlannerPanel(QWidget* parent = nullptr);

    PlannerRunner* runner() const { return runner_; }
    SearchHistory* history() const { return history_; }
    QSlider* historySlider() const { return historySlider_; }
    // Something to plan: a description for the panel and a factory building the problem from an
    // immutable copy (it runs on the planner thread). An empty factory means nothing to plan,
    // with `description` saying why. `scene` is the tabletop snapshot the factory plans (null for
    // a problem without one): the views that draw a run's values take it from runScene().
    void setProblem(const QString& description, PlannerRunner::ProblemFactory factory,
                    std::shared_ptr<const scene::Scene> scene = {});
    // The typed settings an opened scene's planner block carries (search, heuristic, seed, time
    // limit, expansion limit) become the dock's values, as `hbf plan` takes them when its command
    // line gives none (planio::layeredOptions); the others keep theirs. Returns what could not be
    // shown (a seed beyond the seed box's range), one line, or an empty string.
    QString applySceneSettings(const scene::PlannerSettings& settings);
    // The scene of the current (or last) run, fixed when it started; null when it had none.
    std::shared_ptr<const scene::Scene> runScene() const { return runScene_; }
    bool hasProblem() const { return static_cast<bool>(factory_); }
    std::shared_ptr<const scene::Scene> scene() const { return scene_; }  // of the next run
    // The factory and budgets of the current (or last) run, fixed when it started (plan export).
    PlannerRunner::ProblemFactory runFactory() const { return runFactory_; }
    planner::PlannerOptions runOptions() const { return runOptions_; }
    double runTimeLimit() const { return runTimeLimit_; }              // seconds, <= 0 for none
    std::int64_t runIterationLimit() const { return runIterations_; }  // <= 0 for none

    planner::PlannerOptions options() const;
    // The declared parameters of the next run (a collapsible section; its search.* values are in
    // options(), its manip.* values go into the problem the factory builds).
    ParamEditor* paramEditor() const { return params_; }
    QPushButton* button(const QString& objectName) const;
    QString statisticsText() const;

  public slots:
    void run();
    void pauseOrResume();
    void step();
    void stepSampler();
    void cancel();
    // Forgets the last run's outcome and statistics (another scene was opened).
    void clearResult();

  signals:
    // One line for the log / status bar.
    void message(const QString& text);
    void finished(const planner::Result& result);

  private:
    QGroupBox* createSettings();
    QGridLayout* createButtons();
    void reportFinished(const planner::Result& r);
    void updateButtons();
    void startRun(PlannerRunner::Start how);
    void updateStatistics();
    QLayout* createHistory();
    void updateHistory();
    void onHistoryMoved(int value);

    PlannerRunner* runner_ = nullptr;
    SearchHistory* history_ = nullptr;
    PlannerRunner::ProblemFactory factory_;
    std::shared_ptr<const scene::Scene> scene_, runScene_;
    PlannerRunner::ProblemFactory runFactory_;
    planner::PlannerOptions runOptions_;
    double runTimeLimit_ = 0;
    std::int64_t runIterations_ = 0;
    QLabel* problem_ = nullptr;
    QComboBox* search_ = nullptr;
    QComboBox* heuristic_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QDoubleSpinBox* timeLimit_ = nullptr;
    QSpinBox* iterations_ = nullptr;
    QPushButton* run_ = nullptr;
    QPushButton* pause_ = nullptr;
    QPushButton* step_ = nullptr;
    QPushButton* stepSampler_ = nullptr;
    QPushButton* cancel_ = nullptr;
    ParamEditor* params_ = nullptr;
    QSlider* historySlider_ = nullptr;
    QLabel* historyLabel_ = nullptr;
    QPushButton* historyLive_ = nullptr;
    QLabel* stats_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace hbf::gui
