#include "ApproximatePlanModel.h"

#include <cmath>

namespace hbf::gui {

ApproximatePlanModel::ApproximatePlanModel(QObject* parent) : QAbstractListModel(parent) {}

void ApproximatePlanModel::clear() {
    beginResetModel();
    plan_ = {};
    havePlan_ = false;
    pinned_ = planner::kNoId;
    byState_.clear();
    latest_ = {};
    actionNames_.clear();
    endResetModel();
    emit captionChanged(caption());
}

void ApproximatePlanModel::addEvents(const std::vector<planner::SearchEvent>& events) {
    const planner::ApproximatePlan* latest = nullptr;
    for (const planner::SearchEvent& e : events) {
        if (const auto* a = std::get_if<planner::ActionNodeAdded>(&e)) {
            actionNames_[a->id] = QString::fromStdString(a->name);
        } else if (const auto* p = std::get_if<planner::ApproximatePlan>(&e)) {
            latest = p;
            byState_[p->state] = *p;
        }
    }
    if (!latest) return;  // only the newest plan of a batch is worth showing
    latest_ = *latest;
    if (pinned_ == planner::kNoId) show(latest_);
}

void ApproximatePlanModel::show(const planner::ApproximatePlan& plan) {
    beginResetModel();
    plan_ = plan;
    havePlan_ = true;
    endResetModel();
    emit captionChanged(caption());
}

bool ApproximatePlanModel::pinState(planner::StateId state) {
    if (state == planner::kNoId) {
        pinned_ = planner::kNoId;
        if (latest_.state != planner::kNoId) show(latest_);
        return true;
    }
    const auto it = byState_.find(state);
    if (it == byState_.end()) return false;
    pinned_ = state;
    show(it->second);
    return true;
}

planner::ActionId ApproximatePlanModel::actionAt(int row) const {
    return row >= 0 && row < rowCount() ? plan_.actions[static_cast<std::size_t>(row)] : planner::kNoId;
}

QString ApproximatePlanModel::caption() const {
    if (!havePlan_) return {};
    return tr("state %1, h = %2")
        .arg(plan_.state)
        .arg(std::isinf(plan_.h) ? QStringLiteral("∞") : QString::number(plan_.h));
}

int ApproximatePlanModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(plan_.actions.size());
}

QVariant ApproximatePlanModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole) return {};
    const planner::ActionId id = plan_.actions[static_cast<std::size_t>(index.row())];
    const auto it = actionNames_.find(id);
    const QString name = it == actionNames_.end() ? QStringLiteral("#%1").arg(id) : it->second;
    return QStringLiteral("%1. %2").arg(index.row() + 1).arg(name);
}

}  // namespace hbf::gui
