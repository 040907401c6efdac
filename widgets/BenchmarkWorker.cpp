#include "BenchmarkWorker.h"

#include "blocksworld/BlocksWorldLoader.h"

#include <exception>
#include <optional>

namespace hbf::gui {

void BenchmarkWorker::cancel() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (runner_)
        runner_->cancel();
    else
        cancelPending_ = true;
}

void BenchmarkWorker::run(const bench::BenchmarkConfig& config) {
    std::optional<bench::BenchmarkRunner> runner;
    try {
        runner.emplace(config);
        runner->loadProblems();
    } catch (const std::exception& e) {  // a file that does not load, a bad config, no pipe
        {
            std::lock_guard<std::mutex> lock(mutex_);
            cancelPending_ = false;
        }
        emit failed(QString::fromUtf8(e.what()));
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        runner_ = &*runner;
        if (cancelPending_) runner->cancel();
        cancelPending_ = false;
    }
    bench::BenchmarkObserver observer;
    observer.trialStarted = [this](const bench::Trial& t, std::size_t i) {
        emit trialStarted(int(i), t);
    };
    observer.trialFinished = [this](const bench::Trial& t, std::size_t i) {
        emit trialFinished(int(i), t);
    };
    std::optional<bench::BenchmarkResult> result;
    QString why;
    try {
        result = runner->run(observer);
    } catch (const std::exception& e) {  // no temporary folder
        why = QString::fromUtf8(e.what());
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        runner_ = nullptr;
    }
    if (result)
        emit finished(*result);
    else
        emit failed(why);
}

}  // namespace hbf::gui
