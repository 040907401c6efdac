#pragma once

#include "planner/model/Ids.h"
#include "planner/events/SearchEvent.h"

#include <QAbstractListModel>

#include <unordered_map>
#include <vector>

namespace hbf::gui {

// The Approximate plan dock: the relaxed plan (§3: the FF plan the heuristic counts) of the state
// expanded last, action by action, replaced as the search moves on. History: showFirst(k) shows the
// plan as it was after the first k expansions (the newest plan computed by then, or the pinned
// state's newest by then); showLive() follows the search again.
class ApproximatePlanModel : public QAbstractListModel {
    Q_OBJECT
public:
    explicit ApproximatePlanModel(QObject* parent = nullptr);

    void clear();
    void addEvents(const std::vector<planner::SearchEvent>& events);
    void showFirst(int expansions);
    void showLive();
    // "state 12, h = 5" for the plan shown, "" before the first one.
    QString caption() const;
    // Shows the relaxed plan computed for this state (a selected forward state) instead of the
    // latest one, until unpinned with kNoId. False when no plan was computed for it.
    bool pinState(planner::StateId state);
    planner::StateId pinnedState() const { return pinned_; }
    // The action in a row (kNoId for an invalid row).
    planner::ActionId actionAt(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

signals:
    void captionChanged(const QString& caption);

private:
    struct Computed {
        int expansion = 0;  // 1-based: the expansion that computed it
        planner::ApproximatePlan plan;
    };
    void show(const planner::ApproximatePlan& plan);
    void showNothing();
    void refresh();
    // The newest plan computed in the first `limit_` expansions (of `state`, or of any state for
    // kNoId); null for none.
    const planner::ApproximatePlan* newest(planner::StateId state) const;

    planner::ApproximatePlan plan_;
    bool havePlan_ = false;
    planner::StateId pinned_ = planner::kNoId;
    std::vector<Computed> plans_;  // every plan of the run, in order
    // The indexes in plans_ of each state's plans, in order.
    std::unordered_map<planner::StateId, std::vector<std::size_t>> byState_;
    int expansions_ = 0;  // StateExpanded events taken in
    int limit_ = -1;      // expansions shown; -1: all (live)
    std::unordered_map<planner::ActionId, QString> actionNames_;
};

}  // namespace hbf::gui
