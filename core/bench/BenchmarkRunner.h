#pragma once

#include "bench/BenchmarkConfig.h"
#include "bench/CellSummary.h"
#include "bench/Trial.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace hbf::planio {
struct LoadedProblem;
}

namespace hbf::bench {

// What a run reports while it goes, on the thread that called run(): a GUI forwards these to its
// own thread (queued signals), the CLI draws its progress line from them.
struct BenchmarkObserver {
    std::function<void(const Trial& trial, std::size_t index)> trialStarted;
    // `trial` is final: its status, counters and, for a solved one, the re-validation's verdict.
    std::function<void(const Trial& trial, std::size_t index)> trialFinished;
};

struct BenchmarkResult {
    std::vector<Trial> trials;  // every trial in table order; Pending when cancelled before it ran
    std::vector<CellSummary> summary;
    double wallS = 0;        // the whole batch
    bool cancelled = false;  // cancel() stopped it
    // The folder holding the trials' plans (and the output of the invalid ones), kept when a plan
    // was invalid so that it can be looked at; empty when it was removed.
    std::string keptFolder;

    // A trial failed loudly (Trial::failedLoudly): `hbf bench` exits 1.
    bool anyLoudFailure() const;
};

// Runs a benchmark the way `hbf bench` documents it (docs/cli.md), like ompl::tools::Benchmark:
// every trial of expandTrials(config) in its own child process, `jobs` at a time (the executable's
// `plan` sub-command, which writes its plan file and prints its JSON summary); a child that dies
// from a signal is a Crash, one that outlives its budget plus the grace period is killed (Killed),
// one that exits with an error or prints no summary is an Error; the batch goes on in every case.
// Every solved plan is re-validated in this process by the independent validator
// (planio::checkPlanFile, as `hbf validate --plan`): a plan it refuses is Invalid. One thread
// drives all the children (poll on their pipes); cancel() may be called from any thread.
class BenchmarkRunner {
  public:
    // Throws std::invalid_argument for a config that runs nothing or is out of range, and
    // std::system_error when the wake-up pipe cannot be made.
    explicit BenchmarkRunner(BenchmarkConfig config);
    ~BenchmarkRunner();
    BenchmarkRunner(const BenchmarkRunner&) = delete;
    BenchmarkRunner& operator=(const BenchmarkRunner&) = delete;

    const BenchmarkConfig& config() const { return config_; }
    const std::vector<Trial>& plannedTrials() const { return planned_; }

    // Loads every problem file (what the solved plans are checked against), so that a bad file
    // stops the benchmark before its first trial. Throws blocksworld::ProblemFileError naming the
    // file (and the line and field where the loader knows them). run() calls it when needed.
    void loadProblems();

    // Runs the trials; returns when all have finished or after cancel(). Call it once.
    BenchmarkResult run(const BenchmarkObserver& observer = {});

    // Stops run() soon: the running children are killed (their trials are Cancelled) and no new
    // one starts. Thread-safe and async-signal-safe (an atomic store and a write to a pipe).
    void cancel();
    bool cancelRequested() const { return cancelled_.load(); }

  private:
    struct Running;
    void startTrials(std::vector<Running>& running, std::size_t& next,
                     const BenchmarkObserver& observer);
    void waitForChildren(std::vector<Running>& running);
    void collectFinished(std::vector<Running>& running, const BenchmarkObserver& observer);
    void finishTrial(Running& r);
    std::vector<std::string> childArguments(const Trial& t, const std::string& planPath) const;
    std::string planPath(std::size_t index) const;
    void makeWorkFolder();
    void keepOrRemoveWorkFolder(BenchmarkResult& result);

    BenchmarkConfig config_;
    std::vector<Trial> planned_;
    std::vector<Trial> trials_;
    std::vector<planio::LoadedProblem> problems_;
    std::string workFolder_;
    std::atomic<bool> cancelled_{false};
    int wakeRead_ = -1, wakeWrite_ = -1;
};

}  // namespace hbf::bench
