#include "planner/backward/RelaxedConnectivityGraph.h"

#include "planner/model/Control.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>

namespace hbf::planner {
namespace {

template <typename T>
void ensureSize(std::vector<T>& v, size_t n, const T& fill = T()) {
    if (v.size() < n) v.resize(n, fill);
}

std::string effectText(const Problem& p, const Effect& e) {
    const Variable& v = p.variable(e.var);
    return v.name + " = " + (v.values.contains(e.value) ? v.values.label(e.value) : "?");
}

}  // namespace

RelaxedConnectivityGraph::RelaxedConnectivityGraph(Problem& problem, SearchObserver* observer)
    : problem_(problem), observer_(observer) {
    writers_.resize(static_cast<size_t>(problem.numVariables()));
    testReaders_.resize(static_cast<size_t>(problem.numVariables()));
    state_ = problem.initialState();
}

void RelaxedConnectivityGraph::growArrays() {
    const auto nc = static_cast<size_t>(problem_.constraints().size());
    const auto na = static_cast<size_t>(problem_.actions().size());
    if (inGraphC_.size() < nc) {
        const size_t n = std::max(nc, inGraphC_.size() * 2);
        ensureSize(inGraphC_, n, std::uint8_t{0});
        ensureSize(isGoal_, n, std::uint8_t{0});
        achievers_.resize(n);
        consumers_.resize(n);
        ensureSize(satC_, n, std::uint8_t{0});
        ensureSize(reachedC_, n, std::uint8_t{0});
        ensureSize(costC_, n, kInfinity);
        ensureSize(supporter_, n, kNoId);
    }
    if (inGraphA_.size() < na) {
        const size_t n = std::max(na, inGraphA_.size() * 2);
        ensureSize(inGraphA_, n, std::uint8_t{0});
        achieved_.resize(n);
        pre_.resize(n);
        ensureSize(remaining_, n, 0);
        ensureSize(costA_, n, kInfinity);
        ensureSize(accA_, n, 0.0);
        ensureSize(ownCost_, n, 0.0);
        ensureSize(costRemaining_, n, 0);
    }
}

void RelaxedConnectivityGraph::setGoal(const std::vector<ConstraintId>& goal) {
    goal_.clear();
    for (ConstraintId c : goal) {
        if (std::find(goal_.begin(), goal_.end(), c) == goal_.end()) goal_.push_back(c);
    }
    growArrays();
    for (ConstraintId c : goal_) {
        isGoal_[static_cast<size_t>(c)] = 1;
        addConstraint(c);
    }
    goalRemaining_ = 0;
    for (ConstraintId c : goal_) {
        if (!reached(c)) ++goalRemaining_;
    }
}

bool RelaxedConnectivityGraph::addConstraint(ConstraintId c) {
    if (!problem_.constraints().contains(c))
        throw std::logic_error("RelaxedConnectivityGraph: unknown constraint id " +
                               std::to_string(c));
    growArrays();
    if (inGraphC_[static_cast<size_t>(c)]) return false;
    inGraphC_[static_cast<size_t>(c)] = 1;
    constraintNodes_.push_back(c);
    ++version_;
    const ConstraintRegistry& reg = problem_.constraints();
    if (observer_) {
        const Constraint& k = reg.get(c);
        observer_->onEvent(ConstraintNodeAdded{c, k.describe(problem_),
                                               isGoal_[static_cast<size_t>(c)] != 0,
                                               k.kind() == ConstraintKind::Test});
    }
    const bool sat = reg.holds(c, state_);
    satC_[static_cast<size_t>(c)] = sat ? 1 : 0;
    reachedC_[static_cast<size_t>(c)] = 0;
    if (sat) {
        markReached(c);
        propagate();
    }
    // Link the actions already in the graph that achieve it.
    if (reg.isEquality(c)) {
        const VarId v = reg.eqVar(c);
        const ValueId x = reg.eqValue(c);
        for (ActionId a : writers_[static_cast<size_t>(v)]) {
            for (const Effect& e : problem_.actions().get(a).effects) {
                if (e.var == v && e.value == x) {
                    link(a, c);
                    break;
                }
            }
        }
    } else {
        const auto& vars = reg.get(c).variables();
        for (VarId v : vars) {
            if (v < 0 || v >= problem_.numVariables())
                throw std::logic_error("test constraint reads an unknown variable");
            testReaders_[static_cast<size_t>(v)].push_back(c);
        }
        if (!vars.empty()) {
            for (ActionId a : writers_[static_cast<size_t>(vars.front())]) {
                if (control_ && control_->shouldStop()) break;  // the search ends (setControl)
                if (testMadeTrueBy(c, a)) link(a, c);
            }
        }
    }
    return true;
}

bool RelaxedConnectivityGraph::testMadeTrueBy(ConstraintId c, ActionId a) {
    const Constraint& k = problem_.constraints().get(c);
    const Action& act = problem_.actions().get(a);
    for (VarId v : k.variables()) {
        bool written = false;
        for (const Effect& e : act.effects) written = written || e.var == v;
        if (!written) return false;
    }
    // Only the action's effects matter (it writes every variable the test reads), so the probe's
    // other values, taken from the current state, cannot change the answer.
    return k.holds(state_.apply(act.effects));
}

bool RelaxedConnectivityGraph::addAction(ActionId a, ConstraintId served) {
    growArrays();
    if (inGraphA_[static_cast<size_t>(a)]) {
        if (served != kNoId) link(a, served);
        return false;
    }
    const Action& act = problem_.actions().get(a);
    if (!(act.cost >= 0.0) || std::isinf(act.cost)) {
        throw std::invalid_argument("action '" + act.name + "' has a negative or non-finite cost");
    }
    for (const Effect& e : act.effects) {
        if (e.var < 0 || e.var >= problem_.numVariables() ||
            !problem_.variable(e.var).values.contains(e.value)) {
            throw std::invalid_argument("action '" + act.name +
                                        "' has an effect on an unknown variable or value");
        }
    }
    inGraphA_[static_cast<size_t>(a)] = 1;
    actionNodes_.push_back(a);
    ownCost_[static_cast<size_t>(a)] = act.cost;
    if (act.cost != static_cast<double>(static_cast<std::int64_t>(act.cost)) || act.cost > 1000.0)
        integerCosts_ = false;
    ++version_;
    for (ConstraintId p : act.preconditions) addConstraint(p);
    if (observer_) {
        ActionNodeAdded ev{a, act.name, act.preconditions, {}, act.payload};
        for (const Effect& e : act.effects) ev.effects.push_back(effectText(problem_, e));
        observer_->onEvent(ev);
    }
    pre_[static_cast<size_t>(a)] = act.preconditions;
    std::int32_t missing = 0;
    for (ConstraintId p : act.preconditions) {
        consumers_[static_cast<size_t>(p)].push_back(a);
        edges_++;
        if (!reached(p)) ++missing;
    }
    remaining_[static_cast<size_t>(a)] = missing;

    const ConstraintRegistry& reg = problem_.constraints();
    for (const Effect& e : act.effects) {
        auto& w = writers_[static_cast<size_t>(e.var)];
        if (w.empty() || w.back() != a) w.push_back(a);
        const ConstraintId c = reg.findEquality(e.var, e.value);
        if (c != kNoId && hasConstraint(c)) link(a, c);
    }
    std::vector<ConstraintId> checked;
    for (const Effect& e : act.effects) {
        for (ConstraintId t : testReaders_[static_cast<size_t>(e.var)]) {
            if (control_ && control_->shouldStop()) break;  // the search ends (setControl)
            if (std::find(checked.begin(), checked.end(), t) != checked.end()) continue;
            checked.push_back(t);
            if (testMadeTrueBy(t, a)) link(a, t);
        }
    }
    if (served != kNoId) {
        if (reg.isEquality(served)) {
            bool ok = false;
            for (const Effect& e : act.effects)
                ok = ok || (e.var == reg.eqVar(served) && e.value == reg.eqValue(served));
            if (!ok) {
                throw std::logic_error("a sampler for '" + problem_.describe(served) +
                                       "' yielded '" + act.name +
                                       "', whose effects do not achieve it");
            }
        }
        addConstraint(served);
        link(a, served);
    }
    return true;
}

void RelaxedConnectivityGraph::link(ActionId a, ConstraintId c) {
    auto& ach = achieved_[static_cast<size_t>(a)];
    if (std::find(ach.begin(), ach.end(), c) != ach.end()) return;
    ach.push_back(c);
    achievers_[static_cast<size_t>(c)].push_back(a);
    ++edges_;
    ++version_;
    newLinks_.emplace_back(a, c);
    if (observer_) observer_->onEvent(AchieverEdgeAdded{a, c});
    if (remaining_[static_cast<size_t>(a)] == 0 && !reached(c)) {
        markReached(c);
        propagate();
    }
}

void RelaxedConnectivityGraph::markReached(ConstraintId c) {
    reachedC_[static_cast<size_t>(c)] = 1;
    if (isGoal_[static_cast<size_t>(c)]) --goalRemaining_;
    stack_.push_back(c);
}

void RelaxedConnectivityGraph::propagate() {
    while (!stack_.empty()) {
        const ConstraintId c = stack_.back();
        stack_.pop_back();
        for (ActionId a : consumers_[static_cast<size_t>(c)]) {
            if (--remaining_[static_cast<size_t>(a)] != 0) continue;
            for (ConstraintId c2 : achieved_[static_cast<size_t>(a)]) {
                if (!reachedC_[static_cast<size_t>(c2)]) markReached(c2);
            }
        }
    }
}

void RelaxedConnectivityGraph::compile() {
    if (compiledVersion_ == version_) return;
    compiledVersion_ = version_;
    const size_t nc = inGraphC_.size();
    const size_t na = inGraphA_.size();
    consOff_.assign(nc + 1, 0);
    for (ConstraintId c : constraintNodes_)
        consOff_[static_cast<size_t>(c) + 1] =
            static_cast<std::int32_t>(consumers_[static_cast<size_t>(c)].size());
    for (size_t i = 0; i < nc; ++i) consOff_[i + 1] += consOff_[i];
    consIdx_.resize(static_cast<size_t>(consOff_[nc]));
    for (ConstraintId c : constraintNodes_) {
        const auto& v = consumers_[static_cast<size_t>(c)];
        std::copy(v.begin(), v.end(), consIdx_.begin() + consOff_[static_cast<size_t>(c)]);
    }
    achvOff_.assign(nc + 1, 0);
    for (ConstraintId c : constraintNodes_)
        achvOff_[static_cast<size_t>(c) + 1] =
            static_cast<std::int32_t>(achievers_[static_cast<size_t>(c)].size());
    for (size_t i = 0; i < nc; ++i) achvOff_[i + 1] += achvOff_[i];
    achvIdx_.resize(static_cast<size_t>(achvOff_[nc]));
    for (ConstraintId c : constraintNodes_) {
        const auto& v = achievers_[static_cast<size_t>(c)];
        std::copy(v.begin(), v.end(), achvIdx_.begin() + achvOff_[static_cast<size_t>(c)]);
    }
    achOff_.assign(na + 1, 0);
    preCount_.assign(na, 0);
    for (ActionId a : actionNodes_) {
        achOff_[static_cast<size_t>(a) + 1] =
            static_cast<std::int32_t>(achieved_[static_cast<size_t>(a)].size());
        preCount_[static_cast<size_t>(a)] =
            static_cast<std::int32_t>(pre_[static_cast<size_t>(a)].size());
    }
    for (size_t i = 0; i < na; ++i) achOff_[i + 1] += achOff_[i];
    preOff_.assign(na + 1, 0);
    for (size_t i = 0; i < na; ++i) preOff_[i + 1] = preOff_[i] + preCount_[i];
    preIdx_.resize(static_cast<size_t>(preOff_[na]));
    for (ActionId a : actionNodes_) {
        const auto& v = pre_[static_cast<size_t>(a)];
        std::copy(v.begin(), v.end(), preIdx_.begin() + preOff_[static_cast<size_t>(a)]);
    }
    achIdx_.resize(static_cast<size_t>(achOff_[na]));
    for (ActionId a : actionNodes_) {
        const auto& v = achieved_[static_cast<size_t>(a)];
        std::copy(v.begin(), v.end(), achIdx_.begin() + achOff_[static_cast<size_t>(a)]);
    }
}

void RelaxedConnectivityGraph::propagateCompiled() {
    while (!stack_.empty()) {
        const ConstraintId c = stack_.back();
        stack_.pop_back();
        for (std::int32_t i = consOff_[static_cast<size_t>(c)],
                          e = consOff_[static_cast<size_t>(c) + 1];
             i < e; ++i) {
            const ActionId a = consIdx_[static_cast<size_t>(i)];
            if (--remaining_[static_cast<size_t>(a)] != 0) continue;
            for (std::int32_t j = achOff_[static_cast<size_t>(a)],
                              f = achOff_[static_cast<size_t>(a) + 1];
                 j < f; ++j) {
                const ConstraintId c2 = achIdx_[static_cast<size_t>(j)];
                if (!reachedC_[static_cast<size_t>(c2)]) markReached(c2);
            }
        }
    }
}

void RelaxedConnectivityGraph::setState(const State& s) {
    state_ = s;
    growArrays();
    compile();
    goalRemaining_ = static_cast<std::int32_t>(goal_.size());
    const ConstraintRegistry& reg = problem_.constraints();
    for (ConstraintId c : constraintNodes_) {
        const bool sat = reg.holds(c, s);
        satC_[static_cast<size_t>(c)] = sat ? 1 : 0;
        reachedC_[static_cast<size_t>(c)] = 0;
    }
    for (ActionId a : actionNodes_) {
        remaining_[static_cast<size_t>(a)] = preCount_[static_cast<size_t>(a)];
    }
    for (ConstraintId c : constraintNodes_) {
        if (satC_[static_cast<size_t>(c)]) markReached(c);
    }
    for (ActionId a : actionNodes_) {
        if (preCount_[static_cast<size_t>(a)] != 0) continue;
        for (ConstraintId c2 : achieved_[static_cast<size_t>(a)]) {
            if (!reachedC_[static_cast<size_t>(c2)]) markReached(c2);
        }
    }
    propagateCompiled();
}

void RelaxedConnectivityGraph::computeCosts(bool useMax) {
    // Generalised Dijkstra (Knuth 1977): a constraint's cost is final when popped; an action's cost
    // is known when its last precondition is popped. Ties pop in insertion order (bucket queue) or
    // by constraint id (heap), both deterministic.
    costsUseMax_ = useMax;
    compile();
    for (ConstraintId c : constraintNodes_) {
        costC_[static_cast<size_t>(c)] = kInfinity;
        supporter_[static_cast<size_t>(c)] = kNoId;
    }
    for (ActionId a : actionNodes_) {
        costA_[static_cast<size_t>(a)] = kInfinity;
        accA_[static_cast<size_t>(a)] = 0.0;
        costRemaining_[static_cast<size_t>(a)] = preCount_[static_cast<size_t>(a)];
    }
    using Entry = std::pair<double, ConstraintId>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    for (auto& b : buckets_) b.clear();
    // h_add sums can grow far beyond any plan length on a deep graph (p5: a 13 s stall sweeping
    // empty buckets, uncancellable): costs from kMaxBucket on go to the heap, which pops after
    // every bucket (all of them hold smaller costs), so the order stays that of Dijkstra.
    constexpr size_t kMaxBucket = size_t{1} << 14;
    auto push = [&](double k, ConstraintId c) {
        if (integerCosts_ && k < static_cast<double>(kMaxBucket)) {
            const auto i = static_cast<size_t>(k);
            if (buckets_.size() <= i) buckets_.resize(i + 1);
            buckets_[i].push_back(c);
        } else {
            heap.emplace(k, c);
        }
    };
    auto relaxFrom = [&](ActionId a) {
        const double ca = costA_[static_cast<size_t>(a)];
        for (std::int32_t j = achOff_[static_cast<size_t>(a)],
                          f = achOff_[static_cast<size_t>(a) + 1];
             j < f; ++j) {
            const ConstraintId c2 = achIdx_[static_cast<size_t>(j)];
            if (ca < costC_[static_cast<size_t>(c2)]) {
                costC_[static_cast<size_t>(c2)] = ca;
                supporter_[static_cast<size_t>(c2)] = a;
                push(ca, c2);
            }
        }
    };
    auto settle = [&](double k, ConstraintId c) {
        if (k > costC_[static_cast<size_t>(c)]) return;  // a stale entry
        for (std::int32_t i = consOff_[static_cast<size_t>(c)],
                          e = consOff_[static_cast<size_t>(c) + 1];
             i < e; ++i) {
            const ActionId a = consIdx_[static_cast<size_t>(i)];
            double& acc = accA_[static_cast<size_t>(a)];
            acc = useMax ? std::max(acc, k) : acc + k;
            if (--costRemaining_[static_cast<size_t>(a)] != 0) continue;
            costA_[static_cast<size_t>(a)] = acc + ownCost_[static_cast<size_t>(a)];
            relaxFrom(a);
        }
    };
    for (ConstraintId c : constraintNodes_) {
        if (satC_[static_cast<size_t>(c)]) {
            costC_[static_cast<size_t>(c)] = 0.0;
            push(0.0, c);
        }
    }
    for (ActionId a : actionNodes_) {
        if (preCount_[static_cast<size_t>(a)] == 0) {
            costA_[static_cast<size_t>(a)] = ownCost_[static_cast<size_t>(a)];
            relaxFrom(a);
        }
    }
    if (integerCosts_) {
        // Costs are integers and only grow along the queue: sweep the buckets in order (a bucket
        // may receive entries while it is swept, with zero-cost actions).
        for (size_t i = 0; i < buckets_.size(); ++i) {
            for (size_t j = 0; j < buckets_[i].size(); ++j)
                settle(static_cast<double>(i), buckets_[i][j]);
        }
    }
    while (!heap.empty()) {
        const auto [k, c] = heap.top();
        heap.pop();
        settle(k, c);
    }
    goalCost_ = 0.0;
    for (ConstraintId g : goal_) {
        const double cg = costC_[static_cast<size_t>(g)];
        goalCost_ = useMax ? std::max(goalCost_, cg) : goalCost_ + cg;
    }
}

}  // namespace hbf::planner
