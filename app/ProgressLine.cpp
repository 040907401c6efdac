#include "ProgressLine.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>
#include <variant>

namespace hbf::cli {

bool stderrIsTerminal() {
    return ::isatty(STDERR_FILENO) == 1;
}

LiveLine::LiveLine(std::function<std::string()> text, std::chrono::milliseconds period)
    : text_(std::move(text)), period_(period), thread_([this] { run(); }) {}

LiveLine::~LiveLine() {
    stop();
}

void LiveLine::stop() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void LiveLine::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stopping_) {
        lock.unlock();
        const std::string s = text_();
        std::fprintf(stderr, "\r\033[K%s", s.c_str());
        std::fflush(stderr);
        lock.lock();
        wake_.wait_for(lock, period_, [this] { return stopping_; });
    }
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
}

PlanProgress::PlanProgress()
    : start_(std::chrono::steady_clock::now()), bestH_(std::numeric_limits<double>::infinity()) {}

void PlanProgress::onEvent(const planner::SearchEvent& event) {
    std::visit(
        [this](const auto& e) {
            using T = std::decay_t<decltype(e)>;
            if constexpr (std::is_same_v<T, planner::StatisticsUpdate>) {
                visited_.store(e.stats.statesVisited, std::memory_order_relaxed);
                expansions_.store(e.stats.expansions, std::memory_order_relaxed);
                samples_.store(e.stats.samplesTried, std::memory_order_relaxed);
            } else if constexpr (std::is_same_v<T, planner::SamplerCalled>) {
                samplesFromCalls_.fetch_add(e.stats.tried, std::memory_order_relaxed);
            } else if constexpr (std::is_same_v<T, planner::StateExpanded>) {
                if (e.h < bestH_.load(std::memory_order_relaxed))
                    bestH_.store(e.h, std::memory_order_relaxed);
            }
        },
        event);
}

std::string PlanProgress::line() const {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double h = bestH_.load(std::memory_order_relaxed);
    const long long samples = std::max(samples_.load(std::memory_order_relaxed),
                                       samplesFromCalls_.load(std::memory_order_relaxed));
    char hText[32];
    if (std::isfinite(h))
        std::snprintf(hText, sizeof hText, "%g", h);
    else
        std::snprintf(hText, sizeof hText, "-");
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "planning: %lld visited, %lld expansions, %lld samples, best h %s, %.1f s",
                  static_cast<long long>(visited_.load(std::memory_order_relaxed)),
                  static_cast<long long>(expansions_.load(std::memory_order_relaxed)), samples,
                  hText, elapsed);
    return buf;
}

}  // namespace hbf::cli
