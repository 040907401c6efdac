// Cancel latency (issue 7, docs/reliability.md): the time from Control::cancel() to the planner's
// return, at random instants of runs on the paper's p5 (crowded table) and p6 (separate blues and
// greens), which fall in sampling, IK and motion planning alike.
//
// As a test: 5 instants per scene, uniform over 10-600 ms. The documented measurement (100 instants
// over both scenes) is the same test with
//   HBF_CANCEL_INSTANTS=50 HBF_CANCEL_MAX_MS=3000
//   build/release/tests/reliability/cancel_latency_tests
#include "manipulation/TabletopProblem.h"
#include "planner/model/Control.h"
#include "planner/Planner.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <execinfo.h>
#include <pthread.h>
#include <unistd.h>

namespace {

using Clock = std::chrono::steady_clock;

void printStack(int) {
    void* frames[48];
    const int n = ::backtrace(frames, 48);
    ::backtrace_symbols_fd(frames, n, 2);
}

int envInt(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : fallback;
}

struct Latencies {
    std::vector<double> ms;  // cancel request to return
    int finishedFirst = 0;   // runs that ended before their instant (not a cancel measurement)
};

Latencies measure(const std::string& relative, int instants, int minMs, int maxMs,
                  std::uint64_t seed) {
    namespace m = hbf::manipulation;
    namespace p = hbf::planner;
    const hbf::scene::Scene scene = hbf::scene::loadScene(
        std::string(HBF_SOURCE_DIR) + "/" + relative, hbf::scene::fullLoadOptions());
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> instant(minMs, maxMs);
    Latencies out;
    if (std::getenv("HBF_CANCEL_STACKS")) {
        void* warm[1];
        ::backtrace(warm, 1);  // loads libgcc outside the signal handler
        std::signal(SIGUSR1, printStack);
    }
    for (int i = 0; i < instants; ++i) {
        const int at = instant(rng);
        m::TabletopProblem tp = m::buildTabletopProblem(scene);
        p::PlannerOptions options;
        options.seed = static_cast<std::uint64_t>(i) + 1;  // a different run each time
        p::Control control;
        std::atomic<bool> done{false};
        const pthread_t plannerThread = ::pthread_self();
        Clock::time_point requested{};
        std::atomic<bool> sent{false};
        std::thread canceller([&] {
            const auto until = Clock::now() + std::chrono::milliseconds(at);
            while (!done.load() && Clock::now() < until)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            if (done.load()) return;
            requested = Clock::now();
            sent = true;
            control.cancel();
            // Diagnosis (HBF_CANCEL_STACKS=1): the planner thread's stack when it is still running
            // 40 ms after the request, on stderr (resolve with addr2line -e <test> <offsets>):
            // which loop does not poll Control::shouldStop() often enough.
            if (std::getenv("HBF_CANCEL_STACKS")) {
                std::this_thread::sleep_for(std::chrono::milliseconds(40));
                if (!done.load()) {
                    std::fprintf(stderr, "slow cancel at %d ms (seed %d):\n", at, i + 1);
                    ::pthread_kill(plannerThread, SIGUSR1);
                }
            }
        });
        const p::Result r = p::Planner(options).solve(*tp.problem, control);
        const auto returned = Clock::now();
        done = true;
        canceller.join();
        if (!sent.load() || r.status != p::PlanStatus::Cancelled) {
            ++out.finishedFirst;
            continue;
        }
        out.ms.push_back(std::chrono::duration<double, std::milli>(returned - requested).count());
        if (std::getenv("HBF_CANCEL_VERBOSE"))
            std::printf("  seed %d, cancel at %d ms: %.1f ms\n", i + 1, at, out.ms.back());
    }
    return out;
}

void checkAndReport(const char* name, Latencies l) {
    ASSERT_FALSE(l.ms.empty()) << name << ": no run was still going at its cancel instant";
    std::sort(l.ms.begin(), l.ms.end());
    const auto at = [&](double q) {
        return l
            .ms[std::min(l.ms.size() - 1, static_cast<std::size_t>(q * (l.ms.size() - 1) + 0.5))];
    };
    std::printf("%s: %zu cancels (%d runs ended first): median %.1f ms, p99 %.1f ms, max %.1f ms\n",
                name, l.ms.size(), l.finishedFirst, at(0.5), at(0.99), l.ms.back());
    // Under a loaded 2-core machine: the bounds (p99 <= 100 ms, max <= 250 ms).
    EXPECT_LE(at(0.99), 100.0) << name;
    EXPECT_LE(l.ms.back(), 250.0) << name;
}

}  // namespace

TEST(CancelLatency, P5Crowded) {
    checkAndReport("p5_crowded",
                   measure("scenes/paper/p5_crowded.json", envInt("HBF_CANCEL_INSTANTS", 5), 10,
                           envInt("HBF_CANCEL_MAX_MS", 600), 5));
}

TEST(CancelLatency, P6Separate) {
    checkAndReport("p6_separate",
                   measure("scenes/paper/p6_separate.json", envInt("HBF_CANCEL_INSTANTS", 5), 10,
                           envInt("HBF_CANCEL_MAX_MS", 600), 6));
}
