#pragma once
// The bytes of save number `generation` in the crash-safe saving test (docs/reliability.md): a
// header naming the generation, then a body derived from it, of a size that varies with it, so
// that a torn or mixed file is told from every real version.
#include <cstdint>
#include <optional>
#include <string>

namespace hbf::reliability {

inline std::string saveContent(std::uint64_t generation) {
    std::string text = "generation " + std::to_string(generation) + "\n";
    const std::size_t size = 48 * 1024 + (generation % 13) * 1111;
    std::uint64_t x = generation * 0x9E3779B97F4A7C15ull + 1;
    while (text.size() < size) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        text += static_cast<char>('a' + x % 26);
    }
    return text;
}

// The generation whose exact bytes `text` is, or nothing when it is no version at all.
inline std::optional<std::uint64_t> saveGeneration(const std::string& text) {
    constexpr const char* kPrefix = "generation ";
    if (text.rfind(kPrefix, 0) != 0) return std::nullopt;
    const std::size_t end = text.find('\n');
    if (end == std::string::npos || end == 11 || end > 40) return std::nullopt;
    std::uint64_t g = 0;
    for (std::size_t i = 11; i < end; ++i) {
        if (text[i] < '0' || text[i] > '9') return std::nullopt;
        g = g * 10 + static_cast<std::uint64_t>(text[i] - '0');
    }
    if (saveContent(g) != text) return std::nullopt;
    return g;
}

}  // namespace hbf::reliability
