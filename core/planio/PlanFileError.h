#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hbf::planio {

// Why a plan file was refused. what() is "file:line:column: field.path: message", as for scene
// files (line and column left out when the error is about the file as a whole).
class PlanFileError : public std::runtime_error {
  public:
    PlanFileError(std::string file, std::uint32_t line, std::uint32_t column, std::string field,
                  std::string message);
    const std::string& file() const { return file_; }
    std::uint32_t line() const { return line_; }
    std::uint32_t column() const { return column_; }
    const std::string& field() const { return field_; }
    const std::string& message() const { return message_; }

  private:
    std::string file_;
    std::uint32_t line_;
    std::uint32_t column_;
    std::string field_;
    std::string message_;
};

}  // namespace hbf::planio
