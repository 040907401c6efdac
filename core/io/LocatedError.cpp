#include "io/LocatedError.h"

#include <utility>

namespace hbf::io {
namespace {

std::string format(const std::string& file, std::uint32_t line, std::uint32_t column,
                   const std::string& field, const std::string& message) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
    s += ": ";
    if (!field.empty()) s += field + ": ";
    return s + message;
}

}  // namespace

LocatedError::LocatedError(std::string file, std::uint32_t line, std::uint32_t column,
                           std::string field, std::string message)
    : std::runtime_error(format(file, line, column, field, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      message_(std::move(message)) {}

}  // namespace hbf::io
