#include "bench/ChildProcess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

extern char** environ;

namespace hbf::bench {
namespace {

[[noreturn]] void throwErrno(int code, const std::string& what) {
    throw std::system_error(code, std::generic_category(), what);
}

// A pipe whose both ends are close-on-exec (dup2 onto 1 or 2 clears it in the child) and whose
// read end does not block.
void makePipe(int fds[2]) {
    if (::pipe2(fds, O_CLOEXEC) != 0) throwErrno(errno, "cannot create a pipe");
    ::fcntl(fds[0], F_SETFL, ::fcntl(fds[0], F_GETFL) | O_NONBLOCK);
}

void closeFd(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
}

pid_t spawn(const std::vector<std::string>& args, int outWrite, int errWrite) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, outWrite, 1);
    posix_spawn_file_actions_adddup2(&actions, errWrite, 2);
    pid_t pid = -1;
    const int rc =
        ::posix_spawn(&pid, args.front().c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throwErrno(rc, "cannot start " + args.front());
    return pid;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
    if (argv.empty()) throw std::system_error(EINVAL, std::generic_category(), "no program");
    int out[2], err[2];
    makePipe(out);
    try {
        makePipe(err);
    } catch (...) {
        ::close(out[0]);
        ::close(out[1]);
        throw;
    }
    start_ = Clock::now();
    try {
        pid_ = spawn(argv, out[1], err[1]);
    } catch (...) {
        for (int fd : {out[0], out[1], err[0], err[1]}) ::close(fd);
        throw;
    }
    ::close(out[1]);
    ::close(err[1]);
    outFd_ = out[0];
    errFd_ = err[0];
}

ChildProcess::~ChildProcess() {
    kill();
    closePipes();
}

double ChildProcess::elapsedSeconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

void ChildProcess::addPollFds(std::vector<pollfd>& fds) const {
    for (int fd : {outFd_, errFd_})
        if (fd >= 0) fds.push_back({fd, POLLIN, 0});
}

void ChildProcess::readPipe(int& fd, std::string& into, std::size_t max, bool keepTail) {
    char buffer[16384];
    while (fd >= 0) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            into.append(buffer, static_cast<std::size_t>(n));
            if (into.size() > max) {
                if (keepTail)
                    into.erase(0, into.size() - max);
                else
                    into.resize(max);
            }
        } else if (n == 0) {
            closeFd(fd);  // end of file
        } else if (errno == EINTR) {
            continue;
        } else {
            if (errno != EAGAIN && errno != EWOULDBLOCK) closeFd(fd);
            return;
        }
    }
}

void ChildProcess::readAvailable() {
    readPipe(outFd_, out_, kMaxStdoutBytes, false);
    readPipe(errFd_, err_, kMaxStderrBytes, true);
}

void ChildProcess::closePipes() {
    closeFd(outFd_);
    closeFd(errFd_);
}

bool ChildProcess::tryReap() {
    if (reaped_) return true;
    int status = 0;
    pid_t got;
    do {
        got = ::waitpid(pid_, &status, WNOHANG);
    } while (got < 0 && errno == EINTR);
    if (got == 0) return false;
    reaped_ = true;
    waitStatus_ = status;
    // Everything the child wrote is in the pipes now. A process it started may still hold them
    // open: take what is there and close them rather than wait for its end.
    readAvailable();
    closePipes();
    return true;
}

void ChildProcess::kill() {
    if (reaped_ || pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
    waitStatus_ = status;
    readAvailable();
    closePipes();
}

}  // namespace hbf::bench
