#include "planner/backward/BackwardSearch.h"

#include <algorithm>
#include <stdexcept>

namespace hbf::planner {
namespace {
const std::vector<int> kNoSamplers;
}

// The backward search's random stream within the run's seed (the forward search has its own).
constexpr std::uint64_t kBackwardStream = 0x5A4D;

BackwardSearch::BackwardSearch(Problem& problem, const SearchParams& params, std::uint64_t seed,
                               Control& control, SearchObserver* observer)
    : problem_(problem),
      params_(params),
      control_(control),
      observer_(observer),
      rng_(Rng(seed).fork(kBackwardStream)),
      graph_(problem, observer) {
    greedy_ = params.greedyGrowth;
    graph_.setGoal(problem.goal());
    graph_.setControl(&control_);
}

const std::vector<int>& BackwardSearch::samplersOf(ConstraintId c) const {
    if (c < 0 || static_cast<size_t>(c) >= samplersOf_.size()) return kNoSamplers;
    return samplersOf_[static_cast<size_t>(c)];
}

void BackwardSearch::ensureSamplers(ConstraintId c) {
    const auto n = static_cast<size_t>(problem_.constraints().size());
    if (samplersCreated_.size() < n) {
        samplersCreated_.resize(n, 0);
        samplersOf_.resize(n);
    }
    if (samplersCreated_[static_cast<size_t>(c)]) return;
    samplersCreated_[static_cast<size_t>(c)] = 1;
    auto created = problem_.samplers().create(c, problem_.constraints().get(c), problem_);
    for (auto& s : created) {
        SamplerRecord rec;
        rec.name = s->name();
        rec.schedule = s->schedule();
        rec.sampler = std::move(s);
        rec.constraint = c;
        // Forked in creation order, which is deterministic: every sampler has its own stream.
        rec.rng = rng_.fork(static_cast<std::uint64_t>(samplers_.size()));
        samplersOf_[static_cast<size_t>(c)].push_back(static_cast<int>(samplers_.size()));
        samplers_.push_back(std::move(rec));
    }
}

void BackwardSearch::activateConstraint(ConstraintId c) {
    work_.push_back(c);
}
void BackwardSearch::activateAction(ActionId a) {
    work_.push_back(~a);
}

void BackwardSearch::drainActivation() {
    const bool greedy = greedyWalk_;
    const auto nc = static_cast<size_t>(problem_.constraints().size());
    const auto na = static_cast<size_t>(problem_.actions().size());
    if (activeC_.size() < nc) activeC_.resize(nc * 2 + 16, -1);
    if (activeA_.size() < na) activeA_.resize(na * 2 + 16, -1);
    // The walk does not change the graph, so the compiled arrays stay valid during it.
    const bool compiled = graph_.compiledIsCurrent();
    while (workHead_ < work_.size()) {
        const std::int32_t item = work_[workHead_++];
        if (item < 0) {
            const ActionId a = ~item;
            if (activeA_[static_cast<size_t>(a)] == stamp_) continue;
            activeA_[static_cast<size_t>(a)] = stamp_;
            if (greedy && graph_.actionReached(a)) {
                greedyCut_ = true;
                continue;
            }
            if (compiled) {
                for (auto [it, end] = graph_.compiledPreconditions(a); it != end; ++it) {
                    if (activeC_[static_cast<size_t>(*it)] != stamp_) work_.push_back(*it);
                }
            } else {
                for (ConstraintId p : graph_.preconditions(a)) {
                    if (activeC_[static_cast<size_t>(p)] != stamp_) work_.push_back(p);
                }
            }
        } else {
            const ConstraintId c = item;
            if (activeC_[static_cast<size_t>(c)] == stamp_) continue;
            activeC_[static_cast<size_t>(c)] = stamp_;
            // A constraint that holds in s needs no achiever (the author never activates start
            // vertices); in greedy mode neither does one already reachable.
            if (graph_.satisfied(c)) continue;
            if (greedy && graph_.reached(c)) {
                greedyCut_ = true;
                continue;
            }
            ensureSamplers(c);
            for (int i : samplersOf_[static_cast<size_t>(c)]) {
                SamplerRecord& rec = samplers_[static_cast<size_t>(i)];
                if (!rec.exhausted && rec.queuedStamp != stamp_) {
                    rec.queuedStamp = stamp_;
                    queue_.push_back(i);
                }
            }
            if (compiled) {
                for (auto [it, end] = graph_.compiledAchievers(c); it != end; ++it) {
                    if (activeA_[static_cast<size_t>(*it)] != stamp_) work_.push_back(~*it);
                }
            } else {
                for (ActionId a : graph_.achievers(c)) {
                    if (activeA_[static_cast<size_t>(a)] != stamp_) work_.push_back(~a);
                }
            }
        }
    }
    work_.clear();
    workHead_ = 0;
}

BackwardSearch::Growth BackwardSearch::beginGrowth(const State& s, int generation) {
    ++stamp_;
    ++growths_;
    graph_.setState(s);
    queue_.clear();
    // Greedy growth (the author's greedy=True) walks only the unreached part of the backward cone
    // and stops once the goal is reachable. Two additions (docs/algorithm.md, choice 6): a
    // regeneration (generation >= 2) walks the whole cone, reached constraints too, with its own
    // small budget, so that it draws new samples although the goal is already reachable; and a
    // greedy walk that empties its queue without reaching the goal, having skipped reached
    // constraints, falls back to the whole cone (their samplers may yield what is missing), so
    // that "exhausted" -- and so "infeasible" -- is only ever concluded from a full walk.
    Growth g;
    g.regrowth = greedy_ && generation >= 2 && params_.regrowthCallsPerExpansion > 0;
    g.stopAtReachability = greedy_ && !g.regrowth;
    greedyWalk_ = g.stopAtReachability;
    greedyCut_ = false;
    for (ConstraintId goal : graph_.goal()) activateConstraint(goal);
    drainActivation();
    if (g.regrowth) {
        // A regrowth's small budget goes to the samplers that have waited longest (the least
        // recently working first), so successive regrowths cover the whole cone (item 14).
        std::stable_sort(queue_.begin(), queue_.end(), [&](int a, int b) {
            return samplers_[static_cast<size_t>(a)].lastWork <
                   samplers_[static_cast<size_t>(b)].lastWork;
        });
    }
    const std::int64_t perExpansion =
        g.regrowth ? params_.regrowthCallsPerExpansion : params_.samplerCallsPerExpansion;
    const int rounds = g.regrowth ? generation - 1 : std::max(1, generation);
    g.budget = perExpansion > 0 ? perExpansion * rounds : -1;
    return g;
}

bool BackwardSearch::walkWholeCone(Growth& g) {
    if (!greedyWalk_ || !greedyCut_ || graph_.goalReached()) return false;
    // The greedy walk found nothing more; walk the whole cone before giving up.
    greedyWalk_ = false;
    greedyCut_ = false;
    g.skippedLive = false;
    ++stamp_;
    for (ConstraintId goal : graph_.goal()) activateConstraint(goal);
    drainActivation();
    return true;
}

StateSlot& BackwardSearch::slot(StateId id) {
    if (id < 0) throw std::invalid_argument("BackwardSearch: negative state id");
    if (slots_.size() <= static_cast<size_t>(id)) slots_.resize(static_cast<size_t>(id) + 1);
    return slots_[static_cast<size_t>(id)];
}

GrowthResult BackwardSearch::grow(const State& s, StateId id, int generation) {
    Growth g = beginGrowth(s, generation);
    GrowthResult result;
    for (;;) {
        if (queue_.empty()) {
            if (walkWholeCone(g)) continue;
            break;
        }
        if (control_.shouldStop()) {
            result.stopped = true;
            break;
        }
        if (g.stopAtReachability && graph_.goalReached()) {
            g.skippedLive = true;
            break;
        }
        if (g.budget >= 0 && result.workingCalls >= g.budget) {
            g.budgetHit = true;
            break;
        }
        const int index = queue_.front();
        queue_.pop_front();
        ++queuePops_;
        SamplerRecord& rec = samplers_[static_cast<size_t>(index)];
        rec.queuedStamp = -1;
        if (greedyWalk_ && graph_.reached(rec.constraint)) {
            g.skippedLive = true;
            continue;
        }
        if (rec.schedule == SamplerSchedule::OncePerGrowth && rec.lastCall == growths_) {
            g.deferred = true;  // it drew in this growth already: it waits for the next one
            continue;
        }
        if (!control_.awaitSamplerCall()) {
            result.stopped = true;
            break;
        }
        callSampler(index, s, id, g, result);
    }
    result.goalReachable = graph_.goalReached();
    // Exhausted means no sampler relevant from s can add anything: the whole cone was walked and
    // its queue emptied. A greedy walk that skipped reached constraints (or stopped at
    // reachability) did not look at their samplers, which may still yield achievers of the
    // unreached ones (e.g. a pose sampled for one constraint that satisfies a test of another):
    // it is never exhausted, so "infeasible" is only reported after a full walk. Neither is a
    // growth in which a live sampler waits for the next growth.
    result.exhausted = queue_.empty() && !g.budgetHit && !result.stopped && !g.skippedLive &&
                       !greedyCut_ && !g.deferred;
    return result;
}

void BackwardSearch::callSampler(int index, const State& s, StateId id, Growth& g,
                                 GrowthResult& result) {
    SamplerRecord& rec = samplers_[static_cast<size_t>(index)];
    SamplerContext ctx{problem_, s, id, rec.rng, control_, &slot(id), true};
    SampleBatch batch = rec.sampler->next(ctx);
    const bool idle = batch.status == SampleStatus::Idle;
    if (idle && !batch.actions.empty())
        throw std::logic_error("sampler '" + rec.name + "' returned actions in an idle batch");
    rec.lastCall = growths_;
    if (!idle) {
        ++result.workingCalls;
        rec.lastWork = growths_;
    }
    ++result.samplerCalls;
    ++samplerCalls_;
    ++rec.calls;
    samplesTried_ += batch.stats.tried;
    samplesAccepted_ += batch.stats.accepted;
    rec.total.merge(batch.stats);
    rec.exhausted = batch.exhausted();

    int newActions = 0;
    const int yielded = static_cast<int>(batch.actions.size());
    addActions(batch.actions, rec.constraint, newActions, result);
    // Adding actions may have created samplers (and moved the records): look it up again.
    SamplerRecord& after = samplers_[static_cast<size_t>(index)];
    if (observer_) {
        observer_->onEvent(SamplerCalled{index, after.name, after.constraint, id, batch.stats,
                                         yielded, newActions, after.exhausted});
    }
    if (after.exhausted) return;
    if (idle || after.schedule == SamplerSchedule::OncePerGrowth) {
        // Nothing more to do for this state in this growth: it waits for the next growth.
        g.deferred = true;
    } else if (after.queuedStamp != stamp_) {
        after.queuedStamp = stamp_;
        queue_.push_back(index);
    }
}

void BackwardSearch::addActions(std::vector<Action>& actions, ConstraintId served, int& newActions,
                                GrowthResult& result) {
    for (Action& action : actions) {
        // Each new action is tested against every test constraint that reads what it writes
        // (CollisionFree: a swept-volume check each), so a batch can take longer than the
        // 100 ms cancel bound: stop between actions (docs/reliability.md).
        if (control_.shouldStop()) {
            result.stopped = true;
            break;
        }
        const ActionId a = problem_.actions().add(std::move(action)).first;
        graph_.clearNewLinks();
        if (graph_.addAction(a, served)) ++newActions;
        for (const auto& [la, lc] : graph_.newLinks()) {
            if (static_cast<size_t>(lc) < activeC_.size() &&
                activeC_[static_cast<size_t>(lc)] == stamp_)
                activateAction(la);
        }
        drainActivation();
    }
    graph_.clearNewLinks();
}

}  // namespace hbf::planner
