#include "geometry/IsolatedMeshImporter.h"

#include "geometry/MeshBuffer.h"

#include <array>
#include <cerrno>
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
    const std::filesystem::path helper =
        options.helper.empty() ? defaultHelper() : options.helper;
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
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    Pipe out;
    Pipe err;
    if (!out.ok() || !err.ok())
        throw MeshError(file, std::string("cannot start the importer: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, out.writeEnd(), 1);
    posix_spawn_file_actions_adddup2(&actions, err.writeEnd(), 2);
    // The child starts with default signal dispositions and an empty mask whatever this process
    // (a GUI with its own handlers) has set.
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
        throw MeshError(file, "cannot start the importer " + helper.string() + ": " +
                                  std::strerror(spawned));
    }
    out.closeWrite();
    err.closeWrite();

    // Read both pipes until the child closes them, or the deadline passes.
    const std::size_t maxOut = 24 + mo.maxVertices * 24 + (4 * mo.maxVertices + 4) * 12;
    const std::size_t maxErr = 4096;
    std::string outBytes;
    std::string errBytes;
    bool tooMuch = false;
    bool timedOut = false;
    const auto deadline = std::chrono::steady_clock::now() + options.timeout;
    std::array<char, 1 << 16> buffer{};
    bool outOpen = true;
    bool errOpen = true;
    while (outOpen || errOpen) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            timedOut = true;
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
            std::string& sink = i == 0 ? outBytes : errBytes;
            const std::size_t cap = i == 0 ? maxOut : maxErr;
            if (sink.size() < cap)
                sink.append(buffer.data(), std::min(static_cast<std::size_t>(n), cap - sink.size()));
            if (i == 0 && outBytes.size() >= maxOut) {
                tooMuch = true;
                outOpen = false;
                errOpen = false;
            }
        }
    }
    if (timedOut || tooMuch) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (timedOut) {
        throw MeshError(file, "the importer did not finish within " +
                                  number(static_cast<double>(options.timeout.count()) / 1000.0) +
                                  " s and was stopped");
    }
    if (tooMuch) throw MeshError(file, "the importer returned more data than the limits allow");
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        throw MeshError(file, "the importer crashed reading this file (signal " +
                                  std::to_string(sig) + ", " + ::strsignal(sig) +
                                  "); the file is probably malformed");
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0) {
        const std::string message = trimmed(errBytes);
        throw MeshError(file, message.empty()
                                  ? "the importer failed (exit code " + std::to_string(code) + ")"
                                  : message);
    }
    return decodeMeshBuffer(outBytes, file, mo);
}

}  // namespace hbf::geometry
