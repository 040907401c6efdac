// Not part of the suite: a trace of the forward search on one scene, for diagnosis.
//   HBF_SCENE=scenes/paper/p5_crowded.json HBF_SEED=1 HBF_TIME=10 manipulation_tests
//      --gtest_also_run_disabled_tests --gtest_filter='*TraceScene*'
// prints every expanded state (h, creating actions) and its approximate (relaxed) plan.
#include "PlanHelpers.h"

#include "planner/SearchObserver.h"

#include <iostream>
#include <map>

using namespace hbf;
using namespace hbf::manipulation;
using namespace hbf::manipulation::test;

namespace {

class Tracer final : public planner::SearchObserver {
  public:
    explicit Tracer(const planner::Problem& p) : p_(p) {}
    void onEvent(const planner::SearchEvent& e) override {
        if (const auto* x = std::get_if<planner::StateExpanded>(&e)) {
            std::cout << "expand s" << x->id << " (parent s" << x->parent << ", gen "
                      << x->generation << ") h=" << x->h << " succ=" << x->successors << " via:";
            for (planner::ActionId a : x->creatingActions)
                std::cout << " " << p_.actions().get(a).name;
            std::cout << "\n";
        } else if (const auto* x = std::get_if<planner::SamplerCalled>(&e)) {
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
