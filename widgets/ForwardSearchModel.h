#pragma once

#include "planner/model/Ids.h"
#include "planner/events/SearchEvent.h"

#include <QAbstractTableModel>

#include <unordered_map>
#include <vector>

namespace hbf::gui {

// The Forward search dock: one row per forward expansion (re-expansions are rows of their own,
// with their generation), with the state, its parent, g, h, the successors it produced and the
// action that created it. Rows are appended once per event batch, so a long run stays cheap.
// History: showFirst(k) shows the first k expansions only (rows are removed or inserted back, never
// a reset); showLive() shows them all again. Expansions that arrive meanwhile wait unseen.
class ForwardSearchModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { State, Parent, G, H, Generation, Successors, CreatingAction, ColumnCount };

    explicit ForwardSearchModel(QObject* parent = nullptr);

    void clear();
    void addEvents(const std::vector<planner::SearchEvent>& events);
    void showFirst(int expansions);
    void showLive();
    bool isLive() const { return limit_ < 0; }
    // Expansions taken in (shown or not).
    int expansionCount() const { return static_cast<int>(rows_.size()); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    // The name of an action seen in this run's events ("#id" when unknown).
    QString actionName(planner::ActionId id) const;
    // The expansion shown in a row (null for an invalid row).
    const planner::StateExpanded* expansionAt(int row) const;
    // The actions from the initial state to `state`, in order (its creating macro-actions up the
    // parent chain), from the StateGenerated events; empty for the root or an unknown state.
    std::vector<planner::ActionId> actionsFromRoot(planner::StateId state) const;

private:
    struct Generated {
        bool known = false;
        planner::StateId parent = planner::kNoId;
        std::vector<planner::ActionId> actions;
    };
    void setShown(int rows);

    std::vector<planner::StateExpanded> rows_;
    int limit_ = -1;  // rows shown; -1: all (live)
    std::vector<Generated> generated_;  // by state id
    std::unordered_map<planner::ActionId, QString> actionNames_;
};

}  // namespace hbf::gui
