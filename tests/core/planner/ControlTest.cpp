// Control's gates as the planner passes them: steps from either kind of gate, in any order, and
// the clock that stops while the planner is blocked.
#include "MockDomains.h"
#include "planner/Planner.h"
#include "planner/events/SearchObserver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace hbf::planner {
namespace {

using testing::regionProblem;

// Counts finished expansions and sampler calls (from the planner thread).
class Counter : public SearchObserver {
  public:
    void onEvent(const SearchEvent& e) override {
        if (std::holds_alternative<StateExpanded>(e)) ++expansions;
        if (std::holds_alternative<SamplerCalled>(e)) ++calls;
    }
    std::atomic<int> expansions{0};
    std::atomic<int> calls{0};
};

// Waits until the planner blocks in a gate again after `before` blocks (or the run ended).
bool waitForBlock(const Control& control, std::int64_t before, const std::atomic<bool>& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
        if ((control.blockCount() > before && control.isBlocked()) || done) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
}

// A paused run of a problem that never finishes (an unreachable region) with three sampler calls
// per expansion, so that a sampler step leaves the planner in the middle of an expansion.
struct PausedRun {
    explicit PausedRun(std::uint64_t seed) : problem(regionProblem(20.0, 30.0)) {
        PlannerOptions o;
        o.seed = seed;
        o.with("search.sampler_calls_per_expansion", 3);
        planner = std::make_unique<Planner>(o);
        planner->setObserver(&counter);
        control.pause();
        worker = std::thread([this] {
            result = planner->solve(*problem, control);
            done = true;
        });
        EXPECT_TRUE(waitForBlock(control, 0, done));
    }
    ~PausedRun() {
        control.cancel();
        worker.join();
    }
    // One step; waits for the planner to block again.
    void step(bool expansion) {
        const std::int64_t before = control.blockCount();
        if (expansion)
            control.stepExpansion();
        else
            control.stepSamplerCall();
        ASSERT_TRUE(waitForBlock(control, before, done));
    }

    std::unique_ptr<Problem> problem;
    std::unique_ptr<Planner> planner;
    Counter counter;
    Control control;
    Result result;
    std::atomic<bool> done{false};
    std::thread worker;
};

TEST(ControlSteps, AnExpansionStepInTheMiddleOfAnExpansionFinishesIt) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        PausedRun run(seed);
        EXPECT_EQ(run.counter.expansions, 0);
        run.step(false);  // the first expansion starts and makes one sampler call
        EXPECT_EQ(run.counter.expansions, 0);
        EXPECT_EQ(run.counter.calls, 1);
        run.step(true);  // paused at a sampler gate: the rest of that expansion
        EXPECT_EQ(run.counter.expansions, 1);
        EXPECT_EQ(run.counter.calls, 3);
        run.step(true);
        run.step(true);
        EXPECT_EQ(run.counter.expansions, 3);
        EXPECT_FALSE(run.done);
    }
}

TEST(ControlSteps, StepsInAnyOrderAreExact) {
    // Every order of expansion (E) and sampler (S) steps: an E step adds exactly one finished
    // expansion, an S step exactly one sampler call.
    const char* const orders[] = {"SSSEEE", "EEESSS", "SESESE", "ESSESSE", "SSSSSSSE"};
    for (std::uint64_t seed : {1u, 4u}) {
        for (const char* order : orders) {
            PausedRun run(seed);
            for (const char* c = order; *c; ++c) {
                const int e0 = run.counter.expansions, c0 = run.counter.calls;
                run.step(*c == 'E');
                if (*c == 'E') {
                    EXPECT_EQ(run.counter.expansions, e0 + 1) << order;
                } else {
                    EXPECT_EQ(run.counter.calls, c0 + 1) << order;
                    EXPECT_LE(run.counter.expansions, e0 + 1) << order;
                }
            }
            // Resume runs freely again.
            const int e0 = run.counter.expansions;
            run.control.resume();
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
            while (run.counter.expansions < e0 + 5 && std::chrono::steady_clock::now() < deadline)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            EXPECT_GE(run.counter.expansions, e0 + 5) << order;
        }
    }
}

TEST(ControlClock, StandsStillWhileBlockedAndNeverGoesBack) {
    Control control;
    EXPECT_EQ(control.elapsedSeconds(), 0.0);  // before the run starts
    auto problem = regionProblem(20.0, 30.0, 4, 200);
    Planner planner;
    Result result;
    std::atomic<bool> done{false};
    std::thread worker([&] {
        result = planner.solve(*problem, control);
        done = true;
    });
    std::atomic<bool> sampling{true};
    std::atomic<bool> wentBack{false};
    std::thread reader([&] {
        double last = 0;
        while (sampling) {
            const double t = control.elapsedSeconds();
            if (t < last) wentBack = true;
            last = t;
        }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::int64_t before = control.blockCount();
    control.pause();
    ASSERT_TRUE(waitForBlock(control, before, done));
    const double t1 = control.elapsedSeconds();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double t2 = control.elapsedSeconds();
    EXPECT_EQ(t1, t2);  // blocked: not a nanosecond more
    control.resume();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_GT(control.elapsedSeconds(), t2);
    control.cancel();
    worker.join();
    sampling = false;
    reader.join();
    EXPECT_FALSE(wentBack);
    EXPECT_EQ(result.status, PlanStatus::Cancelled);
    // The reported time is the same clock: it excludes the 200 ms blocked.
    EXPECT_GE(result.stats.timeSeconds, t2);
    EXPECT_LE(result.stats.timeSeconds, control.elapsedSeconds());
}

TEST(ControlClock, BlockedCallbackRunsOncePerBlock) {
    Control control;
    std::atomic<int> blocks{0};
    control.setBlockedCallback([&] { ++blocks; });
    control.pause();
    auto problem = regionProblem(20.0, 30.0);
    Planner planner;
    std::atomic<bool> done{false};
    std::thread worker([&] {
        planner.solve(*problem, control);
        done = true;
    });
    ASSERT_TRUE(waitForBlock(control, 0, done));
    for (int i = 0; i < 3; ++i) {
        const std::int64_t before = control.blockCount();
        control.stepExpansion();
        ASSERT_TRUE(waitForBlock(control, before, done));
    }
    EXPECT_EQ(blocks, 4);
    EXPECT_EQ(control.blockCount(), 4);
    control.cancel();
    worker.join();
}

}  // namespace
}  // namespace hbf::planner
