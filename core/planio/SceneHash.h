#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace hbf::planio {

// FNV-1a, 64 bits: a plan names the exact bytes of the scene it was planned on, so a plan given
// with another scene (or an edited one) is one clear error instead of a confusing invalid step.
// Not cryptographic: it guards against mistakes, not against forgery.
std::uint64_t fnv1a64(std::string_view bytes);

// "fnv1a64:" and 16 lower-case hex digits.
std::string sceneHash(std::string_view sceneBytes);

// The hash of a scene file's bytes (read with the scene loader's size limit). Throws io::FileError.
std::string sceneFileHash(const std::filesystem::path& sceneFile);

}  // namespace hbf::planio
