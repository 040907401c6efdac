#pragma once

#include "bench/BenchmarkConfig.h"
#include "bench/BenchmarkRunner.h"
#include "bench/Trial.h"

#include <QObject>
#include <QString>

#include <mutex>

namespace hbf::gui {

// Runs one bench::BenchmarkRunner at a time on the thread it lives in (BenchmarkPanel moves it to
// a QThread of its own) and reports through signals, which reach the panel queued on the GUI
// thread. cancel() may be called from any thread: it cancels the runner under way, or the next one
// before it starts.
class BenchmarkWorker : public QObject {
    Q_OBJECT
  public:
    using QObject::QObject;
    void cancel();

  public slots:
    // Loads the problem files, then runs every trial (each a child process, every solved plan
    // re-validated). Ends with finished(), or with failed() when a file cannot be loaded or the
    // runner cannot start.
    void run(const hbf::bench::BenchmarkConfig& config);

  signals:
    void trialStarted(int index, const hbf::bench::Trial& trial);
    void trialFinished(int index, const hbf::bench::Trial& trial);
    void finished(const hbf::bench::BenchmarkResult& result);
    void failed(const QString& why);

  private:
    std::mutex mutex_;
    bench::BenchmarkRunner* runner_ = nullptr;  // the run under way, guarded by mutex_
    bool cancelPending_ = false;                // cancel() came before run() made its runner
};

}  // namespace hbf::gui
