#include "geometry/IsolatedMeshImporter.h"

#include "geometry/MeshBuffer.h"

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace hbf::geometry {

namespace {

class Pipe {
  public:
    Pipe() {
        if (::pipe2(fds_.data(), O_CLOEXEC) != 0) fds_ = {-1, -1};
    }
    ~Pipe() {
        closeRead();
        closeWrite();
    }
    Pipe(const Pipe&) = delete;
    Pipe& operator=(const Pipe&) = delete;
    bool ok() const { return fds_[0] >= 0; }
    int readEnd() const { return fds_[0]; }
    int writeEnd() const { return fds_[1]; }
    void closeRead() { closeFd(0); }
    void closeWrite() { closeFd(1); }

  private:
    void closeFd(int i) {
        if (fds_[static_cast<std::size_t>(i)] >= 0) ::close(fds_[static_cast<std::size_t>(i)]);
        fds_[static_cast<std::size_t>(i)] = -1;
    }
    std::array<int, 2> fds_{-1, -1};
};

std::string number(double value) {
    std::array<char, 32> text{};
    std::snprintf(text.data(), text.size(), "%.17g", value);
    return text.data();
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
        text.pop_back();
    return text;
}

// The helper's command line: the limits, the scale and the file.
std::vector<std::string> helperArguments(const std::filesystem::path& helper,
                                         const std::filesystem::path& file,
                                         const IsolatedImportOptions& options) {
    const MeshLoadOptions& mo = options.mesh;
    std::vector<std::string> args{helper.string(),
                                  "--max-bytes",
                                  std::to_string(mo.maxFileBytes),
                                  "--max-vertices",
                                  std::to_string(mo.maxVertices),
                                  "--memory-limit",
                                  std::to_string(options.memoryLimitBytes),
                                  "--scale",
                                  number(mo.scale.x()),
                                  number(mo.scale.y()),
                                  number(mo.scale.z())};
    if (!mo.honourFileUnits) args.emplace_back("--raw-units");
    args.emplace_back("--");
    args.push_back(file.string());
    return args;
}

// Starts the helper with stdin from /dev/null and stdout, stderr into the pipes. The child starts
// with default signal dispositions and an empty mask whatever this process (a GUI with its own
// handlers) has set.
pid_t spawnHelper(std::vector<std::string>& args, const Pipe& out, const Pipe& err,
                  const std::filesystem::path& file) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, out.writeEnd(), 1);
    posix_spawn_file_actions_adddup2(&actions, err.writeEnd(), 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none;
    sigemptyset(&none);
    sigset_t all;
    sigfillset(&all);
    sigdelset(&all, SIGKILL);
    sigdelset(&all, SIGSTOP);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setsigdefault(&attr, &all);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    pid_t pid = -1;
    const int spawned = ::posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (spawned != 0) {
        throw MeshError(
            file, "cannot start the importer " + args.front() + ": " + std::strerror(spawned));
    }
    return pid;
}

// What the helper wrote, and whether it had to be stopped.
struct HelperOutput {
    std::string out;
    std::string err;
    bool tooMuch = false;
    bool timedOut = false;
};

// Reads both pipes until the child closes them, more than `maxOut` bytes arrive or the deadline
// passes.
HelperOutput readHelper(const Pipe& out, const Pipe& err, std::size_t maxOut,
                        std::chrono::milliseconds timeout) {
    constexpr std::size_t maxErr = 4096;
    HelperOutput result;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::array<char, 1 << 16> buffer{};
    bool outOpen = true;
    bool errOpen = true;
    while (outOpen || errOpen) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            result.timedOut = true;
            break;
        }
        std::array<pollfd, 2> fds{pollfd{outOpen ? out.readEnd() : -1, POLLIN, 0},
                                  pollfd{errOpen ? err.readEnd() : -1, POLLIN, 0}};
        const int ready = ::poll(fds.data(), fds.size(), static_cast<int>(left.count()));
        if (ready < 0) {
            if (errno == EINTR) continue;
            break;
        }
        for (std::size_t i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || fds[i].revents == 0) continue;
            const ssize_t n = ::read(fds[i].fd, buffer.data(), buffer.size());
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                (i == 0 ? outOpen : errOpen) = false;
                continue;
            }
            std::string& sink = i == 0 ? result.out : result.err;
            const std::size_t cap = i == 0 ? maxOut : maxErr;
            if (sink.size() < cap)
                sink.append(buffer.data(),
                            std::min(static_cast<std::size_t>(n), cap - sink.size()));
            if (i == 0 && result.out.size() >= maxOut) {
                result.tooMuch = true;
                outOpen = false;
                errOpen = false;
            }
        }
    }
    return result;
}

// One MeshError for a helper that was stopped, crashed or failed; nothing when it succeeded.
void requireHelperSucceeded(const HelperOutput& output, int status,
                            const IsolatedImportOptions& options,
                            const std::filesystem::path& file) {
    if (output.timedOut) {
        throw MeshError(file, "the importer did not finish within " +
                                  number(static_cast<double>(options.timeout.count()) / 1000.0) +
                                  " s and was stopped");
    }
    if (output.tooMuch)
        throw MeshError(file, "the importer returned more data than the limits allow");
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        throw MeshError(file, "the importer crashed reading this file (signal " +
                                  std::to_string(sig) + ", " + ::strsignal(sig) +
                                  "); the file is probably malformed");
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0) {
        const std::string message = trimmed(output.err);
        throw MeshError(file, message.empty()
                                  ? "the importer failed (exit code " + std::to_string(code) + ")"
                                  : message);
    }
}

}  // namespace

std::filesystem::path IsolatedMeshImporter::defaultHelper() {
    namespace fs = std::filesystem;
    if (const char* env = std::getenv("HBF_MESH_IMPORTER"); env != nullptr && *env != '\0')
        return fs::path(env);
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path beside = self.parent_path() / "hbf-mesh-import";
        if (fs::is_regular_file(beside, ec)) return beside;
    }
#ifdef HBF_MESH_IMPORT_BUILD_PATH
    const fs::path built(HBF_MESH_IMPORT_BUILD_PATH);
    if (fs::is_regular_file(built, ec)) return built;
#endif
    throw MeshError(fs::path("hbf-mesh-import"),
                    "the mesh import helper was not found next to the program; set "
                    "HBF_MESH_IMPORTER to its path");
}

std::shared_ptr<const TriangleMesh> IsolatedMeshImporter::loadShared(
    const std::filesystem::path& file, const IsolatedImportOptions& options) {
    return std::make_shared<const TriangleMesh>(load(file, options));
}

TriangleMesh IsolatedMeshImporter::load(const std::filesystem::path& file,
                                        const IsolatedImportOptions& options) {
    if (!MeshLoader::isSupportedExtension(file)) {
        const std::string ext = file.extension().string();
        throw MeshError(file, "unsupported format '" +
                                  (ext.empty() ? std::string("(no extension)") : ext) +
                                  "' (supported: " + MeshLoader::supportedExtensionsText() + ")");
    }
    const std::filesystem::path helper = options.helper.empty() ? defaultHelper() : options.helper;
    std::vector<std::string> args = helperArguments(helper, file, options);
    Pipe out;
    Pipe err;
    if (!out.ok() || !err.ok())
        throw MeshError(file, std::string("cannot start the importer: ") + std::strerror(errno));
    const pid_t pid = spawnHelper(args, out, err, file);
    out.closeWrite();
    err.closeWrite();

    // A bound on the buffer the helper may send within the vertex limit (MeshBuffer.h).
    const MeshLoadOptions& mo = options.mesh;
    const std::size_t maxOut = 24 + mo.maxVertices * 24 + (4 * mo.maxVertices + 4) * 12;
    const HelperOutput output = readHelper(out, err, maxOut, options.timeout);
    if (output.timedOut || output.tooMuch) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    requireHelperSucceeded(output, status, options, file);
    return decodeMeshBuffer(output.out, file, mo);
}

}  // namespace hbf::geometry
