#include "ApproximatePlanModel.h"

#include <cmath>

namespace hbf::gui {

ApproximatePlanModel::ApproximatePlanModel(QObject* parent) : QAbstractListModel(parent) {}

void ApproximatePlanModel::clear() {
    beginResetModel();
    plan_ = {};
    havePlan_ = false;
    pinned_ = planner::kNoId;
    plans_.clear();
    byState_.clear();
    expansions_ = 0;
    limit_ = -1;
    actionNames_.clear();
    endResetModel();
    emit captionChanged(caption());
}

void ApproximatePlanModel::addEvents(const std::vector<planner::SearchEvent>& events) {
    bool added = false;
    for (const planner::SearchEvent& e : events) {
        if (const auto* a = std::get_if<planner::ActionNodeAdded>(&e)) {
            actionNames_[a->id] = QString::fromStdString(a->name);
        } else if (const auto* p = std::get_if<planner::ApproximatePlan>(&e)) {
            // A plan comes before the StateExpanded of the expansion that computed it.
            byState_[p->state].push_back(plans_.size());
            plans_.push_back({expansions_ + 1, *p});
            added = true;
        } else if (std::holds_alternative<planner::StateExpanded>(e)) {
            ++expansions_;
        }
    }
    // Only the newest plan of a batch is worth showing; a pinned plan or a past moment shown stays.
    if (added && limit_ < 0 && pinned_ == planner::kNoId) refresh();
}

const planner::ApproximatePlan* ApproximatePlanModel::newest(planner::StateId state) const {
    const auto within = [this](const Computed& c) { return limit_ < 0 || c.expansion <= limit_; };
    if (state == planner::kNoId) {
        for (auto it = plans_.rbegin(); it != plans_.rend(); ++it)
            if (within(*it)) return &it->plan;
        return nullptr;
    }
    const auto found = byState_.find(state);
    if (found == byState_.end()) return nullptr;
    for (auto it = found->second.rbegin(); it != found->second.rend(); ++it)
        if (within(plans_[*it])) return &plans_[*it].plan;
    return nullptr;
}

void ApproximatePlanModel::refresh() {
    const planner::ApproximatePlan* plan = newest(pinned_);
    if (!plan && pinned_ != planner::kNoId) plan = newest(planner::kNoId);
    if (plan)
        show(*plan);
    else
        showNothing();
}

void ApproximatePlanModel::showFirst(int expansions) {
    limit_ = std::clamp(expansions, 0, expansions_);
    refresh();
}

void ApproximatePlanModel::showLive() {
    if (limit_ < 0) return;
    limit_ = -1;
    refresh();
}

void ApproximatePlanModel::show(const planner::ApproximatePlan& plan) {
    beginResetModel();
    plan_ = plan;
    havePlan_ = true;
    endResetModel();
    emit captionChanged(caption());
}

void ApproximatePlanModel::showNothing() {
    beginResetModel();
    plan_ = {};
    havePlan_ = false;
    endResetModel();
    emit captionChanged(caption());
}

bool ApproximatePlanModel::pinState(planner::StateId state) {
    if (state != planner::kNoId && !newest(state)) return false;
    pinned_ = state;
    refresh();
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
