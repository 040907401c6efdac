#pragma once

#include "planner/Ids.h"
#include "planner/SearchEvent.h"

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

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

signals:
    void captionChanged(const QString& caption);

private:
    planner::ApproximatePlan plan_;
    bool havePlan_ = false;
    std::unordered_map<planner::ActionId, QString> actionNames_;
};

}  // namespace hbf::gui
