// Not part of the suite: a trace of the forward search on one scene, for diagnosis.
//   HBF_SCENE=scenes/paper/p5_crowded.json HBF_SEED=1 HBF_TIME=10 manipulation_tests
//      --gtest_also_run_disabled_tests --gtest_filter='*TraceScene*'
// prints every expanded state (h, creating actions) and its approximate (relaxed) plan.
#include "PlanHelpers.h"

#include "geometry/Pose.h"
#include "manipulation/ManipulationPayload.h"
#include "planner/events/SearchObserver.h"

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <set>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

class Tracer final : public planner::SearchObserver {
  public:
    explicit Tracer(const planner::Problem& p) : p_(p) {}
    void onEvent(const planner::SearchEvent& e) override {
        if (const auto* x = std::get_if<planner::ActionNodeAdded>(&e)) {
            pre_[x->id] = x->preconditions;
            static const char* act = std::getenv("HBF_TRACE_ACTION");
            if (act && x->name == act) {
                const auto* m = dynamic_cast<const ManipulationPayload*>(x->payload.get());
                if (m) {
                    std::cout << "ACTION " << x->name << " object after "
                              << m->objectAfter.translation().transpose() << " yaw "
                              << geometry::yawOf(m->objectAfter) << " path";
                    for (const auto& q : m->path) std::cout << " [" << q.transpose() << "]";
                    std::cout << "\n";
                }
            }
            return;
        }
        if (const auto* x = std::get_if<planner::AchieverEdgeAdded>(&e)) {
            ach_[x->constraint].push_back(x->action);
            return;
        }
        if (const auto* x = std::get_if<planner::GraphReachability>(&e)) {
            static const char* watch = std::getenv("HBF_TRACE_STATE");
            if (!watch || std::atoi(watch) != x->state) return;
            std::set<planner::ConstraintId> reached(x->reached.begin(), x->reached.end());
            std::set<planner::ConstraintId> seen;
            std::function<void(planner::ConstraintId, int)> why = [&](planner::ConstraintId c,
                                                                      int depth) {
                if (reached.count(c) || !seen.insert(c).second || depth > 4) return;
                std::cout << std::string(2 * depth + 4, ' ') << "unreached "
                          << p_.constraints().get(c).describe(p_) << " (" << ach_[c].size()
                          << " achievers)\n";
                int shown = 0;
                for (planner::ActionId a : ach_[c]) {
                    if (++shown > 4) break;
                    std::cout << std::string(2 * depth + 6, ' ') << p_.actions().get(a).name
                              << " needs:";
                    for (planner::ConstraintId q : pre_[a])
                        if (!reached.count(q))
                            std::cout << " " << p_.constraints().get(q).describe(p_);
                    std::cout << "\n";
                    for (planner::ConstraintId q : pre_[a]) why(q, depth + 1);
                }
            };
            for (planner::ConstraintId g : p_.goal()) why(g, 0);
            // HBF_TRACE_PREFIX=Move(q24: every action of that name prefix the state's graph
            // has not reached, with its unreached preconditions.
            static const char* prefix = std::getenv("HBF_TRACE_PREFIX");
            if (prefix) {
                std::set<planner::ActionId> done(x->reachedActions.begin(),
                                                 x->reachedActions.end());
                for (const auto& [a, pres] : pre_) {
                    const std::string& name = p_.actions().get(a).name;
                    if (name.rfind(prefix, 0) != 0) continue;
                    std::cout << "    " << (done.count(a) ? "reached " : "UNREACHED ") << name
                              << " needs:";
                    for (planner::ConstraintId q : pres)
                        if (!reached.count(q))
                            std::cout << " " << p_.constraints().get(q).describe(p_);
                    std::cout << "\n";
                }
            }
            return;
        }
        if (const auto* x = std::get_if<planner::StateExpanded>(&e)) {
            std::cout << "expand s" << x->id << " (parent s" << x->parent << ", gen "
                      << x->generation << ") h=" << x->h << " succ=" << x->successors << " via:";
            for (planner::ActionId a : x->creatingActions)
                std::cout << " " << p_.actions().get(a).name;
            std::cout << "\n";
        } else if (const auto* x = std::get_if<planner::SamplerCalled>(&e)) {
            static const char* watch = std::getenv("HBF_TRACE_STATE");
            if (watch && std::atoi(watch) == x->state) {
                std::cout << "    call " << x->samplerName << " for "
                          << p_.constraints().get(x->constraint).describe(p_) << ": yielded "
                          << x->actionsYielded << " (" << x->newActions << " new), "
                          << x->stats.accepted << "/" << x->stats.tried << ";";
                for (const auto& [why, n] : x->stats.rejected) std::cout << " " << why << " " << n;
                std::cout << "\n";
            }
            Row& r = samplers_[x->samplerName];
            ++r.calls;
            r.yielded += x->actionsYielded;
            r.fresh += x->newActions;
            r.stats.merge(x->stats);
        } else if (const auto* x = std::get_if<planner::ApproximatePlan>(&e)) {
            if (x->actions == last_) return;
            last_ = x->actions;
            std::cout << "  plan s" << x->state << " h=" << x->h << ":";
            for (planner::ActionId a : x->actions) std::cout << " " << p_.actions().get(a).name;
            std::cout << "\n";
            // HBF_TRACE_PRE=1: each action of the plan with its preconditions.
            static const char* pre = std::getenv("HBF_TRACE_PRE");
            if (!pre) return;
            std::set<planner::ConstraintId> needed;
            for (planner::ActionId a : x->actions)
                for (planner::ConstraintId q : p_.actions().get(a).preconditions) needed.insert(q);
            for (planner::ConstraintId g : p_.goal()) needed.insert(g);
            for (planner::ActionId a : x->actions) {
                std::cout << "    " << p_.actions().get(a).name << " needs:";
                for (planner::ConstraintId q : p_.actions().get(a).preconditions)
                    std::cout << " " << p_.constraints().get(q).describe(p_);
                std::cout << "; achieves:";
                for (planner::ConstraintId q : needed) {
                    const auto& v = ach_[q];
                    if (std::find(v.begin(), v.end(), a) != v.end())
                        std::cout << " " << p_.constraints().get(q).describe(p_);
                }
                std::cout << "\n";
            }
        }
    }

    void summary() const {
        for (const auto& [name, r] : samplers_) {
            std::cout << name << ": " << r.calls << " calls, " << r.yielded << " yielded, "
                      << r.fresh << " new, " << r.stats.accepted << "/" << r.stats.tried
                      << " accepted;";
            for (const auto& [why, n] : r.stats.rejected)
                std::cout << " " << why << " " << n << ";";
            std::cout << "\n";
        }
    }

  private:
    struct Row {
        long calls = 0, yielded = 0, fresh = 0;
        planner::SamplerStats stats;
    };
    std::map<std::string, Row> samplers_;
    const planner::Problem& p_;
    std::vector<planner::ActionId> last_;
    std::map<planner::ActionId, std::vector<planner::ConstraintId>> pre_;
    std::map<planner::ConstraintId, std::vector<planner::ActionId>> ach_;
};

}  // namespace

TEST(ManipulationTrace, DISABLED_TraceScene) {
    const char* f = std::getenv("HBF_SCENE");
    if (!f) GTEST_SKIP();
    const char* seed = std::getenv("HBF_SEED");
    const char* time = std::getenv("HBF_TIME");
    TabletopProblem tp = buildTabletopProblem(loadExample(f));
    planner::PlannerOptions options;
    options.seed = seed ? std::strtoull(seed, nullptr, 10) : 1;
    Tracer tracer(*tp.problem);
    planner::Planner planner(options);
    planner.setObserver(&tracer);
    planner::Control control;
    control.setTimeLimit(time ? std::atof(time) : 10.0);
    const planner::Result r = planner.solve(*tp.problem, control);
    tracer.summary();
    for (const auto& [name, value] : tp.problem->domainStatistics())
        std::cout << name << " = " << value << "\n";
    std::cout << planner::toString(r.status) << " " << r.plan.size() << " actions\n"
              << planText(r) << r.diagnosis.summary << "\n";
}
