#pragma once

#include "planner/events/SearchObserver.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace hbf::cli {

// True when stderr is a terminal (isatty): progress lines are drawn only there, so logs and
// pipes stay clean.
bool stderrIsTerminal();

// Redraws one status line on stderr ("\r" + erase line) about every `period` from a thread of its
// own, until stop(): the text comes from `text()`, called on that thread. stop() erases the line.
class LiveLine {
  public:
    LiveLine(std::function<std::string()> text, std::chrono::milliseconds period);
    ~LiveLine();
    LiveLine(const LiveLine&) = delete;
    LiveLine& operator=(const LiveLine&) = delete;
    void stop();

  private:
    void run();
    std::function<std::string()> text_;
    std::chrono::milliseconds period_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool stopping_ = false;
    std::thread thread_;
};

// `hbf plan --progress`: collects the planner's counters from its events (on the planner's
// thread, lock-free) for a LiveLine: visited states, samples, the best h seen, elapsed time.
class PlanProgress : public planner::SearchObserver {
  public:
    PlanProgress();
    void onEvent(const planner::SearchEvent& event) override;
    std::string line() const;

  private:
    std::chrono::steady_clock::time_point start_;
    std::atomic<std::int64_t> visited_{0};
    std::atomic<std::int64_t> expansions_{0};
    std::atomic<std::int64_t> samples_{0};
    std::atomic<std::int64_t> samplesFromCalls_{0};
    std::atomic<double> bestH_;
};

}  // namespace hbf::cli
