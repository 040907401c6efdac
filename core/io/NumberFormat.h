#pragma once

#include <string>

namespace hbf::io {

// The shortest decimal text that reads back as exactly `value` (std::to_chars), in JSON syntax:
// "0.1", "3", "-0", "1e+21". `value` must be finite. This is what makes save(load(x)) byte-stable.
std::string formatDouble(double value);

}  // namespace hbf::io
