#include "io/FileIo.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hbf::io {

namespace {

std::string reason(int err) {
    return std::strerror(err);
}

// Closes a descriptor on every exit path.
class Fd {
  public:
    explicit Fd(int fd) : fd_(fd) {}
    ~Fd() {
        if (fd_ >= 0) ::close(fd_);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    int get() const { return fd_; }
    int release() {
        const int fd = fd_;
        fd_ = -1;
        return fd;
    }

  private:
    int fd_;
};

}  // namespace

std::string readFileLimited(const std::filesystem::path& path, std::uintmax_t maxBytes) {
    const std::string name = path.string();
    Fd fd(::open(name.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0) {
        const int err = errno;
        throw FileError(
            name + ": cannot open: " + (err == ENOENT ? std::string("no such file") : reason(err)));
    }
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) throw FileError(name + ": cannot read: " + reason(errno));
    if (S_ISDIR(st.st_mode)) throw FileError(name + ": is a folder, not a file");
    if (!S_ISREG(st.st_mode)) throw FileError(name + ": not a regular file");
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size > maxBytes) {
        throw FileError(name + ": file too large (" + std::to_string(size) +
                        " bytes; the limit is " + std::to_string(maxBytes) + ")");
    }
    std::string bytes(static_cast<std::size_t>(size), '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(fd.get(), bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw FileError(name + ": cannot read: " + reason(errno));
        }
        if (n == 0) break;  // shrank while reading
        done += static_cast<std::size_t>(n);
    }
    bytes.resize(done);
    char extra = 0;
    if (::read(fd.get(), &extra, 1) > 0) {
        throw FileError(name + ": file changed while being read");
    }
    return bytes;
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
    namespace fs = std::filesystem;
    const std::string name = path.string();
    if (path.filename().empty()) throw FileError(name + ": cannot save: not a file name");
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    const fs::file_status folderStatus = fs::status(folder, ec);
    if (!fs::exists(folderStatus))
        throw FileError(name + ": cannot save: folder " + folder.string() + " does not exist");
    if (!fs::is_directory(folderStatus))
        throw FileError(name + ": cannot save: " + folder.string() + " is not a folder");
    if (fs::is_directory(fs::status(path, ec)))
        throw FileError(name + ": cannot save: a folder has that name");

    // Same folder, so that rename() is atomic (same file system); the name is unique per process
    // and call, and starts with '.' so a crash leaves a hidden leftover at worst.
    static std::atomic_uint counter{0};
    std::string tempLeaf = ".";
    tempLeaf += path.filename().string();
    tempLeaf += ".tmp-";
    tempLeaf += std::to_string(::getpid());
    tempLeaf += '-';
    tempLeaf += std::to_string(counter.fetch_add(1));
    const fs::path temp = folder / tempLeaf;
    const std::string tempName = temp.string();
    Fd fd(::open(tempName.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644));
    if (fd.get() < 0)
        throw FileError(name + ": cannot save: cannot create a file in " + folder.string() + ": " +
                        reason(errno));

    auto failAndClean = [&](const std::string& what, int err) {
        ::close(fd.release());
        ::unlink(tempName.c_str());
        throw FileError(name + ": cannot save: " + what + ": " + reason(err) +
                        " (the original is unchanged)");
    };
    // Keep the permissions of the file being replaced.
    struct stat old {};
    if (::stat(name.c_str(), &old) == 0) ::fchmod(fd.get(), old.st_mode & 07777);

    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd.get(), bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            failAndClean("write failed", errno);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd.get()) != 0) failAndClean("fsync failed", errno);
    if (::close(fd.release()) != 0) {
        const int err = errno;
        ::unlink(tempName.c_str());
        throw FileError(name + ": cannot save: close failed: " + reason(err) +
                        " (the original is unchanged)");
    }
    if (::rename(tempName.c_str(), name.c_str()) != 0) {
        const int err = errno;
        ::unlink(tempName.c_str());
        throw FileError(name + ": cannot save: rename failed: " + reason(err) +
                        " (the original is unchanged)");
    }
    // Make the rename itself durable.
    Fd dir(::open(folder.string().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir.get() >= 0) ::fsync(dir.get());
}

}  // namespace hbf::io
