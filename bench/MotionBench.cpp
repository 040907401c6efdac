// RRT-Connect for the Panda reaching over the table: from the hand low on one side of a 30 cm
// block to low on the other side, a fresh seed per query. Reports the median and the success rate.
// Numbers: docs/benchmarks.md, "Collision and motion".

#include "collision/CollisionWorld.h"
#include "collision/RobotGeometry.h"
#include "geometry/Shape.h"
#include "motion/MotionPlanner.h"
#include "robot/RobotModel.h"
#include "util/Random.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>
#include <vector>

using namespace hbf;
using geometry::makePose;
using geometry::Shape;

namespace {

collision::CollisionWorld reachScene() {
    auto model = std::make_shared<const robot::RobotModel>(robot::RobotModel::builtin("panda"));
    collision::CollisionWorld w;
    w.setRobot(collision::RobotGeometry::fromModel(model));
    w.addFixture("table", Shape::box(1.2, 1.6, 0.04), makePose(0.45, 0, -0.02));
    w.addFixture("block", Shape::box(0.2, 0.2, 0.3), makePose(0.5, 0, 0.15));
    return w;
}

// This thread's CPU time: on a shared machine wall time includes other processes' turns.
double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

static void BM_PandaReachOverTheTable(benchmark::State& state) {
    const collision::CollisionWorld w = reachScene();
    const motion::MotionPlanner planner(w);
    Eigen::VectorXd start(7), goal(7);
    start << -0.9, 0.9, 0, -1.4, 0, 2.3, 0.785;  // hand low, left of the block
    goal << 0.9, 0.9, 0, -1.4, 0, 2.3, 0.785;    // hand low, right of the block
    std::vector<double> ms, cpuMs, checks;
    int solved = 0, direct = 0;
    std::uint64_t seed = 1;
    for (auto _ : state) {
        Rng rng(seed++);
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = threadCpuMs();
        const motion::MotionResult r = planner.plan({start, goal, {}}, rng);
        cpuMs.push_back(threadCpuMs() - c0);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        checks.push_back(double(r.stats.collisionChecks));
        solved += r.solved();
        direct += r.stats.direct;
    }
    state.counters["median_ms"] = median(ms);
    state.counters["median_cpu_ms"] = median(cpuMs);
    state.counters["max_cpu_ms"] = *std::max_element(cpuMs.begin(), cpuMs.end());
    state.counters["median_checks"] = median(checks);
    state.counters["solved_%"] = 100.0 * solved / double(state.iterations());
    state.counters["direct_%"] = 100.0 * direct / double(state.iterations());
}
BENCHMARK(BM_PandaReachOverTheTable)->Iterations(60)->Unit(benchmark::kMillisecond);
