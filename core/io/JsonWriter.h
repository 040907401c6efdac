#pragma once

#include "io/JsonValue.h"

#include <string>

namespace hbf::io {

// Canonical JSON text: members in the order they were added, numbers as their shortest
// round-trip form, two-space indentation, and a container written on one line when it nests at
// most two levels and fits in 100 columns (so a pose or a colour reads as one line). The same
// tree always gives the same bytes, and parseJson() of the text gives the same tree back.
std::string writeJson(const JsonValue& value);

// The same tree on one line with no spaces (`{"a":1,"b":[2,3]}`) and a newline: output that a
// program reads a line at a time (`hbf plan --json`). Members and numbers as in writeJson.
std::string writeJsonLine(const JsonValue& value);

// A JSON string literal with quotes; control characters escaped, other UTF-8 kept as is.
std::string quoteJsonString(const std::string& text);

}  // namespace hbf::io
