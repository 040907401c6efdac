#pragma once

#include "planner/events/SearchEvent.h"
#include "planner/events/SearchStatistics.h"

#include <QObject>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace hbf::gui {

class ApproximatePlanModel;
class BackwardSearchModel;
class ForwardSearchModel;
class PlannerRunner;

// The history of a run, for scrubbing back through its expansions (docs/gui.md, "Search history";
// docs/decisions/0100). It takes in the same event batches as the search docks' models and keeps,
// per finished expansion, where that expansion ends in the event stream, the statistics after it
// and the backward graph's reachability then (as bit sets; an expansion with the same
// reachability as the one before shares its snapshot). The models keep the rest of the run
// themselves (the graph only grows, the forward rows and relaxed plans only accumulate), so
// seek(k) costs a model reset of the backward tree, a row range of the forward table and one
// relaxed plan, not a replay.
class SearchHistory : public QObject {
    Q_OBJECT
  public:
    // What the history may hold of one run (the reachability snapshots), in bytes. A p6 run of
    // 5,000 expansions takes about 17 MB (docs/decisions/0101); past the bound the history stops
    // growing (the live docks do not) and isTruncated() says so.
    static constexpr std::size_t kMaxBytes = std::size_t(256) << 20;

    explicit SearchHistory(QObject* parent = nullptr);

    // Follows this runner: cleared when a run starts, fed by its batches.
    void attach(PlannerRunner* runner);
    // The models seek() moves (any may be null). They must follow the same runner.
    void setModels(ForwardSearchModel* forward, ApproximatePlanModel* approximate,
                   BackwardSearchModel* backward);

    void clear();
    void addEvents(const std::vector<planner::SearchEvent>& events);

    // Expansions recorded: seek() takes 1..expansionCount().
    int expansionCount() const { return static_cast<int>(moments_.size()); }
    bool isTruncated() const { return truncated_; }
    bool isLive() const { return shown_ < 0; }
    // The expansion the models show (expansionCount() when live).
    int shownExpansion() const { return shown_ < 0 ? expansionCount() : shown_; }
    // Shows the search as it was right after expansion k (clamped to 1..expansionCount()).
    void seek(int expansion);
    void showLive();

    // About expansion k (1-based, 1..expansionCount()).
    const planner::SearchStatistics& statisticsAfter(int expansion) const;
    planner::StateId stateOf(int expansion) const;
    double hOf(int expansion) const;
    // The events, from the run's first, that make up the search up to the end of expansion k.
    std::int64_t eventsThrough(int expansion) const;
    std::size_t bytes() const { return bytes_; }

  signals:
    // The recorded count or the expansion shown changed.
    void changed();

  private:
    struct Snapshot {
        planner::StateId state = planner::kNoId;
        std::vector<std::uint64_t> satisfied, reached, reachedActions;  // bit sets by id
        bool operator==(const Snapshot&) const = default;
        std::size_t bytes() const;
    };
    struct Moment {
        std::int64_t events = 0;  // the expansion's events end here (its statistics included)
        planner::StateId state = planner::kNoId;
        double h = 0;
        planner::SearchStatistics stats;
        std::shared_ptr<const Snapshot> reach;
    };
    static Snapshot encode(const planner::GraphReachability& r);
    static planner::GraphReachability decode(const Snapshot& s);

    ForwardSearchModel* forward_ = nullptr;
    ApproximatePlanModel* approximate_ = nullptr;
    BackwardSearchModel* backward_ = nullptr;
    std::vector<Moment> moments_;
    std::int64_t seq_ = 0;                     // events taken in
    std::shared_ptr<const Snapshot> pending_;  // the reachability of the expansion under way
    planner::SearchStatistics stats_;          // the latest statistics
    bool afterExpansion_ = false;              // the previous event was a StateExpanded
    std::size_t bytes_ = 0;
    bool truncated_ = false;
    int shown_ = -1;  // -1: live
};

}  // namespace hbf::gui
