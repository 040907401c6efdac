// bench::BenchmarkRunner with real child processes: the `hbf` executable, and stand-ins that
// crash, hang, lie about their plan, fail or print nothing (tests/cli/fake_plan_*.sh and scripts
// written here).
#include "bench/BenchmarkRunner.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "io/FileIo.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

using namespace hbf;
using namespace hbf::bench;

namespace {

const std::string kSource = HBF_SOURCE_DIR;
const std::string kSussman = kSource + "/scenes/blocksworld/sussman.json";
const std::string kRestack = kSource + "/scenes/blocksworld/restack-10-5.json";

BenchmarkConfig configFor(const std::string& executable, std::vector<std::string> files, int trials,
                          int jobs) {
    BenchmarkConfig c;
    c.files = std::move(files);
    c.heuristics = {"ff", "zero"};
    c.searches = {"gbfs"};
    c.trialsPerCell = trials;
    c.timeoutS = 20;
    c.jobs = jobs;
    c.executable = executable;
    return c;
}

// A shell script in the test's temporary folder standing in for `hbf plan`.
std::string script(const std::string& name, const std::string& body) {
    const std::string path = ::testing::TempDir() + name;
    io::writeFileAtomically(path, "#!/bin/sh\n" + body + "\n");
    ::chmod(path.c_str(), 0755);
    return path;
}

BenchmarkResult runAll(BenchmarkConfig config) {
    BenchmarkRunner runner(std::move(config));
    return runner.run();
}

}  // namespace

TEST(BenchmarkRunner, RealTrialsAreSolvedAndTheirPlansReValidated) {
    BenchmarkRunner runner(configFor(HBF_EXECUTABLE, {kSussman, kRestack}, 3, 2));
    int started = 0, finished = 0;
    BenchmarkObserver observer;
    observer.trialStarted = [&](const Trial& t, std::size_t i) {
        EXPECT_EQ(t.status, TrialStatus::Pending);
        EXPECT_EQ(t.seed, runner.plannedTrials()[i].seed);
        ++started;
    };
    observer.trialFinished = [&](const Trial& t, std::size_t) {
        EXPECT_NE(t.status, TrialStatus::Pending);
        ++finished;
    };
    const BenchmarkResult r = runner.run(observer);
    ASSERT_EQ(r.trials.size(), 12u);
    EXPECT_EQ(started, 12);
    EXPECT_EQ(finished, 12);
    for (const Trial& t : r.trials) {
        EXPECT_EQ(t.status, TrialStatus::Solved)
            << t.problem << " " << t.heuristic << " seed " << t.seed << ": " << t.message;
        EXPECT_GT(t.length, 0);
        EXPECT_GT(t.visited, 0);
        EXPECT_GE(t.timeS, 0);
        EXPECT_GE(t.wallS, t.timeS);  // the child's wall time includes the planner's time
    }
    ASSERT_EQ(r.summary.size(), 4u);  // 2 files x 2 heuristics
    for (const CellSummary& c : r.summary) EXPECT_DOUBLE_EQ(c.successRate(), 1.0);
    EXPECT_FALSE(r.anyLoudFailure());
    EXPECT_TRUE(r.keptFolder.empty());
}

TEST(BenchmarkRunner, ParallelJobsGiveTheSameRowsAsOneJob) {
    const BenchmarkResult one = runAll(configFor(HBF_EXECUTABLE, {kSussman, kRestack}, 3, 1));
    const BenchmarkResult three = runAll(configFor(HBF_EXECUTABLE, {kSussman, kRestack}, 3, 3));
    ASSERT_EQ(one.trials.size(), 12u);
    ASSERT_EQ(three.trials.size(), one.trials.size());
    for (std::size_t i = 0; i < one.trials.size(); ++i) {
        const Trial& a = one.trials[i];
        const Trial& b = three.trials[i];
        EXPECT_EQ(a.seed, b.seed);
        EXPECT_EQ(a.heuristic, b.heuristic);
        EXPECT_EQ(a.status, b.status) << i;
        EXPECT_EQ(a.length, b.length) << i;
        EXPECT_EQ(a.visited, b.visited) << i;
        EXPECT_EQ(a.expanded, b.expanded) << i;
        EXPECT_EQ(a.samples, b.samples) << i;
    }
}

TEST(BenchmarkRunner, ACrashingChildIsACrashAndTheBatchGoesOn) {
    const BenchmarkResult r =
        runAll(configFor(HBF_CLI_TEST_DIR "/fake_plan_crash.sh", {kSussman}, 2, 2));
    ASSERT_EQ(r.trials.size(), 4u);
    for (const Trial& t : r.trials) {
        EXPECT_EQ(t.status, TrialStatus::Crash);
        EXPECT_NE(t.message.find("killed by signal 11"), std::string::npos) << t.message;
        EXPECT_NE(t.message.find("about to crash"), std::string::npos) << t.message;  // stderr
    }
    EXPECT_EQ(r.summary[0].failed, 2);
    EXPECT_TRUE(r.anyLoudFailure());
}

TEST(BenchmarkRunner, AHungChildIsKilledAfterItsBudgetAndGrace) {
    BenchmarkConfig c = configFor(HBF_CLI_TEST_DIR "/fake_plan_hang.sh", {kSussman}, 1, 2);
    c.timeoutS = 0.3;
    c.graceS = 0.3;
    const auto start = std::chrono::steady_clock::now();
    const BenchmarkResult r = runAll(c);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.trials.size(), 2u);
    for (const Trial& t : r.trials) {
        EXPECT_EQ(t.status, TrialStatus::Killed);
        EXPECT_GE(t.wallS, 0.6);
        EXPECT_NE(t.message.find("killed"), std::string::npos);
    }
    EXPECT_LT(took, 5.0);  // both at once, each killed soon after 0.6 s (the script sleeps 60 s)
}

TEST(BenchmarkRunner, APlanTheValidatorRefusesIsInvalidAndKept) {
    ::setenv("HBF_REAL", HBF_EXECUTABLE, 1);
    const BenchmarkResult r =
        runAll(configFor(HBF_CLI_TEST_DIR "/fake_plan_invalid.sh", {kSussman}, 2, 2));
    ASSERT_EQ(r.trials.size(), 4u);
    for (const Trial& t : r.trials) {
        EXPECT_EQ(t.status, TrialStatus::Invalid);
        EXPECT_NE(t.message.find("step 1"), std::string::npos) << t.message;
        EXPECT_GT(t.length, 0);  // the child's own summary was read
    }
    EXPECT_EQ(r.summary[0].invalid, 2);
    EXPECT_EQ(r.summary[0].successes, 0);
    ASSERT_FALSE(r.keptFolder.empty());
    EXPECT_TRUE(std::filesystem::exists(r.keptFolder + "/trial0-plan.json"));
    EXPECT_TRUE(std::filesystem::exists(r.keptFolder + "/trial0.err"));
    std::filesystem::remove_all(r.keptFolder);
}

TEST(BenchmarkRunner, AnErrorExitOrNoSummaryIsAnErrorAndAnOddCodeACrash) {
    auto statusOf = [](const std::string& name, const std::string& body) {
        const BenchmarkResult r = runAll(configFor(script(name, body), {kSussman}, 1, 1));
        return r.trials.front();
    };
    const Trial internal = statusOf("exit3.sh", "echo 'internal error: boom' >&2; exit 3");
    EXPECT_EQ(internal.status, TrialStatus::Error);
    EXPECT_NE(internal.message.find("code 3: internal error: boom"), std::string::npos);
    const Trial silent = statusOf("silent.sh", "exit 0");
    EXPECT_EQ(silent.status, TrialStatus::Error);
    EXPECT_NE(silent.message.find("no JSON summary"), std::string::npos);
    const Trial odd = statusOf("exit7.sh", "exit 7");
    EXPECT_EQ(odd.status, TrialStatus::Crash);
    const Trial noPlan = statusOf("timeout.sh",
                                  "echo '{\"status\":\"timeout\",\"why\":\"out of time\","
                                  "\"time_s\":1.5,\"length\":0}'; exit 1");
    EXPECT_EQ(noPlan.status, TrialStatus::Timeout);
    EXPECT_EQ(noPlan.message, "out of time");
    EXPECT_DOUBLE_EQ(noPlan.timeS, 1.5);
    EXPECT_FALSE(noPlan.failedLoudly());
    // A child that says "solved" but wrote no plan is not believed.
    const Trial liar = statusOf("liar.sh", "echo '{\"status\":\"solved\",\"length\":3}'; exit 0");
    EXPECT_EQ(liar.status, TrialStatus::Invalid);
}

TEST(BenchmarkRunner, CancelKillsTheRunningTrialsAndStartsNoOther) {
    BenchmarkRunner runner(configFor(HBF_CLI_TEST_DIR "/fake_plan_hang.sh", {kSussman}, 10, 2));
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        runner.cancel();
    });
    const auto start = std::chrono::steady_clock::now();
    const BenchmarkResult r = runner.run();
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    canceller.join();
    EXPECT_TRUE(r.cancelled);
    EXPECT_LT(took, 3.0);
    int cancelled = 0, pending = 0;
    for (const Trial& t : r.trials) {
        cancelled += t.status == TrialStatus::Cancelled;
        pending += t.status == TrialStatus::Pending;
    }
    EXPECT_EQ(cancelled, 2);  // the two under way
    EXPECT_EQ(pending, 18);
    EXPECT_FALSE(r.anyLoudFailure());
}

TEST(BenchmarkRunner, AProgramThatCannotStartIsAnErrorPerTrial) {
    const BenchmarkResult r = runAll(configFor("/no/such/hbf", {kSussman}, 1, 1));
    ASSERT_EQ(r.trials.size(), 2u);
    for (const Trial& t : r.trials) {
        EXPECT_EQ(t.status, TrialStatus::Error);
        EXPECT_NE(t.message.find("cannot start"), std::string::npos) << t.message;
    }
}

TEST(BenchmarkRunner, ABadProblemFileStopsTheBenchmarkBeforeItsFirstTrial) {
    BenchmarkRunner runner(configFor(HBF_EXECUTABLE, {kSussman, kSource + "/no-such.json"}, 1, 1));
    try {
        runner.loadProblems();
        FAIL() << "a missing file was loaded";
    } catch (const blocksworld::ProblemFileError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such.json"), std::string::npos) << e.what();
    }
}
