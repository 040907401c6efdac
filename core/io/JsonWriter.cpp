#include "io/JsonWriter.h"

#include "io/NumberFormat.h"

#include <algorithm>
#include <cstddef>

namespace hbf::io {

namespace {

constexpr std::size_t kColumns = 100;
constexpr int kInlineDepth = 2;

int nestingDepth(const JsonValue& v) {
    if (!v.isArray() && !v.isObject()) return 0;
    int deepest = 0;
    for (const JsonValue& child : v.children()) deepest = std::max(deepest, nestingDepth(child));
    return deepest + 1;
}

std::string scalarText(const JsonValue& v) {
    switch (v.type()) {
        case JsonValue::Type::Null:
            return "null";
        case JsonValue::Type::Bool:
            return v.boolValue() ? "true" : "false";
        case JsonValue::Type::Number:
            return v.numberToken().empty() ? formatDouble(v.numberValue()) : v.numberToken();
        case JsonValue::Type::String:
            return quoteJsonString(v.stringValue());
        default:
            return {};
    }
}

// How a container written on one line separates its items and a member's key from its value.
struct Separators {
    const char* item;
    const char* key;
};
constexpr Separators kSpaced{", ", ": "};  // writeJson: a pose or a colour that reads as one line
constexpr Separators kTight{",", ":"};     // writeJsonLine

std::string inlineText(const JsonValue& v, const Separators& sep = kSpaced) {
    if (v.isArray()) {
        std::string s = "[";
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) s += sep.item;
            s += inlineText(v[i], sep);
        }
        return s + "]";
    }
    if (v.isObject()) {
        std::string s = "{";
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) s += sep.item;
            s += quoteJsonString(v[i].key()) + sep.key + inlineText(v[i], sep);
        }
        return s + "}";
    }
    return scalarText(v);
}

// Writes `v` whose first character lands at column `startColumn` of a line indented by `indent`.
void write(std::string& out, const JsonValue& v, std::size_t indent, std::size_t startColumn) {
    if (!v.isArray() && !v.isObject()) {
        out += scalarText(v);
        return;
    }
    if (v.size() == 0) {
        out += v.isArray() ? "[]" : "{}";
        return;
    }
    if (nestingDepth(v) <= kInlineDepth) {
        const std::string text = inlineText(v);
        if (startColumn + text.size() + 1 <= kColumns) {  // +1 for a trailing comma
            out += text;
            return;
        }
    }
    const std::string pad(indent + 2, ' ');
    out += v.isArray() ? "[\n" : "{\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
        out += pad;
        std::size_t column = pad.size();
        if (v.isObject()) {
            const std::string key = quoteJsonString(v[i].key()) + ": ";
            out += key;
            column += key.size();
        }
        write(out, v[i], indent + 2, column);
        if (i + 1 < v.size()) out += ',';
        out += '\n';
    }
    out += std::string(indent, ' ');
    out += v.isArray() ? "]" : "}";
}

}  // namespace

std::string quoteJsonString(const std::string& text) {
    static const char* hex = "0123456789abcdef";
    std::string s = "\"";
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        switch (c) {
            case '"':
                s += "\\\"";
                break;
            case '\\':
                s += "\\\\";
                break;
            case '\b':
                s += "\\b";
                break;
            case '\f':
                s += "\\f";
                break;
            case '\n':
                s += "\\n";
                break;
            case '\r':
                s += "\\r";
                break;
            case '\t':
                s += "\\t";
                break;
            default:
                if (u < 0x20) {
                    s += "\\u00";
                    s += hex[u >> 4];
                    s += hex[u & 15];
                } else {
                    s += c;
                }
        }
    }
    return s + "\"";
}

std::string writeJson(const JsonValue& value) {
    std::string out;
    write(out, value, 0, 0);
    out += '\n';
    return out;
}

std::string writeJsonLine(const JsonValue& value) {
    return inlineText(value, kTight) + '\n';
}

}  // namespace hbf::io
