#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hbf::io {

// An error about one place in a text file: what() is "file:line:column: field.path: message"
// (line and column left out when the error is about the file as a whole, e.g. it is too large;
// the field left out when there is none). The scene and plan file errors are this.
class LocatedError : public std::runtime_error {
  public:
    LocatedError(std::string file, std::uint32_t line, std::uint32_t column, std::string field,
                 std::string message);

    const std::string& file() const { return file_; }
    std::uint32_t line() const { return line_; }      // 1-based; 0 when not about one place
    std::uint32_t column() const { return column_; }  // 1-based; 0 when not about one place
    const std::string& field() const { return field_; }
    const std::string& message() const { return message_; }

  private:
    std::string file_;
    std::uint32_t line_;
    std::uint32_t column_;
    std::string field_;
    std::string message_;
};

}  // namespace hbf::io
