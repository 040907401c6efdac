#include "SearchHistory.h"

#include "ApproximatePlanModel.h"
#include "BackwardSearchModel.h"
#include "ForwardSearchModel.h"
#include "PlannerRunner.h"

#include <algorithm>

namespace hbf::gui {

namespace {

std::vector<std::uint64_t> bits(const std::vector<std::int32_t>& ids) {
    std::vector<std::uint64_t> words;
    for (const std::int32_t id : ids) {
        if (id < 0) continue;
        const auto w = static_cast<std::size_t>(id) / 64;
        if (words.size() <= w) words.resize(w + 1, 0);
        words[w] |= std::uint64_t(1) << (static_cast<unsigned>(id) % 64);
    }
    return words;
}

std::vector<std::int32_t> ids(const std::vector<std::uint64_t>& words) {
    std::vector<std::int32_t> out;
    for (std::size_t w = 0; w < words.size(); ++w) {
        for (std::uint64_t x = words[w]; x != 0; x &= x - 1)
            out.push_back(
                static_cast<std::int32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(x))));
    }
    return out;
}

}  // namespace

std::size_t SearchHistory::Snapshot::bytes() const {
    return sizeof(Snapshot) +
           (satisfied.capacity() + reached.capacity() + reachedActions.capacity()) *
               sizeof(std::uint64_t);
}

SearchHistory::Snapshot SearchHistory::encode(const planner::GraphReachability& r) {
    Snapshot s;
    s.state = r.state;
    s.satisfied = bits(r.satisfied);
    s.reached = bits(r.reached);
    s.reachedActions = bits(r.reachedActions);
    return s;
}

planner::GraphReachability SearchHistory::decode(const Snapshot& s) {
    return {s.state, ids(s.satisfied), ids(s.reached), ids(s.reachedActions)};
}

SearchHistory::SearchHistory(QObject* parent) : QObject(parent) {}

void SearchHistory::attach(PlannerRunner* runner) {
    connect(runner, &PlannerRunner::started, this, &SearchHistory::clear);
    connect(runner, &PlannerRunner::eventsReady, this, &SearchHistory::addEvents);
}

void SearchHistory::setModels(ForwardSearchModel* forward, ApproximatePlanModel* approximate,
                              BackwardSearchModel* backward) {
    forward_ = forward;
    approximate_ = approximate;
    backward_ = backward;
}

void SearchHistory::clear() {
    moments_.clear();
    seq_ = 0;
    pending_.reset();
    stats_ = {};
    afterExpansion_ = false;
    bytes_ = 0;
    truncated_ = false;
    shown_ = -1;  // the models clear themselves on the same signal
    emit changed();
}

void SearchHistory::addEvents(const std::vector<planner::SearchEvent>& events) {
    const int before = expansionCount();
    for (const planner::SearchEvent& e : events) {
        ++seq_;
        const bool wasAfterExpansion = afterExpansion_;
        afterExpansion_ = false;
        if (const auto* s = std::get_if<planner::StatisticsUpdate>(&e)) {
            stats_ = s->stats;
            if (wasAfterExpansion && !moments_.empty() && moments_.back().events == seq_ - 1) {
                moments_.back().events = seq_;  // the expansion's own statistics belong to it
                moments_.back().stats = stats_;
            }
        } else if (const auto* r = std::get_if<planner::GraphReachability>(&e)) {
            if (truncated_) continue;
            Snapshot s = encode(*r);
            if (!moments_.empty() && moments_.back().reach && *moments_.back().reach == s) {
                pending_ = moments_.back().reach;  // shared: nothing new to keep
            } else {
                bytes_ += s.bytes();
                pending_ = std::make_shared<const Snapshot>(std::move(s));
            }
        } else if (const auto* x = std::get_if<planner::StateExpanded>(&e)) {
            if (truncated_) continue;
            if (bytes_ + sizeof(Moment) > kMaxBytes) {
                truncated_ = true;
                continue;
            }
            moments_.push_back({seq_, x->id, x->h, stats_, pending_});
            bytes_ += sizeof(Moment);
            pending_.reset();
            afterExpansion_ = true;
        }
    }
    if (expansionCount() != before) emit changed();
}

void SearchHistory::seek(int expansion) {
    if (moments_.empty()) return;
    const int k = std::clamp(expansion, 1, expansionCount());
    const Moment& m = moments_[static_cast<std::size_t>(k - 1)];
    shown_ = k;
    if (forward_) forward_->showFirst(k);
    if (approximate_) approximate_->showFirst(k);
    if (backward_)
        backward_->showAt(m.events, m.reach ? decode(*m.reach) : planner::GraphReachability{});
    emit changed();
}

void SearchHistory::showLive() {
    if (shown_ < 0) return;
    shown_ = -1;
    if (forward_) forward_->showLive();
    if (approximate_) approximate_->showLive();
    if (backward_) backward_->showLive();
    emit changed();
}

const planner::SearchStatistics& SearchHistory::statisticsAfter(int expansion) const {
    static const planner::SearchStatistics none;
    if (expansion < 1 || expansion > expansionCount()) return none;
    return moments_[static_cast<std::size_t>(expansion - 1)].stats;
}

planner::StateId SearchHistory::stateOf(int expansion) const {
    if (expansion < 1 || expansion > expansionCount()) return planner::kNoId;
    return moments_[static_cast<std::size_t>(expansion - 1)].state;
}

std::int64_t SearchHistory::eventsThrough(int expansion) const {
    if (expansion < 1 || expansion > expansionCount()) return 0;
    return moments_[static_cast<std::size_t>(expansion - 1)].events;
}

double SearchHistory::hOf(int expansion) const {
    if (expansion < 1 || expansion > expansionCount()) return planner::kInfinity;
    return moments_[static_cast<std::size_t>(expansion - 1)].h;
}

}  // namespace hbf::gui
