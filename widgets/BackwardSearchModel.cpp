#include "BackwardSearchModel.h"

#include <QBrush>
#include <QColor>
#include <QFont>

#include <algorithm>
#include <deque>
#include <map>

namespace hbf::gui {

namespace {
// The same bound as core's diagnosis (Planner.cpp): a frontier longer than this is cut.
constexpr std::size_t kMaxFrontier = 12;
constexpr std::size_t kMaxCone = 10000;

QColor statusColour(BackwardSearchModel::NodeStatus s) {
    switch (s) {
        case BackwardSearchModel::NodeStatus::Satisfied: return QColor(0x2e, 0x8b, 0x3e);
        case BackwardSearchModel::NodeStatus::Reachable: return QColor(0x1f, 0x6f, 0xc5);
        case BackwardSearchModel::NodeStatus::Unreachable: return QColor(0xc0, 0x39, 0x2b);
        case BackwardSearchModel::NodeStatus::Unknown: break;
    }
    return QColor(0x80, 0x80, 0x80);
}

template <typename T>
bool flag(const std::vector<T>& v, std::int32_t id) {
    return id >= 0 && static_cast<std::size_t>(id) < v.size() && v[static_cast<std::size_t>(id)] != 0;
}
}  // namespace

BackwardSearchModel::BackwardSearchModel(QObject* parent) : QAbstractItemModel(parent) {
    root_.announced = true;
}

BackwardSearchModel::~BackwardSearchModel() = default;

void BackwardSearchModel::clear() {
    beginResetModel();
    root_.children.clear();
    root_.stagedSlot = -1;
    items_.clear();
    committed_ = 0;
    toExpand_.clear();
    staged_.clear();
    constraints_.clear();
    actions_.clear();
    goals_.clear();
    samplers_.clear();
    satisfied_.clear();
    reached_.clear();
    actionReached_.clear();
    constraintCount_ = actionCount_ = 0;
    satisfiedCount_ = reachedCount_ = reachedActionCount_ = 0;
    reachState_ = planner::kNoId;
    seq_ = 0;
    limit_ = -1;
    constraintBorn_.clear();
    actionBorn_.clear();
    latest_ = {};
    endResetModel();
    emit countsChanged();
}

int BackwardSearchModel::constraintCount() const {
    if (limit_ < 0) return constraintCount_;
    return static_cast<int>(std::upper_bound(constraintBorn_.begin(), constraintBorn_.end(), limit_) -
                            constraintBorn_.begin());
}

int BackwardSearchModel::actionCount() const {
    if (limit_ < 0) return actionCount_;
    return static_cast<int>(std::upper_bound(actionBorn_.begin(), actionBorn_.end(), limit_) -
                            actionBorn_.begin());
}

int BackwardSearchModel::shownChildren(const Item& item) const {
    if (limit_ < 0) return static_cast<int>(item.children.size());
    const auto end = std::upper_bound(item.children.begin(), item.children.end(), limit_,
                                      [](std::int64_t l, const Item* c) { return l < c->born; });
    return static_cast<int>(end - item.children.begin());
}

int BackwardSearchModel::shownAchievers(const ConstraintInfo& c) const {
    if (limit_ < 0) return static_cast<int>(c.achievers.size());
    return static_cast<int>(std::upper_bound(c.achieverBorn.begin(), c.achieverBorn.end(), limit_) -
                            c.achieverBorn.begin());
}

void BackwardSearchModel::showAt(std::int64_t events, const planner::GraphReachability& reachability) {
    beginResetModel();
    limit_ = std::clamp<std::int64_t>(events, 0, seq_);
    setFlags(reachability);
    endResetModel();
    emit countsChanged();
}

void BackwardSearchModel::showLive() {
    if (limit_ < 0) return;
    beginResetModel();
    limit_ = -1;
    setFlags(latest_);
    endResetModel();
    emit countsChanged();
}

std::int64_t BackwardSearchModel::keyOf(const QModelIndex& index) const {
    return index.isValid() ? static_cast<const Item*>(index.internalPointer())->slot : -1;
}

QModelIndex BackwardSearchModel::indexOfKey(std::int64_t key) const {
    if (key < 0 || static_cast<std::size_t>(key) >= items_.size()) return {};
    const Item& item = items_[static_cast<std::size_t>(key)];
    return item.announced && shown(item) ? indexOf(&item) : QModelIndex();
}

BackwardSearchModel::ConstraintInfo& BackwardSearchModel::constraintInfo(planner::ConstraintId id) {
    const auto i = static_cast<std::size_t>(id);
    if (constraints_.size() <= i) constraints_.resize(std::max(i + 1, constraints_.size() * 2));
    return constraints_[i];
}

BackwardSearchModel::ActionInfo& BackwardSearchModel::actionInfo(planner::ActionId id) {
    const auto i = static_cast<std::size_t>(id);
    if (actions_.size() <= i) actions_.resize(std::max(i + 1, actions_.size() * 2));
    return actions_[i];
}

const BackwardSearchModel::ConstraintInfo* BackwardSearchModel::findConstraint(
    planner::ConstraintId id) const {
    if (id < 0 || static_cast<std::size_t>(id) >= constraints_.size()) return nullptr;
    const ConstraintInfo& c = constraints_[static_cast<std::size_t>(id)];
    return c.known ? &c : nullptr;
}

const BackwardSearchModel::ActionInfo* BackwardSearchModel::findAction(planner::ActionId id) const {
    if (id < 0 || static_cast<std::size_t>(id) >= actions_.size()) return nullptr;
    const ActionInfo& a = actions_[static_cast<std::size_t>(id)];
    return a.known ? &a : nullptr;
}

BackwardSearchModel::Item* BackwardSearchModel::addChild(Item* parent, bool action, std::int32_t id) {
    Item& item = items_.emplace_back();
    item.slot = static_cast<std::int64_t>(items_.size()) - 1;
    item.born = seq_;
    item.parent = parent;
    item.action = action;
    item.id = id;
    if (parent->announced) {
        // Views know the parent: the row is staged and inserted with its siblings at the end of
        // the batch, one beginInsertRows per parent.
        if (parent->stagedSlot < 0) {
            parent->stagedSlot = static_cast<int>(staged_.size());
            staged_.push_back({parent, {}});
        }
        auto& rows = staged_[static_cast<std::size_t>(parent->stagedSlot)].second;
        item.row = static_cast<int>(parent->children.size() + rows.size());
        rows.push_back(&item);
    } else {
        item.row = static_cast<int>(parent->children.size());
        parent->children.push_back(&item);
    }
    if (action) {
        ActionInfo& a = actionInfo(id);
        a.occurrences.push_back(&item);
        if (a.primary) {
            item.reference = true;
        } else {
            a.primary = &item;
            toExpand_.push_back(&item);
        }
    } else {
        ConstraintInfo& c = constraintInfo(id);
        c.occurrences.push_back(&item);
        if (c.primary) {
            item.reference = true;
        } else {
            c.primary = &item;
            toExpand_.push_back(&item);
        }
    }
    return &item;
}

void BackwardSearchModel::expandPending() {
    // A work list, not recursion: a long chain of first occurrences would otherwise be a deep stack.
    while (!toExpand_.empty()) {
        Item* item = toExpand_.back();
        toExpand_.pop_back();
        if (item->action) {
            const std::vector<planner::ConstraintId> pre = actionInfo(item->id).preconditions;
            for (planner::ConstraintId p : pre) addChild(item, false, p);
        } else {
            const std::vector<planner::ActionId> achievers = constraintInfo(item->id).achievers;
            for (planner::ActionId a : achievers) addChild(item, true, a);
        }
    }
}

void BackwardSearchModel::commitInserts() {
    for (auto& [parent, rows] : staged_) {
        const int first = static_cast<int>(parent->children.size());
        // While a past moment is shown, the new rows are born after it: views never see them.
        const bool signal = limit_ < 0;
        if (signal) beginInsertRows(indexOf(parent), first, first + static_cast<int>(rows.size()) - 1);
        parent->children.insert(parent->children.end(), rows.begin(), rows.end());
        if (signal) endInsertRows();
        parent->stagedSlot = -1;
    }
    staged_.clear();
    for (std::size_t i = committed_; i < items_.size(); ++i) items_[i].announced = true;
    committed_ = items_.size();
}

void BackwardSearchModel::addEvents(const std::vector<planner::SearchEvent>& events) {
    const planner::GraphReachability* latest = nullptr;
    const int before = constraintCount_ + actionCount_;
    for (const planner::SearchEvent& e : events) {
        ++seq_;  // the nodes this event makes are born in it
        if (const auto* c = std::get_if<planner::ConstraintNodeAdded>(&e)) {
            if (c->id < 0) continue;
            ConstraintInfo& info = constraintInfo(c->id);
            if (info.known) continue;
            info.known = true;
            info.goal = c->goal;
            info.test = c->test;
            info.text = QString::fromStdString(c->text);
            ++constraintCount_;
            constraintBorn_.push_back(seq_);
            if (c->goal) {
                goals_.push_back(c->id);
                addChild(&root_, false, c->id);
            }
        } else if (const auto* a = std::get_if<planner::ActionNodeAdded>(&e)) {
            if (a->id < 0) continue;
            ActionInfo& info = actionInfo(a->id);
            if (info.known) continue;
            info.known = true;
            info.name = QString::fromStdString(a->name);
            info.preconditions = a->preconditions;
            for (const std::string& eff : a->effects) info.effects << QString::fromStdString(eff);
            info.payload = a->payload;
            ++actionCount_;
            actionBorn_.push_back(seq_);
        } else if (const auto* edge = std::get_if<planner::AchieverEdgeAdded>(&e)) {
            if (edge->action < 0 || edge->constraint < 0) continue;
            actionInfo(edge->action);  // make sure both tables cover the ids
            ConstraintInfo& c = constraintInfo(edge->constraint);
            c.achievers.push_back(edge->action);
            c.achieverBorn.push_back(seq_);
            if (c.primary) addChild(c.primary, true, edge->action);
        } else if (const auto* s = std::get_if<planner::SamplerCalled>(&e)) {
            if (s->sampler < 0) continue;
            const auto i = static_cast<std::size_t>(s->sampler);
            if (samplers_.size() <= i) samplers_.resize(i + 1);
            planner::SamplerReport& r = samplers_[i];
            if (r.calls == 0) {
                r.sampler = s->samplerName;
                if (s->constraint >= 0) constraintInfo(s->constraint).samplers.push_back(s->sampler);
            }
            ++r.calls;
            r.exhausted = s->exhausted;
            r.stats.merge(s->stats);
        } else if (const auto* r = std::get_if<planner::GraphReachability>(&e)) {
            latest = r;
        }
        expandPending();
    }
    commitInserts();
    // Only the newest reachability of a batch is worth styling by; goals seen reachable in an
    // earlier one still count as "ever reached" for the diagnosis.
    for (const planner::SearchEvent& e : events) {
        if (const auto* r = std::get_if<planner::GraphReachability>(&e); r && r != latest) {
            for (planner::ConstraintId c : r->reached) {
                if (c >= 0 && static_cast<std::size_t>(c) < constraints_.size())
                    constraints_[static_cast<std::size_t>(c)].everReached = true;
            }
        }
    }
    if (latest) {
        latest_ = *latest;
        if (limit_ < 0) applyReachability(*latest);
    }
    if (limit_ < 0 && (latest || constraintCount_ + actionCount_ != before)) emit countsChanged();
}

// The styling flags and counts of a reachability (none when its state is kNoId).
void BackwardSearchModel::setFlags(const planner::GraphReachability& r) {
    std::vector<std::uint8_t> sat(constraints_.size(), 0), reach(constraints_.size(), 0);
    std::vector<std::uint8_t> areach(actions_.size(), 0);
    for (planner::ConstraintId c : r.satisfied)
        if (c >= 0 && static_cast<std::size_t>(c) < sat.size()) sat[static_cast<std::size_t>(c)] = 1;
    for (planner::ConstraintId c : r.reached)
        if (c >= 0 && static_cast<std::size_t>(c) < reach.size()) reach[static_cast<std::size_t>(c)] = 1;
    for (planner::ActionId a : r.reachedActions)
        if (a >= 0 && static_cast<std::size_t>(a) < areach.size()) areach[static_cast<std::size_t>(a)] = 1;
    satisfied_ = std::move(sat);
    reached_ = std::move(reach);
    actionReached_ = std::move(areach);
    satisfiedCount_ = static_cast<int>(r.satisfied.size());
    reachedCount_ = static_cast<int>(r.reached.size());
    reachedActionCount_ = static_cast<int>(r.reachedActions.size());
    reachState_ = r.state;
}

void BackwardSearchModel::applyReachability(const planner::GraphReachability& r) {
    for (planner::ConstraintId c : r.reached) {
        if (c >= 0 && static_cast<std::size_t>(c) < constraints_.size())
            constraints_[static_cast<std::size_t>(c)].everReached = true;
    }
    const std::vector<std::uint8_t> oldSat = std::move(satisfied_), oldReach = std::move(reached_);
    const std::vector<std::uint8_t> oldAreach = std::move(actionReached_);
    const bool first = reachState_ == planner::kNoId;
    setFlags(r);

    // The rows whose style changes, as one row range per parent (dataChanged cannot span parents).
    std::map<Item*, std::pair<int, int>> ranges;
    auto touch = [&](const std::vector<Item*>& occurrences) {
        for (Item* item : occurrences) {
            auto [it, fresh] = ranges.try_emplace(item->parent, item->row, item->row);
            if (!fresh) {
                it->second.first = std::min(it->second.first, item->row);
                it->second.second = std::max(it->second.second, item->row);
            }
        }
    };
    for (std::size_t c = 0; c < constraints_.size(); ++c) {
        const bool changed = first || satisfied_[c] != flag(oldSat, std::int32_t(c)) ||
                             reached_[c] != flag(oldReach, std::int32_t(c));
        if (changed && constraints_[c].known) touch(constraints_[c].occurrences);
    }
    for (std::size_t a = 0; a < actions_.size(); ++a) {
        const bool changed = first || actionReached_[a] != flag(oldAreach, std::int32_t(a));
        if (changed && actions_[a].known) touch(actions_[a].occurrences);
    }
    for (const auto& [parent, range] : ranges) {
        const QModelIndex p = indexOf(parent);
        emit dataChanged(index(range.first, 0, p), index(range.second, ColumnCount - 1, p),
                         {Qt::DisplayRole, Qt::ForegroundRole, Qt::ToolTipRole, StatusRole});
    }
}

QModelIndex BackwardSearchModel::indexOf(const Item* item, int column) const {
    if (!item || item == &root_) return {};
    return createIndex(item->row, column, const_cast<Item*>(item));
}

QModelIndex BackwardSearchModel::index(int row, int column, const QModelIndex& parent) const {
    if (column < 0 || column >= ColumnCount || (parent.isValid() && parent.column() != 0)) return {};
    const Item* p = parent.isValid() ? static_cast<const Item*>(parent.internalPointer()) : &root_;
    if (row < 0 || row >= shownChildren(*p)) return {};
    return createIndex(row, column, p->children[static_cast<std::size_t>(row)]);
}

QModelIndex BackwardSearchModel::parent(const QModelIndex& child) const {
    if (!child.isValid()) return {};
    return indexOf(static_cast<const Item*>(child.internalPointer())->parent);
}

int BackwardSearchModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid()) return shownChildren(root_);
    if (parent.column() != 0) return 0;
    return shownChildren(*static_cast<const Item*>(parent.internalPointer()));
}

int BackwardSearchModel::columnCount(const QModelIndex&) const { return ColumnCount; }

BackwardSearchModel::NodeStatus BackwardSearchModel::statusOf(const Item& item) const {
    if (reachState_ == planner::kNoId) return NodeStatus::Unknown;
    if (item.action) return flag(actionReached_, item.id) ? NodeStatus::Reachable : NodeStatus::Unreachable;
    if (flag(satisfied_, item.id)) return NodeStatus::Satisfied;
    return flag(reached_, item.id) ? NodeStatus::Reachable : NodeStatus::Unreachable;
}

BackwardSearchModel::NodeStatus BackwardSearchModel::constraintStatus(planner::ConstraintId id) const {
    if (reachState_ == planner::kNoId || !findConstraint(id)) return NodeStatus::Unknown;
    if (flag(satisfied_, id)) return NodeStatus::Satisfied;
    return flag(reached_, id) ? NodeStatus::Reachable : NodeStatus::Unreachable;
}

QVariant BackwardSearchModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const Item& item = *static_cast<const Item*>(index.internalPointer());
    const NodeStatus status = statusOf(item);
    switch (role) {
        case KindRole: return int(item.action ? Kind::Action : Kind::Constraint);
        case IdRole: return item.id;
        case StatusRole: return int(status);
        case ReferenceRole: return item.reference;
        case Qt::ForegroundRole:
            return index.column() == Count ? QVariant() : QVariant(QBrush(statusColour(status)));
        case Qt::FontRole: {
            if (index.column() != Node) return {};
            const ConstraintInfo* c = item.action ? nullptr : findConstraint(item.id);
            if (!item.reference && !(c && c->goal)) return {};
            QFont f;
            f.setItalic(item.reference);
            f.setBold(c && c->goal && !item.reference);
            return f;
        }
        case Qt::TextAlignmentRole:
            return index.column() == Count ? QVariant(int(Qt::AlignRight | Qt::AlignVCenter)) : QVariant();
        default: break;
    }
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
    const ActionInfo* a = item.action ? findAction(item.id) : nullptr;
    const ConstraintInfo* c = item.action ? nullptr : findConstraint(item.id);
    switch (index.column()) {
        case Node: {
            QString text = item.action ? (a ? a->name : QStringLiteral("action #%1").arg(item.id))
                                       : (c ? c->text : QStringLiteral("constraint #%1").arg(item.id));
            if (role == Qt::ToolTipRole) {
                if (a && !a->effects.isEmpty()) text += tr("\neffects: %1").arg(a->effects.join(QStringLiteral(", ")));
                if (c && c->goal) text += tr("\ngoal constraint");
                if (item.reference) text += tr("\n(repeated: its subtree is shown at its first occurrence)");
            } else if (item.reference) {
                text += QStringLiteral("  ↑");
            }
            return text;
        }
        case Status: {
            static const char* const names[] = {"—", "satisfied", "reachable", "unreachable"};
            return tr(names[int(status)]);
        }
        case Count: {
            if (item.action) return a ? static_cast<int>(a->preconditions.size()) : 0;
            return c ? shownAchievers(*c) : 0;
        }
        default: break;
    }
    return {};
}

QVariant BackwardSearchModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal) return {};
    if (role == Qt::ToolTipRole && section == Count)
        return tr("A constraint's achievers, or an action's preconditions");
    if (role != Qt::DisplayRole) return {};
    static const char* const names[] = {"node", "status", "#"};
    return section >= 0 && section < ColumnCount ? tr(names[section]) : QVariant();
}

QString BackwardSearchModel::countsText() const {
    QString text = tr("%1 constraints (%2 satisfied, %3 reachable) · %4 actions (%5 reachable)")
                       .arg(constraintCount())
                       .arg(satisfiedCount_)
                       .arg(reachedCount_)
                       .arg(actionCount())
                       .arg(reachedActionCount_);
    if (reachState_ != planner::kNoId) text += tr(" · in state %1").arg(reachState_);
    return text;
}

BackwardSearchModel::Kind BackwardSearchModel::kindAt(const QModelIndex& index) const {
    return index.isValid() && static_cast<const Item*>(index.internalPointer())->action ? Kind::Action
                                                                                       : Kind::Constraint;
}

std::int32_t BackwardSearchModel::idAt(const QModelIndex& index) const {
    return index.isValid() ? static_cast<const Item*>(index.internalPointer())->id : planner::kNoId;
}

bool BackwardSearchModel::isReference(const QModelIndex& index) const {
    return index.isValid() && static_cast<const Item*>(index.internalPointer())->reference;
}

QModelIndex BackwardSearchModel::indexOfConstraint(planner::ConstraintId id) const {
    const ConstraintInfo* c = findConstraint(id);
    return c && c->primary && c->primary->announced && shown(*c->primary) ? indexOf(c->primary)
                                                                          : QModelIndex();
}

QModelIndex BackwardSearchModel::indexOfAction(planner::ActionId id) const {
    const ActionInfo* a = findAction(id);
    return a && a->primary && a->primary->announced && shown(*a->primary) ? indexOf(a->primary)
                                                                          : QModelIndex();
}

QString BackwardSearchModel::constraintText(planner::ConstraintId id) const {
    const ConstraintInfo* c = findConstraint(id);
    return c ? c->text : QStringLiteral("#%1").arg(id);
}

QString BackwardSearchModel::actionName(planner::ActionId id) const {
    const ActionInfo* a = findAction(id);
    return a ? a->name : QStringLiteral("#%1").arg(id);
}

std::shared_ptr<const planner::ActionPayload> BackwardSearchModel::payload(planner::ActionId id) const {
    const ActionInfo* a = findAction(id);
    return a ? a->payload : nullptr;
}

planner::FailureDiagnosis BackwardSearchModel::diagnosis() const {
    planner::FailureDiagnosis d;
    if (reachState_ == planner::kNoId) return d;
    for (planner::ConstraintId g : goals_) {
        const ConstraintInfo& goal = constraints_[static_cast<std::size_t>(g)];
        if (goal.everReached) continue;
        planner::UnreachedGoal u{g, goal.text.toStdString(), {}};
        // Breadth-first over the unreachable part of the goal's backward cone (as core does).
        std::vector<planner::ConstraintId> cone;
        std::vector<std::uint8_t> seenC(constraints_.size(), 0), seenA(actions_.size(), 0);
        std::deque<planner::ConstraintId> work{g};
        seenC[static_cast<std::size_t>(g)] = 1;
        while (!work.empty() && cone.size() < kMaxCone) {
            const planner::ConstraintId c = work.front();
            work.pop_front();
            const ConstraintInfo* ci = findConstraint(c);
            if (!ci || flag(reached_, c)) continue;
            cone.push_back(c);
            for (planner::ActionId a : ci->achievers) {
                if (seenA[static_cast<std::size_t>(a)]) continue;
                seenA[static_cast<std::size_t>(a)] = 1;
                const ActionInfo* ai = findAction(a);
                if (!ai) continue;
                for (planner::ConstraintId p : ai->preconditions) {
                    if (p >= 0 && static_cast<std::size_t>(p) < seenC.size() && !seenC[static_cast<std::size_t>(p)]) {
                        seenC[static_cast<std::size_t>(p)] = 1;
                        work.push_back(p);
                    }
                }
            }
        }
        std::vector<planner::ConstraintId> frontier;
        for (planner::ConstraintId c : cone)
            if (constraints_[static_cast<std::size_t>(c)].achievers.empty()) frontier.push_back(c);
        if (frontier.empty()) frontier = cone;  // every candidate achiever waits on another: a cycle
        if (frontier.size() > kMaxFrontier) frontier.resize(kMaxFrontier);
        for (planner::ConstraintId c : frontier) {
            const ConstraintInfo& ci = constraints_[static_cast<std::size_t>(c)];
            planner::FrontierConstraint f{c, ci.text.toStdString(), static_cast<int>(ci.achievers.size()), {}};
            for (int s : ci.samplers) f.samplers.push_back(samplers_[static_cast<std::size_t>(s)]);
            u.frontier.push_back(std::move(f));
        }
        d.unreachedGoals.push_back(std::move(u));
    }
    return d;
}

}  // namespace hbf::gui
