#pragma once

#include "io/JsonValue.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hbf::io {

// Bounds that keep a hostile file from exhausting the stack or the memory (docs/scene-format.md).
// Depth bounds the parser's recursion and the recursive destruction of the tree alike.
struct JsonLimits {
    std::size_t maxDepth = 64;        // nested arrays/objects; a scene needs about 6
    std::size_t maxValues = 250'000;  // values in the whole document (~100 bytes each in memory)
    std::size_t maxStringBytes = 1u << 20;
};

// A document that is not JSON (or breaks a limit), with the position and the field path of the
// place where parsing stopped. what() is "line:column: path: message".
class JsonSyntaxError : public std::runtime_error {
  public:
    JsonSyntaxError(SourcePos pos, std::string path, std::string message);
    SourcePos pos() const { return pos_; }
    const std::string& path() const { return path_; }
    const std::string& message() const { return message_; }

  private:
    SourcePos pos_;
    std::string path_;
    std::string message_;
};

// Strict JSON (RFC 8259): no comments, no trailing commas, no NaN/Infinity, no duplicate keys,
// valid UTF-8; a number that overflows a double (1e999) is an error, never infinity. A leading
// UTF-8 byte-order mark is skipped. Recursive descent with an explicit depth limit.
JsonValue parseJson(std::string_view text, const JsonLimits& limits = {});

}  // namespace hbf::io
