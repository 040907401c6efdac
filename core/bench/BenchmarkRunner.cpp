#include "bench/BenchmarkRunner.h"

#include "bench/ChildOutcome.h"
#include "bench/ChildProcess.h"
#include "planio/PlanCheck.h"
#include "planio/ProblemFile.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <system_error>

namespace hbf::bench {
namespace {

// The longest the loop sleeps in poll(): a child that closed its pipes but still runs is noticed
// this late at most (a child's exit closes its pipes and wakes the loop at once).
constexpr int kMaxPollMs = 100;

std::string formatSeconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", s);
    return text;
}

}  // namespace

struct BenchmarkRunner::Running {
    std::size_t index = 0;
    std::unique_ptr<ChildProcess> child;
    bool killed = false;
};

bool BenchmarkResult::anyLoudFailure() const {
    return std::any_of(trials.begin(), trials.end(),
                       [](const Trial& t) { return t.failedLoudly(); });
}

BenchmarkRunner::BenchmarkRunner(BenchmarkConfig config)
    : config_(std::move(config)), planned_(expandTrials(config_)) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0)
        throw std::system_error(errno, std::generic_category(), "cannot create a pipe");
    wakeRead_ = fds[0];
    wakeWrite_ = fds[1];
}

BenchmarkRunner::~BenchmarkRunner() {
    ::close(wakeRead_);
    ::close(wakeWrite_);
}

void BenchmarkRunner::loadProblems() {
    if (problems_.size() == config_.files.size()) return;
    problems_.clear();
    for (const std::string& f : config_.files) problems_.push_back(planio::loadProblemFile(f));
}

void BenchmarkRunner::cancel() {
    cancelled_.store(true);
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(wakeWrite_, &byte, 1);  // full pipe: awake already
}

std::string BenchmarkRunner::planPath(std::size_t index) const {
    return workFolder_ + "/trial" + std::to_string(index) + "-plan.json";
}

std::vector<std::string> BenchmarkRunner::childArguments(const Trial& t,
                                                         const std::string& plan) const {
    std::vector<std::string> args{config_.executable,
            "plan",
            config_.files[t.file],
            "--json",
            "--out",
            plan,
            "--heuristic",
            t.heuristic,
            "--search",
            t.search,
            "--seed",
            std::to_string(t.seed),
            "--timeout",
            formatSeconds(config_.timeoutS)};
    for (const std::string& s : config_.settings) {
        args.push_back("--set");
        args.push_back(s);
    }
    return args;
}

void BenchmarkRunner::makeWorkFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hbf-bench-XXXXXX";
    if (!::mkdtemp(pattern.data()))
        throw std::system_error(errno, std::generic_category(),
                                "cannot create a temporary folder in " + pattern);
    workFolder_ = pattern;
}

void BenchmarkRunner::keepOrRemoveWorkFolder(BenchmarkResult& result) {
    const bool invalid =
        std::any_of(result.trials.begin(), result.trials.end(),
                    [](const Trial& t) { return t.status == TrialStatus::Invalid; });
    if (invalid) {
        result.keptFolder = workFolder_;
        return;
    }
    std::error_code ec;
    std::filesystem::remove_all(workFolder_, ec);
}

void BenchmarkRunner::startTrials(std::vector<Running>& running, std::size_t& next,
                                  const BenchmarkObserver& observer) {
    while (static_cast<int>(running.size()) < config_.jobs && next < trials_.size() &&
           !cancelled_.load()) {
        const std::size_t index = next++;
        Trial& t = trials_[index];
        if (observer.trialStarted) observer.trialStarted(t, index);
        try {
            running.push_back(
                {index, std::make_unique<ChildProcess>(childArguments(t, planPath(index)))});
        } catch (const std::system_error& e) {
            t.status = TrialStatus::Error;
            t.message = std::string("cannot start a child process: ") + e.what();
            if (observer.trialFinished) observer.trialFinished(t, index);
        }
    }
}

void BenchmarkRunner::waitForChildren(std::vector<Running>& running) {
    std::vector<pollfd> fds{{wakeRead_, POLLIN, 0}};
    const double limit = config_.timeoutS + config_.grace();
    double wait = kMaxPollMs / 1000.0;
    for (const Running& r : running) {
        r.child->addPollFds(fds);
        wait = std::min(wait, limit - r.child->elapsedSeconds());
    }
    const int ms = std::max(0, static_cast<int>(std::ceil(wait * 1000.0)));
    if (::poll(fds.data(), fds.size(), ms) > 0 && (fds[0].revents & POLLIN)) {
        char drain[64];
        while (::read(wakeRead_, drain, sizeof drain) > 0) {
        }
    }
}

void BenchmarkRunner::finishTrial(Running& r) {
    Trial& t = trials_[r.index];
    const ChildProcess& c = *r.child;
    if (cancelled_.load() && r.killed) {
        t.status = TrialStatus::Cancelled;
        t.wallS = c.elapsedSeconds();
        t.message = "cancelled";
        return;
    }
    ChildExit exit;
    exit.waitStatus = c.waitStatus();
    exit.killed = r.killed;
    exit.wallS = c.elapsedSeconds();
    exit.out = c.out();
    exit.err = c.err();
    recordChildOutcome(t, exit, config_.timeoutS);
    if (t.status != TrialStatus::Solved) {
        if (t.status == TrialStatus::Invalid) writeEvidence(workFolder_, r.index, exit);
        return;
    }
    std::string refusal;
    try {
        const planio::PlanCheckResult check =
            planio::checkPlanFile(problems_[t.file], planPath(r.index));
        if (check.status != planio::PlanCheckStatus::Valid)
            refusal = std::string(planio::toString(check.status)) + ": " + check.message;
    } catch (const std::exception& e) {
        refusal = std::string("the validator failed: ") + e.what();  // never counted a success
    }
    if (!refusal.empty()) {
        t.status = TrialStatus::Invalid;
        t.message = refusal;
        writeEvidence(workFolder_, r.index, exit);
    }
}

void BenchmarkRunner::collectFinished(std::vector<Running>& running,
                                      const BenchmarkObserver& observer) {
    const double limit = config_.timeoutS + config_.grace();
    for (std::size_t k = 0; k < running.size();) {
        Running& r = running[k];
        r.child->readAvailable();
        if (!r.child->tryReap()) {
            if (!cancelled_.load() && r.child->elapsedSeconds() <= limit) {
                ++k;
                continue;
            }
            r.child->kill();
            r.killed = true;
        }
        finishTrial(r);
        if (observer.trialFinished) observer.trialFinished(trials_[r.index], r.index);
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
    }
}

BenchmarkResult BenchmarkRunner::run(const BenchmarkObserver& observer) {
    const auto start = std::chrono::steady_clock::now();
    loadProblems();
    makeWorkFolder();
    trials_ = planned_;
    std::vector<Running> running;
    std::size_t next = 0;
    while ((next < trials_.size() && !cancelled_.load()) || !running.empty()) {
        startTrials(running, next, observer);
        if (running.empty()) continue;
        waitForChildren(running);
        collectFinished(running, observer);
    }
    BenchmarkResult result;
    result.trials = std::move(trials_);
    result.summary = summarize(result.trials);
    result.cancelled = cancelled_.load();
    keepOrRemoveWorkFolder(result);
    result.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace hbf::bench
