#pragma once

#include "planner/model/Ids.h"
#include "planner/events/SearchEvent.h"

#include <QAbstractListModel>

#include <unordered_map>
#include <vector>

namespace hbf::gui {

// The Approximate plan dock: the relaxed plan (§3: the FF plan the heuristic counts) of the state
// expanded last, action by action, replaced as the search moves on.
class ApproximatePlanModel : public QAbstractListModel {
    Q_OBJECT
public:
    explicit ApproximatePlanModel(QObject* parent = nullptr);

    void clear();
    void addEvents(const std::vector<planner::SearchEvent>& events);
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
    void show(const planner::ApproximatePlan& plan);

    planner::ApproximatePlan plan_;
    bool havePlan_ = false;
    planner::StateId pinned_ = planner::kNoId;
    // The newest plan of every state expanded so far (the latest expansion's is the one shown).
    std::unordered_map<planner::StateId, planner::ApproximatePlan> byState_;
    planner::ApproximatePlan latest_;
    std::unordered_map<planner::ActionId, QString> actionNames_;
};

}  // namespace hbf::gui
