// Robots: forward kinematics, Jacobian and inverse kinematics rates, and IK success rates.
// Run a Release build: build/<dir>/bench/bench_robot. Numbers go to docs/benchmarks.md.
#include "geometry/ConvexHull.h"
#include "robot/InverseKinematics.h"
#include "robot/RobotModel.h"
#include "util/Random.h"

#include <benchmark/benchmark.h>

#include <numbers>
#include <vector>

namespace {

using hbf::Rng;
using hbf::geometry::Pose;
using hbf::robot::IkResult;
using hbf::robot::IkTarget;
using hbf::robot::InverseKinematics;
using hbf::robot::RobotModel;

const RobotModel& panda() {
    static const RobotModel model = RobotModel::builtin("panda");
    return model;
}

std::vector<Eigen::VectorXd> configurations(const RobotModel& robot, int n) {
    Rng rng(1);
    std::vector<Eigen::VectorXd> qs;
    for (int i = 0; i < n; ++i) qs.push_back(robot.randomConfiguration(rng));
    return qs;
}

void BM_PandaToolPose(benchmark::State& state) {
    const auto qs = configurations(panda(), 1024);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(panda().toolPose(qs[i++ & 1023]));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_PandaToolPose);

void BM_PandaAllLinkPoses(benchmark::State& state) {
    const auto qs = configurations(panda(), 1024);
    std::vector<Pose> poses(panda().links().size());
    std::size_t i = 0;
    for (auto _ : state) {
        panda().linkPoses(qs[i++ & 1023], Pose::Identity(), poses);
        benchmark::DoNotOptimize(poses.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_PandaAllLinkPoses);

void BM_PandaJacobian(benchmark::State& state) {
    const auto qs = configurations(panda(), 1024);
    RobotModel::Jacobian J(6, 7);
    std::vector<Pose> poses(panda().links().size());
    std::size_t i = 0;
    for (auto _ : state) {
        panda().toolJacobian(qs[i++ & 1023], Pose::Identity(), J, poses);
        benchmark::DoNotOptimize(J.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_PandaJacobian);

// Targets are the tool poses of random configurations (so reachable), solved from the middle of the
// joint ranges with the default options (30 attempts, 30 iterations each).
void runIk(benchmark::State& state, const RobotModel& robot, const std::vector<IkTarget>& targets,
           const Eigen::VectorXd& seed) {
    const InverseKinematics ik(robot);
    Rng rng(99);
    std::int64_t solved = 0, attempts = 0, iterations = 0, total = 0;
    std::size_t i = 0;
    for (auto _ : state) {
        const IkResult r = ik.solve(targets[i++ % targets.size()], Pose::Identity(), seed, rng);
        solved += r.solved() ? 1 : 0;
        attempts += r.attempts;
        iterations += r.iterations;
        ++total;
    }
    state.SetItemsProcessed(total);
    state.counters["success_%"] = 100.0 * static_cast<double>(solved) / static_cast<double>(total);
    state.counters["attempts"] = static_cast<double>(attempts) / static_cast<double>(total);
    state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(total);
}

void BM_PandaIkFullPose(benchmark::State& state) {
    std::vector<IkTarget> targets;
    for (const auto& q : configurations(panda(), 500))
        targets.push_back(IkTarget::fullPose(panda().toolPose(q)));
    runIk(state, panda(), targets, panda().middleConfiguration());
}
BENCHMARK(BM_PandaIkFullPose)->Iterations(2000);

void BM_PandaIkTopDownOverTable(benchmark::State& state) {
    // Grasp positions over a table in front of the arm, any yaw, parallel-jaw symmetry allowed.
    Rng rng(4);
    std::vector<IkTarget> targets;
    for (int k = 0; k < 500; ++k) {
        const Eigen::Vector3d p(rng.uniform(0.3, 0.7), rng.uniform(-0.4, 0.4),
                                rng.uniform(0.05, 0.4));
        targets.push_back(
            IkTarget::topDown(p, rng.uniform(-std::numbers::pi, std::numbers::pi), true));
    }
    runIk(state, panda(), targets, panda().middleConfiguration());
}
BENCHMARK(BM_PandaIkTopDownOverTable)->Iterations(2000);

void BM_GripperIkTopDown(benchmark::State& state) {
    static const RobotModel gripper = RobotModel::builtin("gripper");
    Rng rng(5);
    std::vector<IkTarget> targets;
    for (int k = 0; k < 500; ++k) {
        targets.push_back(IkTarget::topDown(
            {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.1, 1)}, rng.uniform(-3, 3)));
    }
    runIk(state, gripper, targets, Eigen::VectorXd::Zero(4));
}
BENCHMARK(BM_GripperIkTopDown);

void BM_ConvexHullSphereCloud(benchmark::State& state) {
    Rng rng(6);
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < state.range(0); ++i) {
        pts.push_back(Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized() *
                      0.05);
    }
    for (auto _ : state) benchmark::DoNotOptimize(hbf::geometry::computeConvexHull(pts));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ConvexHullSphereCloud)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
