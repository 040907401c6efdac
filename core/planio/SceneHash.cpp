#include "planio/SceneHash.h"

#include "io/FileIo.h"
#include "scene/SceneLimits.h"

namespace hbf::planio {

std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

std::string sceneHash(std::string_view sceneBytes) {
    static constexpr char kHex[] = "0123456789abcdef";
    const std::uint64_t h = fnv1a64(sceneBytes);
    std::string s = "fnv1a64:";
    for (int shift = 60; shift >= 0; shift -= 4) s += kHex[(h >> shift) & 0xf];
    return s;
}

std::string sceneFileHash(const std::filesystem::path& sceneFile) {
    return sceneHash(io::readFileLimited(sceneFile, scene::SceneLimits::kMaxFileBytes));
}

}  // namespace hbf::planio
