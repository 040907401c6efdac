#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace hbf::planner {

// The one object a caller (GUI worker, CLI, test) shares with a running planner:
// time and iteration budgets, cancel, pause/resume and single-stepping. Every method is
// thread-safe.
//
// The planner passes two kinds of gate: one before each forward expansion and one before each
// sampler call. Running, both open. Paused, the planner blocks at the next gate until resume(),
// cancel(), or a step: stepExpansion() lets one whole expansion run (its sampler calls included)
// and stops at the next expansion gate; stepSamplerCall() lets the search run until it has made one
// more sampler call (at most one expansion without sampler calls passes meanwhile). Time spent
// blocked in a gate does not count against the time budget. Long computations below the search poll
// shouldStop(), so that cancel() returns within 100 ms.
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

    void cancel();
    bool isCancelled() const { return cancelled_.load(std::memory_order_relaxed); }
    void pause();
    void resume();
    bool isPaused() const;
    void stepExpansion(int count = 1);
    void stepSamplerCall(int count = 1);

    // --- planner side ---
    void start();                   // starts the clock (called by the planner)
    double elapsedSeconds() const;  // since start(), minus time blocked in gates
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
    bool waitLocked(std::unique_lock<std::mutex>& lock, bool (Control::*mayPass)());
    bool passExpansion();
    bool passSampler();

    std::atomic<bool> cancelled_{false};
    double timeLimit_ = -1.0;
    std::int64_t iterationLimit_ = -1;

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    bool paused_ = false;
    int expansionTokens_ = 0;
    int samplerTokens_ = 0;
    bool inSteppedExpansion_ = false;  // an expansion granted by stepExpansion() is running
    bool passedForSampler_ = false;    // an expansion gate opened by a sampler token
    Clock::time_point start_{};
    std::atomic<std::int64_t> blockedNanos_{0};
};

}  // namespace hbf::planner
