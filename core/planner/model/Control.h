#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>

namespace hbf::planner {

// The one object a caller (GUI worker, CLI, test) shares with a running planner:
// time and iteration budgets, cancel, pause/resume and single-stepping. Every method is
// thread-safe.
//
// The planner passes two kinds of gate: one before each forward expansion and one before each
// sampler call. Running, both open. Paused, the planner blocks at the next gate it reaches until
// resume(), cancel(), or a step. Steps queue up and are served in the order they were asked for:
//   - stepExpansion(): the planner runs until it is at an expansion gate again with one more
//     expansion done. At an expansion gate that is one whole expansion (its sampler calls
//     included); at a sampler gate (paused in the middle of an expansion) it is the rest of that
//     expansion.
//   - stepSamplerCall(): the planner runs until it has made exactly one more sampler call and
//     blocks at the next gate after it. Expansions that make no sampler call pass meanwhile (the
//     run may end first, if no sampler call is left to make).
// The clock (elapsedSeconds) stops while the planner is blocked in a gate: paused time counts
// neither against the time budget nor in the reported time. Long computations below the search
// poll shouldStop(), so that cancel() returns within 100 ms.
class Control {
  public:
    Control() = default;
    Control(const Control&) = delete;
    Control& operator=(const Control&) = delete;

    // Budgets; <= 0 / < 0 means none. Set them before the run starts.
    void setTimeLimit(double seconds) { timeLimit_ = seconds; }
    void setIterationLimit(std::int64_t expansions) { iterationLimit_ = expansions; }
    double timeLimit() const { return timeLimit_; }
    std::int64_t iterationLimit() const { return iterationLimit_; }
    // Called on the planner thread, without the lock, each time the planner starts to block in a
    // gate (a GUI delivers the events of a step then). Set it before the run starts.
    void setBlockedCallback(std::function<void()> callback) { onBlocked_ = std::move(callback); }

    void cancel();
    bool isCancelled() const { return cancelled_.load(std::memory_order_relaxed); }
    void pause();
    void resume();  // also drops the steps not yet served
    bool isPaused() const;
    void stepExpansion(int count = 1);
    void stepSamplerCall(int count = 1);
    // Whether the planner is blocked in a gate now, and how many times it has started to block
    // since start(): a caller that asked for a step waits for the count to grow.
    bool isBlocked() const;
    std::int64_t blockCount() const;

    // The run is over: the clock stops for good (a caller that still shows it after the planner
    // returned shows the run's time, not the time since).
    void stopClock();

    // --- planner side ---
    void start();                   // starts the clock (called by the planner)
    double elapsedSeconds() const;  // since start(), minus time blocked in gates; 0 before it
    bool timeExpired() const;
    bool iterationLimitReached(std::int64_t expansionsDone) const {
        return iterationLimit_ >= 0 && expansionsDone >= iterationLimit_;
    }
    bool shouldStop() const { return isCancelled() || timeExpired(); }
    // Block while paused; false when cancelled (the caller stops).
    bool awaitExpansion();
    bool awaitSamplerCall();

  private:
    using Clock = std::chrono::steady_clock;
    enum class Step { Expansion, SamplerCall };
    bool waitLocked(std::unique_lock<std::mutex>& lock, bool (Control::*mayPass)());
    bool passExpansion();
    bool passSampler();

    std::atomic<bool> cancelled_{false};
    double timeLimit_ = -1.0;
    std::int64_t iterationLimit_ = -1;
    std::function<void()> onBlocked_;

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    bool paused_ = false;
    std::deque<Step> steps_;          // asked for and not yet begun, oldest first
    bool finishingExpansion_ = false;  // an expansion step runs: sampler gates open
    bool seekingSamplerCall_ = false;  // a sampler step runs: expansion gates open
    bool started_ = false;
    bool stopped_ = false;
    Clock::time_point stoppedAt_{};
    Clock::time_point start_{};
    Clock::duration blocked_{};        // time blocked in gates, finished blocks
    bool blocking_ = false;
    Clock::time_point blockedSince_{};
    std::int64_t blockCount_ = 0;
};

}  // namespace hbf::planner
