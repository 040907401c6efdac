// Crash-safe saving (issue 7, docs/reliability.md): io::writeFileAtomically leaves a target that
// only ever holds the old bytes or the new ones, whatever instant the saving process is killed at,
// and a failure (read-only folder, full disk) leaves the original intact with a clear error.
#include "SaveContent.h"
#include "io/FileIo.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>

namespace fs = std::filesystem;
using hbf::reliability::saveContent;
using hbf::reliability::saveGeneration;

namespace {

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

class TempDir {
  public:
    explicit TempDir(const fs::path& under = fs::temp_directory_path()) {
        std::string tmpl = (under / "hbf-save-XXXXXX").string();
        if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
        path_ = tmpl;
    }
    ~TempDir() {
        std::error_code ec;
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

// Runs `body` in a forked child; returns what it wrote to the pipe and its exit status.
template <class F>
std::pair<std::string, int> inChild(F body) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        std::string message;
        const int code = body(message);
        (void)!::write(fds[1], message.data(), message.size());
        ::_exit(code);
    }
    ::close(fds[1]);
    std::string out;
    char buf[512];
    ssize_t n;
    while ((n = ::read(fds[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return {out, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
}

// In the child: tries to replace `target` (holding generation 0) by a generation-1 file and
// reports the error message; exit 0 when the save failed and the original is intact.
int trySaveExpectingFailure(const fs::path& target, std::string& message) {
    try {
        hbf::io::writeFileAtomically(target, saveContent(1));
        message = "the save succeeded";
        return 1;
    } catch (const hbf::io::FileError& e) {
        message = e.what();
    }
    return saveGeneration(readAll(target)) == std::uint64_t{0} ? 0 : 2;
}

}  // namespace

// 1,000 saves or more, and at least 200 SIGKILLs of the saver at random instants (uniform over the
// first few saves after each starts, so that they fall at every phase of a save: writing, fsync,
// rename): after every kill the target is exactly one generation, never an older one than before,
// never a mix. On /dev/shm when there is one: what a killed process leaves does not depend on the
// file system (the kernel keeps its writes; fsync matters for power loss, which SIGKILL cannot
// show), and ext4's fsync under a parallel ctest made the test take 25-45 s.
TEST(CrashSafeSave, SigkillAtRandomInstantsLeavesOldOrNewBytes) {
    std::error_code ec;
    const bool shm = fs::is_directory("/dev/shm", ec);
    TempDir dir(shm ? fs::path("/dev/shm") : fs::temp_directory_path());
    const fs::path target = dir.path() / "scene.json";
    hbf::io::writeFileAtomically(target, saveContent(0));

    std::mt19937 rng(7);
    // Instants uniform over [0, window]; a save takes ~0.2 ms on /dev/shm, ~5 ms on ext4. When 20
    // kills in a row fell before the saver's first save (a slow fork, e.g. under AddressSanitizer),
    // the window doubles, so that the test still reaches 1,000 saves.
    double windowUs = shm ? 4000 : 30000;
    int stalled = 0;
    std::uint64_t generation = 0;
    int kills = 0, killsBeforeFirstSave = 0;
    const auto start = std::chrono::steady_clock::now();
    while ((generation < 1000 || kills < 200) && kills < 5000) {
        const pid_t pid = ::fork();
        if (pid == 0) {
            // The saver: generation after generation until killed (a fork, not an exec: a
            // helper's start-up took longer than the saves under load).
            try {
                for (std::uint64_t g = generation + 1;; ++g)
                    hbf::io::writeFileAtomically(target, saveContent(g));
            } catch (...) {
            }
            ::_exit(3);
        }
        ASSERT_GT(pid, 0);
        ::usleep(static_cast<useconds_t>(std::uniform_real_distribution<double>(0, windowUs)(rng)));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the saver ended by itself, status " << status;
        ++kills;
        const auto now = saveGeneration(readAll(target));
        ASSERT_TRUE(now.has_value()) << "after kill " << kills << " the target is no version";
        ASSERT_GE(*now, generation) << "the target went back to an older version";
        if (*now == generation) {
            ++killsBeforeFirstSave;
            if (++stalled == 20 && windowUs < 2e6) {
                windowUs *= 2;
                stalled = 0;
            }
        } else {
            stalled = 0;
        }
        generation = *now;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GE(generation, 1000u);
    EXPECT_GE(kills, 200);
    // Killed savers leave at most hidden temporaries (".scene.json.tmp-PID-N"), never another name.
    int leftovers = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) {
        const std::string leaf = e.path().filename().string();
        if (leaf == "scene.json") continue;
        EXPECT_EQ(leaf.rfind(".scene.json.tmp-", 0), 0u) << leaf;
        ++leftovers;
    }
    std::printf(
        "%s: %llu saves, %d kills (%d before the first save completed), %d hidden "
        "temporaries left, %.1f s (instants over the last %.0f ms)\n",
        dir.path().c_str(), static_cast<unsigned long long>(generation), kills,
        killsBeforeFirstSave, leftovers, seconds, windowUs / 1000);
}

// A folder the user may not write to: a clear error, the original intact. Run as an unprivileged
// user (root writes anywhere): when the test runs as root the save is made by a child that has
// dropped to uid 65534.
TEST(CrashSafeSave, ReadOnlyFolderLeavesOriginalWithClearError) {
    TempDir dir;
    const fs::path target = dir.path() / "scene.json";
    hbf::io::writeFileAtomically(target, saveContent(0));
    ::chmod(target.c_str(), 0644);
    ::chmod(dir.path().c_str(), 0555);
    const auto [message, code] = inChild([&](std::string& msg) {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) {
            msg = "cannot drop root";
            return 4;
        }
        return trySaveExpectingFailure(target, msg);
    });
    EXPECT_EQ(code, 0) << message;
    EXPECT_NE(message.find(target.string() + ": cannot save: cannot create a file in"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("Permission denied"), std::string::npos) << message;
    EXPECT_EQ(saveGeneration(readAll(target)), std::uint64_t{0});
}

// A file-size limit (RLIMIT_FSIZE, with SIGXFSZ ignored): write() fails part-way, as on a full
// disk. Works without privileges.
TEST(CrashSafeSave, WriteFailingPartWayLeavesOriginal) {
    TempDir dir;
    const fs::path target = dir.path() / "scene.json";
    hbf::io::writeFileAtomically(target, saveContent(0));
    const auto [message, code] = inChild([&](std::string& msg) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{16 * 1024, 16 * 1024};
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) {
            msg = "setrlimit failed";
            return 4;
        }
        return trySaveExpectingFailure(target, msg);
    });
    EXPECT_EQ(code, 0) << message;
    EXPECT_NE(
        message.find(": cannot save: write failed: File too large (the original is unchanged)"),
        std::string::npos)
        << message;
    EXPECT_EQ(saveGeneration(readAll(target)), std::uint64_t{0});
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_EQ(e.path().filename(), "scene.json") << "a temporary was left behind";
}

// A really full disk: a 64 KiB tmpfs in a private mount namespace (needs CAP_SYS_ADMIN; skipped
// without it). The original (48 KiB) fits, a second copy does not.
TEST(CrashSafeSave, FullDiskLeavesOriginalWithClearError) {
    TempDir dir;
    const fs::path target = dir.path() / "scene.json";
    const auto [message, code] = inChild([&](std::string& msg) {
        if (::unshare(CLONE_NEWNS) != 0 ||
            ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
            ::mount("tmpfs", dir.path().c_str(), "tmpfs", 0, "size=64k") != 0) {
            msg = "no mount namespace";
            return 5;
        }
        hbf::io::writeFileAtomically(target, saveContent(0));
        return trySaveExpectingFailure(target, msg);
    });
    if (code == 5) GTEST_SKIP() << "cannot mount a tmpfs here (needs CAP_SYS_ADMIN)";
    EXPECT_EQ(code, 0) << message;
    EXPECT_NE(message.find(": cannot save: write failed: No space left on device (the original is "
                           "unchanged)"),
              std::string::npos)
        << message;
}
