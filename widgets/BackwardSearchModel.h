#pragma once

#include "planner/model/ActionPayload.h"
#include "planner/model/Ids.h"
#include "planner/Result.h"
#include "planner/events/SearchEvent.h"

#include <QAbstractItemModel>
#include <QStringList>

#include <deque>
#include <memory>
#include <vector>

namespace hbf::gui {

// The Backward search dock: the relaxed connectivity graph as it grows, unrolled
// into a tree. The top level holds the goal constraints; under a constraint are the actions that
// achieve it, under an action its own constraints (preconditions). The graph is not a tree (a
// constraint serves many actions, and there are cycles), so each node is expanded once, at its
// first occurrence; later occurrences are leaves marked as references (isReference), which keeps
// the tree finite and its size linear in the number of edges.
//
// Nodes are styled by the latest GraphReachability event: satisfied in the forward state the graph
// was last grown for, reachable under the delete relaxation, or unreachable. Events come in the
// runner's 50 ms batches; each batch appends rows with one beginInsertRows per parent that gains
// children (a new node arrives with its subtree already in place), never a reset.
//
// History: the graph grows by additions only, so the graph as it was after the first L events is
// the part of this tree born in them (every node remembers the event that made it; children are in
// birth order). showAt(L, reachability) shows that part, styled by the reachability of that moment,
// with one model reset; showLive() returns to the whole graph. Events that arrive while a past
// moment is shown are taken in but not shown.
class BackwardSearchModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { Node, Status, Count, ColumnCount };
    enum class Kind { Constraint, Action };
    enum class NodeStatus { Unknown, Satisfied, Reachable, Unreachable };
    enum Role {
        KindRole = Qt::UserRole + 1,  // int(Kind)
        IdRole,                       // constraint or action id
        StatusRole,                   // int(NodeStatus)
        ReferenceRole,                // true for a repeated occurrence (a leaf)
    };

    explicit BackwardSearchModel(QObject* parent = nullptr);
    ~BackwardSearchModel() override;

    void clear();
    void addEvents(const std::vector<planner::SearchEvent>& events);
    // Shows the graph after the first `events` events of the run, styled by `reachability` (the
    // GraphReachability of that moment; empty ids for none). One reset.
    void showAt(std::int64_t events, const planner::GraphReachability& reachability);
    void showLive();
    bool isLive() const { return limit_ < 0; }
    std::int64_t eventsSeen() const { return seq_; }
    // A key for a node occurrence (stable for the run, across showAt/showLive; -1 for an invalid
    // index), and the index of a key when that occurrence is shown (invalid otherwise).
    std::int64_t keyOf(const QModelIndex& index) const;
    QModelIndex indexOfKey(std::int64_t key) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    // --- what the panel, the ghosts and the tests ask ---
    // Counts of what is shown (the whole graph when live).
    int constraintCount() const;
    int actionCount() const;
    int satisfiedCount() const { return satisfiedCount_; }
    int reachedCount() const { return reachedCount_; }
    int reachedActionCount() const { return reachedActionCount_; }
    // Rows in the tree (occurrences), for the responsiveness test.
    int occurrenceCount() const { return static_cast<int>(items_.size()); }
    planner::StateId reachabilityState() const { return reachState_; }
    // "1203 constraints (40 satisfied, 310 reachable) · 2210 actions (900 reachable)".
    QString countsText() const;

    Kind kindAt(const QModelIndex& index) const;
    std::int32_t idAt(const QModelIndex& index) const;  // kNoId for an invalid index
    bool isReference(const QModelIndex& index) const;
    // The first occurrence of a constraint or action (the one with its subtree); invalid if the
    // node is not in the tree.
    QModelIndex indexOfConstraint(planner::ConstraintId id) const;
    QModelIndex indexOfAction(planner::ActionId id) const;
    QString constraintText(planner::ConstraintId id) const;
    QString actionName(planner::ActionId id) const;
    // The domain data of an action seen in this run (null when unknown or when it has none).
    std::shared_ptr<const planner::ActionPayload> payload(planner::ActionId id) const;
    NodeStatus constraintStatus(planner::ConstraintId id) const;

    // "Why it failed" for a run in progress (paused): the same analysis core's Planner makes when a
    // run ends without a plan (Result::diagnosis), on what this model has seen: goal constraints
    // never reachable in any state the graph was grown for, the unreachable constraints at the end
    // of their backward cone in the latest state, and what those constraints' samplers did.
    planner::FailureDiagnosis diagnosis() const;

signals:
    // Counts or the reachability state changed (once per batch at most).
    void countsChanged();

private:
    struct Item {
        Item* parent = nullptr;
        int row = 0;
        bool action = false;
        bool reference = false;
        bool announced = false;  // in its parent's children (it existed before the current batch)
        std::int64_t born = 0;   // 1 + the index of the event that made it
        std::int64_t slot = 0;   // its place in items_ (its key)
        int stagedSlot = -1;     // its entry in staged_ during a batch
        std::int32_t id = planner::kNoId;
        std::vector<Item*> children;
    };
    struct ConstraintInfo {
        bool known = false;
        bool goal = false;
        bool test = false;
        bool everReached = false;
        QString text;
        std::vector<planner::ActionId> achievers;
        std::vector<std::int64_t> achieverBorn;  // the event of each achiever edge (1-based)
        Item* primary = nullptr;
        std::vector<Item*> occurrences;
        std::vector<int> samplers;
    };
    struct ActionInfo {
        bool known = false;
        QString name;
        std::vector<planner::ConstraintId> preconditions;
        QStringList effects;
        std::shared_ptr<const planner::ActionPayload> payload;
        Item* primary = nullptr;
        std::vector<Item*> occurrences;
    };

    ConstraintInfo& constraintInfo(planner::ConstraintId id);
    ActionInfo& actionInfo(planner::ActionId id);
    const ConstraintInfo* findConstraint(planner::ConstraintId id) const;
    const ActionInfo* findAction(planner::ActionId id) const;
    Item* addChild(Item* parent, bool action, std::int32_t id);
    void expandPending();
    void commitInserts();
    void applyReachability(const planner::GraphReachability& r);
    void setFlags(const planner::GraphReachability& r);
    bool shown(const Item& item) const { return limit_ < 0 || item.born <= limit_; }
    int shownChildren(const Item& item) const;
    int shownAchievers(const ConstraintInfo& c) const;
    NodeStatus statusOf(const Item& item) const;
    QModelIndex indexOf(const Item* item, int column = 0) const;

    Item root_;
    std::deque<Item> items_;  // stable addresses: indexes point at them
    std::size_t committed_ = 0;  // items_[0, committed_) are announced
    std::vector<Item*> toExpand_;
    std::vector<std::pair<Item*, std::vector<Item*>>> staged_;  // new rows of announced parents
    std::vector<ConstraintInfo> constraints_;
    std::vector<ActionInfo> actions_;
    std::vector<planner::ConstraintId> goals_;
    std::vector<planner::SamplerReport> samplers_;
    std::vector<std::uint8_t> satisfied_, reached_, actionReached_;
    int constraintCount_ = 0, actionCount_ = 0;
    int satisfiedCount_ = 0, reachedCount_ = 0, reachedActionCount_ = 0;
    planner::StateId reachState_ = planner::kNoId;
    std::int64_t seq_ = 0;     // events taken in
    std::int64_t limit_ = -1;  // events shown; -1: all (live)
    std::vector<std::int64_t> constraintBorn_, actionBorn_;  // ascending, one per node
    planner::GraphReachability latest_;  // the newest reachability, kept while a past one shows
};

}  // namespace hbf::gui
