#pragma once

#include "planner/model/Control.h"
#include "planner/model/PlannerOptions.h"
#include "planner/model/Problem.h"
#include "planner/Result.h"
#include "planner/events/SearchEvent.h"
#include "planner/events/SearchStatistics.h"

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace hbf::gui {

// Runs the HBF planner off the GUI thread (docs/architecture.md). A worker object lives in its own
// QThread and calls Planner::solve; the problem is built there by a factory that captured an
// immutable copy of what to plan, so editing the open scene never races a run. The planner's
// SearchObserver events are appended to a locked batch on the planner thread; the GUI thread takes
// the batch every 50 ms (eventsReady), and at once whenever the planner blocks in a gate (a pause
// or the end of a step), so models change only on the GUI thread, the pause state cannot strand a
// half-sent batch, and the docks show a step as soon as it is done. Pause, resume, steps and cancel
// go to core's Control; the elapsed time is Control's clock, which stands still while paused.
//
// statistics() follows the event stream: the planner's StatisticsUpdate (sent after each expansion)
// plus what the events since then added (sampler calls, samples, graph nodes and edges), so a
// sampler step shows in the counts before its expansion ends, and the counts agree with the
// Backward search dock's.
class PlannerRunner : public QObject {
    Q_OBJECT
public:
    enum class RunState { Idle, Running, Paused, Finished };
    using ProblemFactory = std::function<std::unique_ptr<planner::Problem>()>;

    static constexpr int kBatchIntervalMs = 50;

    explicit PlannerRunner(QObject* parent = nullptr);
    // Cancels a run and joins its thread (requestInterruption, quit, wait — never terminate).
    ~PlannerRunner() override;

    // How a run starts: running, paused, or paused with a first step asked for (before the planner
    // thread starts, so the step cannot miss the run's first gate).
    enum class Start { Running, Paused, StepExpansion, StepSamplerCall };

    // Starts a run; false when one is already going. The factory runs on the planner thread.
    bool start(ProblemFactory factory, const planner::PlannerOptions& options, double timeLimitSeconds,
               std::int64_t iterationLimit, Start how = Start::Running);
    void pause();
    void resume();
    void stepExpansion();
    void stepSamplerCall();
    void cancel();
    // Forgets the last run's statistics (another scene was opened); nothing while a run is active.
    void clear();
    // Blocks until the run ends (tests, and the window's close); true when it ended in time.
    bool waitForFinished(int milliseconds);

    RunState state() const { return state_; }
    bool isActive() const { return state_ == RunState::Running || state_ == RunState::Paused; }
    const planner::SearchStatistics& statistics() const { return stats_; }
    double bestH() const { return bestH_; }
    double elapsedSeconds() const;
    // Events delivered so far in this run (eventsReady batches summed).
    std::int64_t eventCount() const { return events_; }
    // The largest gap between two batch deliveries seen while the run was active, in ms: a
    // measure of how long the GUI event loop stalled during the run.
    double worstBatchGapMs() const { return worstGapMs_; }

signals:
    // A run began: views of the previous run's events should clear.
    void started();
    void eventsReady(const std::vector<planner::SearchEvent>& events);
    void statisticsChanged();
    void stateChanged(hbf::gui::PlannerRunner::RunState state);
    // The planner blocked in a gate and every event before the block has been delivered.
    void plannerBlocked();
    void finished(const planner::Result& result);

private:
    class Worker;
    void flush();
    void onPlannerBlocked();
    void count(const planner::SearchEvent& event);
    void onFinished(std::shared_ptr<const planner::Result> result);
    void setState(RunState state);

    QThread thread_;
    Worker* worker_ = nullptr;
    std::shared_ptr<planner::Control> control_;
    QTimer flushTimer_;
    QElapsedTimer sinceFlush_;
    std::mutex mutex_;
    std::vector<planner::SearchEvent> pending_;
    RunState state_ = RunState::Idle;
    planner::SearchStatistics stats_;
    double bestH_ = planner::kInfinity;
    std::int64_t events_ = 0;
    double worstGapMs_ = 0;
    bool waiting_ = false;
};

}  // namespace hbf::gui

Q_DECLARE_METATYPE(hbf::planner::Result)
