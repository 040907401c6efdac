#pragma once

#include "blocksworld/BlocksWorldSpec.h"

#include <stdexcept>
#include <string>

namespace hbf::blocksworld {

// A problem file that cannot be used. what() is "file:line:column: field: message" (the field, e.g.
// "initial[1][0]", left out when there is none; line and column left out when the file cannot be
// read).
class ProblemFileError : public std::runtime_error {
  public:
    ProblemFileError(const std::string& message, std::string file, int line = 0, int column = 0)
        : std::runtime_error(message), file_(std::move(file)), line_(line), column_(column) {}
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }

  private:
    std::string file_;
    int line_;
    int column_;
};

// Reads `{"kind": "blocksworld", "initial": [["a","b"],["c"]], "goal": [["b","a"]]}` (optional
// "name" and "description"). `source` names the text in messages (usually the path).
class BlocksWorldLoader {
  public:
    static BlocksWorldSpec parse(const std::string& text, const std::string& source);
    static BlocksWorldSpec loadFile(const std::string& path);
    // The value of the top-level "kind" field, or "" when absent; throws ProblemFileError on a
    // syntax error. For dispatching on the problem kind before choosing a loader.
    static std::string peekKind(const std::string& text, const std::string& source);
    static std::string readFile(const std::string& path);  // throws ProblemFileError
    static constexpr int kMaxBlocks = 300;                 // the graph has ~2 n² actions
};

}  // namespace hbf::blocksworld
