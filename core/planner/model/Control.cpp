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
    steps_.clear();
    finishingExpansion_ = seekingSamplerCall_ = false;
    changed_.notify_all();
}

bool Control::isPaused() const {
    std::lock_guard lock(mutex_);
    return paused_;
}

void Control::stepExpansion(int count) {
    std::lock_guard lock(mutex_);
    for (int i = 0; i < count; ++i) steps_.push_back(Step::Expansion);
    changed_.notify_all();
}

void Control::stepSamplerCall(int count) {
    std::lock_guard lock(mutex_);
    for (int i = 0; i < count; ++i) steps_.push_back(Step::SamplerCall);
    changed_.notify_all();
}

bool Control::isBlocked() const {
    std::lock_guard lock(mutex_);
    return blocking_;
}

std::int64_t Control::blockCount() const {
    std::lock_guard lock(mutex_);
    return blockCount_;
}

void Control::start() {
    std::lock_guard lock(mutex_);
    start_ = Clock::now();
    blocked_ = {};
    started_ = true;
    stopped_ = false;
}

void Control::stopClock() {
    std::lock_guard lock(mutex_);
    if (started_ && !stopped_) {
        stopped_ = true;
        stoppedAt_ = Clock::now();
    }
}

double Control::elapsedSeconds() const {
    std::lock_guard lock(mutex_);
    if (!started_) return 0.0;
    const Clock::time_point now = stopped_ ? stoppedAt_ : Clock::now();
    // A block in progress counts as blocked already, so the clock stands still while paused and
    // never jumps back when the block ends.
    const Clock::duration running =
        (now - start_) - blocked_ - (blocking_ ? now - blockedSince_ : Clock::duration{});
    return std::chrono::duration<double>(running).count();
}

bool Control::timeExpired() const {
    return timeLimit_ > 0 && elapsedSeconds() >= timeLimit_;
}

// The predicates below run under the lock, possibly many times per block; they change the step
// state only when they let the planner pass.
bool Control::passExpansion() {
    if (!paused_) return true;
    finishingExpansion_ = false;  // an expansion step ends at the next expansion gate
    if (seekingSamplerCall_) return true;
    if (steps_.empty()) return false;
    const Step step = steps_.front();
    steps_.pop_front();
    (step == Step::Expansion ? finishingExpansion_ : seekingSamplerCall_) = true;
    return true;
}

bool Control::passSampler() {
    if (!paused_ || finishingExpansion_) return true;
    if (seekingSamplerCall_) {
        seekingSamplerCall_ = false;  // this is the call the step was for
        return true;
    }
    if (steps_.empty()) return false;
    const Step step = steps_.front();
    steps_.pop_front();
    // An expansion step asked in the middle of an expansion finishes that expansion.
    if (step == Step::Expansion) finishingExpansion_ = true;
    return true;
}

bool Control::waitLocked(std::unique_lock<std::mutex>& lock, bool (Control::*mayPass)()) {
    if (isCancelled()) return false;
    if ((this->*mayPass)()) return true;
    blocking_ = true;
    blockedSince_ = Clock::now();
    ++blockCount_;
    if (onBlocked_) {
        lock.unlock();
        onBlocked_();
        lock.lock();
    }
    changed_.wait(lock, [&] { return isCancelled() || (this->*mayPass)(); });
    blocked_ += Clock::now() - blockedSince_;
    blocking_ = false;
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
