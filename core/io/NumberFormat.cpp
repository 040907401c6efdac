#include "io/NumberFormat.h"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace hbf::io {

std::string formatDouble(double value) {
    if (!std::isfinite(value))
        throw std::invalid_argument("formatDouble: JSON cannot hold a non-finite number");
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (result.ec != std::errc()) throw std::runtime_error("formatDouble: std::to_chars failed");
    return std::string(buffer.data(), result.ptr);
}

}  // namespace hbf::io
