#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hbf::io {

// A file that could not be read or written; the message names the path and the reason.
class FileError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Reads a whole regular file, refusing (before reading a byte) one larger than maxBytes, so a
// 100 MB file given as a scene costs nothing. Throws FileError.
std::string readFileLimited(const std::filesystem::path& path, std::uintmax_t maxBytes);

// Replaces `path` by `bytes` atomically: writes a temporary file in the same folder, fsyncs it,
// renames it over the target and fsyncs the folder. Readers (and a crash at any instant) see the
// old bytes or the new ones, never a mix; on any failure the original is untouched, the temporary
// is removed, and FileError says what failed.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace hbf::io
