// Blocks-world "restack" (issue 3): reverse a tower of height H among N blocks, with both forward
// searches and H_0 / H_FF. Numbers and the reference go to docs/benchmarks.md.
#include "blocksworld/BlocksWorldDomain.h"
#include "planner/Planner.h"

#include <benchmark/benchmark.h>

using namespace hbf::planner;
using namespace hbf::blocksworld;

static void BM_Restack(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const int h = static_cast<int>(state.range(1));
    PlannerOptions options;
    options.search = state.range(2) == 0 ? SearchKind::GreedyBestFirst : SearchKind::HillClimbing;
    options.heuristic = state.range(3) == 0 ? HeuristicKind::Ff : HeuristicKind::Zero;
    options.seed = 1;
    options.with("search.greedy_growth", state.range(4) == 1 ? 1.0 : 0.0);
    const BlocksWorldDomain domain(restackSpec(n, h));
    Result last;
    for (auto _ : state) {
        auto problem = domain.makeProblem();  // part of the measured time: the graph starts empty
        Control control;
        control.setTimeLimit(60.0);
        last = Planner(options).solve(*problem, control);
        benchmark::DoNotOptimize(last.plan.data());
    }
    if (!last.solved()) state.SkipWithError(("not solved: " + last.message).c_str());
    state.counters["length"] = static_cast<double>(last.plan.size());
    state.counters["visited"] = static_cast<double>(last.stats.statesVisited);
    state.counters["expanded"] = static_cast<double>(last.stats.statesExpanded);
    state.counters["graph_actions"] = static_cast<double>(last.stats.graphActions);
    state.SetLabel(std::string(toString(options.search)) + "/" + toString(options.heuristic) +
                   (state.range(4) == 1 ? "/greedy-growth" : ""));
}

// Args: N, H, search (0 gbfs, 1 hill), heuristic (0 ff, 1 zero), growth (0 default, 1 greedy).
static void restackArgs(benchmark::internal::Benchmark* b) {
    for (int search : {0, 1}) {
        for (int heuristic : {0, 1}) {
            for (int h : {5, 10, 20, 40, 80}) {
                // H_0 gives no guidance (breadth-first over helpful actions): 20/10 already takes
                // seconds, 40/20 does not finish in minutes, as in the paper's H_0 column.
                if (heuristic == 1 && h > 10) continue;
                b->Args({2 * h, h, search, heuristic, 0});
            }
        }
    }
    for (int search : {0, 1}) {
        for (int h : {5, 10, 20, 40, 80}) b->Args({2 * h, h, search, 0, 1});
    }
}
BENCHMARK(BM_Restack)->Apply(restackArgs)->Unit(benchmark::kMillisecond)->MinTime(0.5);
