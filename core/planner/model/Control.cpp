#include "planner/model/Control.h"

namespace hbf::planner {

void Control::cancel() {
    cancelled_.store(true);
    std::lock_guard lock(mutex_);
    changed_.notify_all();
}

void Control::pause() {
    std::lock_guard lock(mutex_);
    paused_ = true;
    changed_.notify_all();
}

void Control::resume() {
    std::lock_guard lock(mutex_);
    paused_ = false;
    expansionTokens_ = samplerTokens_ = 0;
    changed_.notify_all();
}

bool Control::isPaused() const {
    std::lock_guard lock(mutex_);
    return paused_;
}

void Control::stepExpansion(int count) {
    std::lock_guard lock(mutex_);
    expansionTokens_ += count;
    changed_.notify_all();
}

void Control::stepSamplerCall(int count) {
    std::lock_guard lock(mutex_);
    samplerTokens_ += count;
    changed_.notify_all();
}

void Control::start() {
    std::lock_guard lock(mutex_);
    start_ = Clock::now();
    blockedNanos_ = 0;
}

double Control::elapsedSeconds() const {
    Clock::time_point s;
    {
        std::lock_guard lock(mutex_);
        s = start_;
    }
    const auto total =
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - s).count();
    return static_cast<double>(total - blockedNanos_.load()) * 1e-9;
}

bool Control::timeExpired() const {
    return timeLimit_ > 0 && elapsedSeconds() >= timeLimit_;
}

bool Control::passExpansion() {
    // The previous stepped expansion (if any) ends at this gate.
    inSteppedExpansion_ = false;
    if (!paused_) return true;
    if (passedForSampler_) {
        // A sampler step let the previous expansion through but it made no sampler call: the step
        // is used up here, so a step never runs more than one expansion.
        passedForSampler_ = false;
        if (samplerTokens_ > 0) --samplerTokens_;
    }
    if (expansionTokens_ > 0) {
        --expansionTokens_;
        inSteppedExpansion_ = true;
        return true;
    }
    if (samplerTokens_ > 0) {
        passedForSampler_ = true;
        return true;
    }
    return false;
}

bool Control::passSampler() {
    if (!paused_ || inSteppedExpansion_) return true;
    if (samplerTokens_ > 0) {
        --samplerTokens_;
        passedForSampler_ = false;
        return true;
    }
    return false;
}

bool Control::waitLocked(std::unique_lock<std::mutex>& lock, bool (Control::*mayPass)()) {
    if (isCancelled()) return false;
    if ((this->*mayPass)()) return true;
    const auto t0 = Clock::now();
    changed_.wait(lock, [&] { return isCancelled() || (this->*mayPass)(); });
    blockedNanos_ +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
    return !isCancelled();
}

bool Control::awaitExpansion() {
    std::unique_lock lock(mutex_);
    return waitLocked(lock, &Control::passExpansion);
}

bool Control::awaitSamplerCall() {
    std::unique_lock lock(mutex_);
    return waitLocked(lock, &Control::passSampler);
}

}  // namespace hbf::planner
