#include "ForwardSearchModel.h"

#include <algorithm>
#include <cmath>

namespace hbf::gui {

ForwardSearchModel::ForwardSearchModel(QObject* parent) : QAbstractTableModel(parent) {}

void ForwardSearchModel::clear() {
    beginResetModel();
    rows_.clear();
    generated_.clear();
    actionNames_.clear();
    limit_ = -1;
    endResetModel();
}

void ForwardSearchModel::addEvents(const std::vector<planner::SearchEvent>& events) {
    std::vector<planner::StateExpanded> added;
    for (const planner::SearchEvent& e : events) {
        if (const auto* a = std::get_if<planner::ActionNodeAdded>(&e)) {
            actionNames_[a->id] = QString::fromStdString(a->name);
        } else if (const auto* x = std::get_if<planner::StateExpanded>(&e)) {
            added.push_back(*x);
        } else if (const auto* g = std::get_if<planner::StateGenerated>(&e); g && g->id >= 0) {
            const auto i = static_cast<std::size_t>(g->id);
            if (generated_.size() <= i) generated_.resize(std::max(i + 1, generated_.size() * 2));
            generated_[i] = {true, g->parent, g->actions};
        }
    }
    if (added.empty()) return;
    if (limit_ >= 0) {  // a past moment is shown: the new rows wait
        rows_.insert(rows_.end(), added.begin(), added.end());
        return;
    }
    const int first = static_cast<int>(rows_.size());
    beginInsertRows({}, first, first + static_cast<int>(added.size()) - 1);
    rows_.insert(rows_.end(), added.begin(), added.end());
    endInsertRows();
}

void ForwardSearchModel::setShown(int rows) {
    const int now = rowCount();
    if (rows < now) {
        beginRemoveRows({}, rows, now - 1);
        limit_ = rows;
        endRemoveRows();
    } else if (rows > now) {
        beginInsertRows({}, now, rows - 1);
        limit_ = rows;
        endInsertRows();
    }
}

void ForwardSearchModel::showFirst(int expansions) {
    const int rows = std::clamp(expansions, 0, expansionCount());
    setShown(rows);
    limit_ = rows;
}

void ForwardSearchModel::showLive() {
    if (limit_ < 0) return;
    setShown(expansionCount());
    limit_ = -1;
}

int ForwardSearchModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid()) return 0;
    return limit_ < 0 ? static_cast<int>(rows_.size()) : limit_;
}

int ForwardSearchModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString ForwardSearchModel::actionName(planner::ActionId id) const {
    const auto it = actionNames_.find(id);
    return it == actionNames_.end() ? QStringLiteral("#%1").arg(id) : it->second;
}

const planner::StateExpanded* ForwardSearchModel::expansionAt(int row) const {
    return row >= 0 && row < rowCount() ? &rows_[static_cast<std::size_t>(row)] : nullptr;
}

std::vector<planner::ActionId> ForwardSearchModel::actionsFromRoot(planner::StateId state) const {
    std::vector<const std::vector<planner::ActionId>*> pieces;
    // Bounded by the number of states: a parent chain cannot be longer (guards a malformed stream).
    for (std::size_t guard = 0; state >= 0 && guard <= generated_.size(); ++guard) {
        const auto i = static_cast<std::size_t>(state);
        if (i >= generated_.size() || !generated_[i].known) break;
        pieces.push_back(&generated_[i].actions);
        state = generated_[i].parent;
    }
    std::vector<planner::ActionId> out;
    for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) out.insert(out.end(), (*it)->begin(), (*it)->end());
    return out;
}

QVariant ForwardSearchModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const planner::StateExpanded& r = rows_[static_cast<std::size_t>(index.row())];
    if (role == Qt::TextAlignmentRole && index.column() != CreatingAction) {
        return int(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
    switch (index.column()) {
        case State: return QVariant::fromValue(r.id);
        case Parent: return r.parent == planner::kNoId ? QVariant(QStringLiteral("—")) : QVariant::fromValue(r.parent);
        case G: return r.g;
        case H: return std::isinf(r.h) ? QVariant(QStringLiteral("∞")) : QVariant(r.h);
        case Generation: return r.generation;
        case Successors: return r.successors;
        case CreatingAction: {
            QStringList names;
            for (planner::ActionId a : r.creatingActions) names << actionName(a);
            return names.isEmpty() ? QStringLiteral("(initial state)") : names.join(QStringLiteral(" → "));
        }
    }
    return {};
}

QVariant ForwardSearchModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    static const char* const names[] = {"state", "parent", "g", "h", "gen", "succ", "creating action"};
    return section >= 0 && section < ColumnCount ? tr(names[section]) : QVariant();
}

}  // namespace hbf::gui
