#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

struct pollfd;

namespace hbf::bench {

// One child process with stdin from /dev/null and stdout and stderr read through pipes, driven by
// the caller's poll() loop (BenchmarkRunner runs many at a time from one thread). The pipes are
// close-on-exec in the parent, so a sibling started later never holds them open. The destructor
// kills (SIGKILL) and reaps a child still running: a ChildProcess never leaves a zombie.
class ChildProcess {
  public:
    using Clock = std::chrono::steady_clock;
    // What is kept of each stream: all of stdout up to kMaxStdoutBytes (the `hbf plan --json`
    // summary is one line), the last kMaxStderrBytes of stderr (the end says why it failed).
    static constexpr std::size_t kMaxStdoutBytes = 4u << 20;
    static constexpr std::size_t kMaxStderrBytes = 64u << 10;

    // Starts argv[0] (a path, not looked up in PATH) with these arguments. Throws
    // std::system_error when the pipes cannot be made or the program cannot be started.
    explicit ChildProcess(const std::vector<std::string>& argv);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    pid_t pid() const { return pid_; }
    Clock::time_point startTime() const { return start_; }
    double elapsedSeconds() const;

    // Appends the pipes still open (POLLIN) to `fds`.
    void addPollFds(std::vector<pollfd>& fds) const;
    // Reads what the pipes hold now without blocking; a pipe at end of file is closed.
    void readAvailable();
    // True once the child has exited (waitpid without blocking); its pipes are then drained.
    bool tryReap();
    // SIGKILL and reap (blocking: a killed child goes at once). No-op once reaped.
    void kill();

    bool reaped() const { return reaped_; }
    int waitStatus() const { return waitStatus_; }  // waitpid's status, once reaped
    const std::string& out() const { return out_; }
    const std::string& err() const { return err_; }

  private:
    void closePipes();
    static void readPipe(int& fd, std::string& into, std::size_t max, bool keepTail);

    pid_t pid_ = -1;
    int outFd_ = -1, errFd_ = -1;
    Clock::time_point start_;
    bool reaped_ = false;
    int waitStatus_ = 0;
    std::string out_, err_;
};

}  // namespace hbf::bench
