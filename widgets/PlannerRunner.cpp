#include "PlannerRunner.h"

#include "planner/Planner.h"
#include "planner/events/SearchObserver.h"

#include <QEventLoop>

#include <algorithm>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace hbf::gui {

// Lives in the runner's QThread. Its observer callback runs on that thread, inside solve().
class PlannerRunner::Worker : public QObject, public planner::SearchObserver {
public:
    explicit Worker(PlannerRunner* runner) : runner_(runner) {}

    void run(const ProblemFactory& factory, const planner::PlannerOptions& options,
             const std::shared_ptr<planner::Control>& control) {
#ifdef __linux__
        // On a machine with few cores the planner would compete with the GUI thread as an equal;
        // a slightly nicer planner thread lets input and drawing go first (Linux threads have their
        // own nice value; QThread priorities are ignored under SCHED_OTHER).
        setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 5);
#endif
        planner::Result result;
        try {
            std::unique_ptr<planner::Problem> problem = factory();
            planner::Planner planner(options);
            planner.setObserver(this);
            result = planner.solve(*problem, *control);
            // The clock stops here, before the problem and the planner are torn down: the time
            // reported is the time the panel showed last.
            control->stopClock();
            result.stats.timeSeconds = control->elapsedSeconds();
        } catch (const std::exception& e) {
            control->stopClock();
            result.status = planner::PlanStatus::Error;
            result.message = e.what();
            result.stats.timeSeconds = control->elapsedSeconds();
        }
        auto shared = std::make_shared<const planner::Result>(std::move(result));
        PlannerRunner* runner = runner_;
        QMetaObject::invokeMethod(runner, [runner, shared] { runner->onFinished(shared); },
                                  Qt::QueuedConnection);
    }

    void onEvent(const planner::SearchEvent& event) override {
        const std::lock_guard lock(runner_->mutex_);
        runner_->pending_.push_back(event);
    }

private:
    PlannerRunner* runner_;
};

PlannerRunner::PlannerRunner(QObject* parent) : QObject(parent) {
    thread_.setObjectName(QStringLiteral("hbf-planner"));
    worker_ = new Worker(this);
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    thread_.start();
    flushTimer_.setInterval(kBatchIntervalMs);
    connect(&flushTimer_, &QTimer::timeout, this, &PlannerRunner::flush);
}

PlannerRunner::~PlannerRunner() {
    if (control_) control_->cancel();
    thread_.requestInterruption();
    thread_.quit();
    thread_.wait();
}

bool PlannerRunner::start(ProblemFactory factory, const planner::PlannerOptions& options,
                          double timeLimitSeconds, std::int64_t iterationLimit, Start how) {
    if (isActive()) return false;
    control_ = std::make_shared<planner::Control>();
    control_->setTimeLimit(timeLimitSeconds);
    control_->setIterationLimit(iterationLimit);
    const bool startPaused = how != Start::Running;
    if (startPaused) control_->pause();
    if (how == Start::StepExpansion) control_->stepExpansion();
    if (how == Start::StepSamplerCall) control_->stepSamplerCall();
    // Called on the planner thread; the queued call runs on this (GUI) thread. The destructor
    // joins the planner thread before this object goes away.
    control_->setBlockedCallback([this] {
        QMetaObject::invokeMethod(this, &PlannerRunner::onPlannerBlocked, Qt::QueuedConnection);
    });
    {
        const std::lock_guard lock(mutex_);
        pending_.clear();
    }
    stats_ = {};
    bestH_ = planner::kInfinity;
    events_ = 0;
    worstGapMs_ = 0;
    sinceFlush_.start();
    flushTimer_.start();
    emit started();
    setState(startPaused ? RunState::Paused : RunState::Running);
    Worker* worker = worker_;
    auto control = control_;
    QMetaObject::invokeMethod(
        worker, [worker, factory = std::move(factory), options, control] {
            worker->run(factory, options, control);
        },
        Qt::QueuedConnection);
    return true;
}

void PlannerRunner::pause() {
    if (state_ != RunState::Running) return;
    control_->pause();
    setState(RunState::Paused);
}

void PlannerRunner::resume() {
    if (state_ != RunState::Paused) return;
    control_->resume();
    setState(RunState::Running);
}

void PlannerRunner::stepExpansion() {
    if (state_ == RunState::Paused) control_->stepExpansion();
}

void PlannerRunner::stepSamplerCall() {
    if (state_ == RunState::Paused) control_->stepSamplerCall();
}

void PlannerRunner::cancel() {
    if (isActive()) control_->cancel();
}

void PlannerRunner::clear() {
    if (isActive()) return;
    control_.reset();  // the finished run's clock
    stats_ = {};
    bestH_ = planner::kInfinity;
    events_ = 0;
    setState(RunState::Idle);
    emit statisticsChanged();
}

bool PlannerRunner::waitForFinished(int milliseconds) {
    if (!isActive()) return true;
    QEventLoop loop;
    connect(this, &PlannerRunner::finished, &loop, &QEventLoop::quit);
    QTimer::singleShot(milliseconds, &loop, &QEventLoop::quit);
    loop.exec();
    return !isActive();
}

double PlannerRunner::elapsedSeconds() const {
    if (state_ == RunState::Finished) return stats_.timeSeconds;
    return control_ ? control_->elapsedSeconds() : 0.0;
}

void PlannerRunner::flush() {
    if (isActive()) worstGapMs_ = std::max(worstGapMs_, double(sinceFlush_.nsecsElapsed()) / 1e6);
    sinceFlush_.restart();
    std::vector<planner::SearchEvent> batch;
    {
        const std::lock_guard lock(mutex_);
        batch.swap(pending_);
    }
    if (batch.empty()) {
        if (isActive()) emit statisticsChanged();  // the clock moves even when nothing happens
        return;
    }
    for (const planner::SearchEvent& e : batch) count(e);
    events_ += static_cast<std::int64_t>(batch.size());
    emit eventsReady(batch);
    emit statisticsChanged();
}

// The statistics as of this event: the latest snapshot, plus what happened since.
void PlannerRunner::count(const planner::SearchEvent& e) {
    if (const auto* s = std::get_if<planner::StatisticsUpdate>(&e)) {
        stats_ = s->stats;
    } else if (const auto* x = std::get_if<planner::StateExpanded>(&e)) {
        bestH_ = std::min(bestH_, x->h);
    } else if (const auto* c = std::get_if<planner::SamplerCalled>(&e)) {
        ++stats_.samplerCalls;
        stats_.samplesTried += c->stats.tried;
        stats_.samplesAccepted += c->stats.accepted;
    } else if (std::holds_alternative<planner::ConstraintNodeAdded>(e)) {
        ++stats_.graphConstraints;
    } else if (const auto* a = std::get_if<planner::ActionNodeAdded>(&e)) {
        ++stats_.graphActions;
        stats_.graphEdges += static_cast<std::int64_t>(a->preconditions.size());
    } else if (std::holds_alternative<planner::AchieverEdgeAdded>(e)) {
        ++stats_.graphEdges;
    }
}

void PlannerRunner::onPlannerBlocked() {
    if (!isActive()) return;
    flush();  // the step's events, now rather than at the next tick
    emit plannerBlocked();
}

void PlannerRunner::onFinished(std::shared_ptr<const planner::Result> result) {
    flushTimer_.stop();
    flush();  // the tail of the event stream comes before the result
    stats_ = result->stats;
    setState(RunState::Finished);
    emit statisticsChanged();
    emit finished(*result);
}

void PlannerRunner::setState(RunState state) {
    if (state == state_) return;
    state_ = state;
    emit stateChanged(state_);
}

}  // namespace hbf::gui
