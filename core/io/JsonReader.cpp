#include "io/JsonReader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace hbf::io {

namespace {

std::string formatWhat(SourcePos pos, const std::string& path, const std::string& message) {
    std::string s = std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": ";
    if (!path.empty()) s += path + ": ";
    return s + message;
}

// One step of the field path: an object key or an array index.
struct PathStep {
    std::string key;
    std::size_t index = 0;
    bool isIndex = false;
};

std::string printable(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
}

class Parser {
  public:
    Parser(std::string_view text, const JsonLimits& limits) : text_(text), limits_(limits) {}

    JsonValue parseDocument() {
        if (text_.size() >= 3 && static_cast<unsigned char>(text_[0]) == 0xEF &&
            static_cast<unsigned char>(text_[1]) == 0xBB &&
            static_cast<unsigned char>(text_[2]) == 0xBF) {
            i_ = 3;  // a byte-order mark is not part of the document; column stays 1
        }
        skipWhitespace();
        if (atEnd()) fail("empty document: expected a JSON value");
        JsonValue root = parseValue(0);
        skipWhitespace();
        if (!atEnd()) fail("unexpected " + printable(peek()) + " after the end of the JSON value");
        return root;
    }

  private:
    [[noreturn]] void fail(const std::string& message) { failAt(here(), message); }
    [[noreturn]] void failAt(SourcePos pos, const std::string& message) {
        throw JsonSyntaxError(pos, pathString(), message);
    }

    std::string pathString() const {
        std::string s;
        for (const PathStep& step : path_) {
            if (step.isIndex) {
                s += "[" + std::to_string(step.index) + "]";
            } else {
                if (!s.empty()) s += '.';
                s += step.key;
            }
        }
        return s;
    }

    SourcePos here() const { return {line_, column_}; }
    bool atEnd() const { return i_ >= text_.size(); }
    char peek() const { return text_[i_]; }

    // Advances one byte; a column counts code points, so continuation bytes do not move it.
    void advance() {
        const auto c = static_cast<unsigned char>(text_[i_++]);
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((c & 0xC0) != 0x80) {
            ++column_;
        }
    }

    void skipWhitespace() {
        while (!atEnd()) {
            const char c = peek();
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                advance();
            } else if (c == '/' && i_ + 1 < text_.size() &&
                       (text_[i_ + 1] == '/' || text_[i_ + 1] == '*')) {
                fail("comments are not allowed in JSON");
            } else {
                return;
            }
        }
    }

    void countValue() {
        if (++values_ > limits_.maxValues) {
            fail("too many values (the limit is " + std::to_string(limits_.maxValues) + ")");
        }
    }

    JsonValue parseValue(std::size_t depth) {
        countValue();
        const SourcePos start = here();
        const char c = peek();
        switch (c) {
            case '{':
                return parseObject(depth + 1);
            case '[':
                return parseArray(depth + 1);
            case '"':
                return JsonValue::string(parseString(), start);
            case 't':
                expectWord("true");
                return JsonValue::boolean(true, start);
            case 'f':
                expectWord("false");
                return JsonValue::boolean(false, start);
            case 'n':
                expectWord("null");
                return JsonValue::null(start);
            default:
                break;
        }
        if (c == '-' || (c >= '0' && c <= '9')) return parseNumber();
        if (c == 'N' || c == 'I' || c == '+' || c == 'i') {
            rejectNonFinite();
        }
        if (c == '.') fail("a number must start with a digit (write 0.5, not .5)");
        if (c == '\'') fail("strings must use double quotes");
        if (c == ']' || c == '}')
            fail("expected a value before " + printable(c) + " (trailing comma?)");
        fail("unexpected " + printable(c) + ": expected a JSON value");
    }

    [[noreturn]] void rejectNonFinite() {
        std::size_t j = i_;
        while (j < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[j])) ||
                                    text_[j] == '+' || text_[j] == '-')) {
            ++j;
        }
        const std::string word(text_.substr(i_, std::min<std::size_t>(j - i_, 20)));
        fail("'" + word +
             "' is not a JSON number: JSON has no NaN or Infinity; every number must be finite");
    }

    void expectWord(std::string_view word) {
        if (text_.substr(i_, word.size()) != word) {
            if (peek() == 'i' || peek() == 'n') {
                std::string lower;
                for (std::size_t j = i_; j < text_.size() && j < i_ + 9; ++j) {
                    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(text_[j])));
                }
                if (lower.rfind("nan", 0) == 0 || lower.rfind("inf", 0) == 0) rejectNonFinite();
            }
            fail("unexpected " + printable(peek()) + ": expected a JSON value");
        }
        for (std::size_t k = 0; k < word.size(); ++k) advance();
        if (!atEnd() && std::isalnum(static_cast<unsigned char>(peek()))) {
            fail("unexpected " + printable(peek()) + " after '" + std::string(word) + "'");
        }
    }

    JsonValue parseNumber() {
        const SourcePos start = here();
        const std::size_t begin = i_;
        auto digit = [&] { return !atEnd() && peek() >= '0' && peek() <= '9'; };
        if (peek() == '-') {
            advance();
            if (!atEnd() && (peek() == 'I' || peek() == 'i' || peek() == 'N')) {
                i_ = begin;
                column_ = start.column;
                rejectNonFinite();
            }
            if (!digit()) fail("expected a digit after '-'");
        }
        if (peek() == '0') {
            advance();
            if (digit()) failAt(start, "numbers must not have leading zeros");
        } else {
            while (digit()) advance();
        }
        if (!atEnd() && peek() == '.') {
            advance();
            if (!digit()) fail("expected a digit after the decimal point");
            while (digit()) advance();
        }
        if (!atEnd() && (peek() == 'e' || peek() == 'E')) {
            advance();
            if (!atEnd() && (peek() == '+' || peek() == '-')) advance();
            if (!digit()) fail("expected a digit in the exponent");
            while (digit()) advance();
        }
        if (!atEnd() && (std::isalpha(static_cast<unsigned char>(peek())) || peek() == '.')) {
            fail("unexpected " + printable(peek()) + " in a number");
        }
        std::string token(text_.substr(begin, i_ - begin));
        double value = 0.0;
        const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
        if (result.ec == std::errc::result_out_of_range || !std::isfinite(value)) {
            const bool tiny = token.find_first_of("eE") != std::string::npos &&
                              token.find("e-") != std::string::npos;
            std::string shown = token.size() > 40 ? token.substr(0, 40) + "..." : token;
            failAt(start, "number " + shown +
                              (tiny ? " is too small for a double (underflows to zero)"
                                    : " is too large for a double (overflows to infinity)"));
        }
        if (result.ec != std::errc() || result.ptr != token.data() + token.size()) {
            failAt(start, "malformed number '" + token + "'");
        }
        return JsonValue::number(value, std::move(token), start);
    }

    static void appendUtf8(std::string& out, std::uint32_t cp) {
        if (cp < 0x80) {
            out += static_cast<char>(cp);
        } else if (cp < 0x800) {
            out += static_cast<char>(0xC0 | (cp >> 6));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += static_cast<char>(0xE0 | (cp >> 12));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (cp >> 18));
            out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    std::uint32_t parseHex4() {
        std::uint32_t v = 0;
        for (int k = 0; k < 4; ++k) {
            if (atEnd()) fail("unterminated \\u escape");
            const char c = peek();
            v <<= 4;
            if (c >= '0' && c <= '9')
                v |= static_cast<std::uint32_t>(c - '0');
            else if (c >= 'a' && c <= 'f')
                v |= static_cast<std::uint32_t>(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F')
                v |= static_cast<std::uint32_t>(c - 'A' + 10);
            else
                fail("expected four hex digits after \\u");
            advance();
        }
        return v;
    }

    // Validates one raw UTF-8 sequence starting at i_ and copies it.
    void copyUtf8(std::string& out) {
        const auto b0 = static_cast<unsigned char>(peek());
        int extra = 0;
        std::uint32_t cp = 0;
        if (b0 >= 0xC2 && b0 <= 0xDF) {
            extra = 1;
            cp = b0 & 0x1F;
        } else if (b0 >= 0xE0 && b0 <= 0xEF) {
            extra = 2;
            cp = b0 & 0x0F;
        } else if (b0 >= 0xF0 && b0 <= 0xF4) {
            extra = 3;
            cp = b0 & 0x07;
        } else
            fail("invalid UTF-8 in string");
        if (i_ + static_cast<std::size_t>(extra) >= text_.size()) {
            fail("invalid UTF-8 in string (truncated sequence)");
        }
        for (int k = 1; k <= extra; ++k) {
            const auto b = static_cast<unsigned char>(text_[i_ + static_cast<std::size_t>(k)]);
            if ((b & 0xC0) != 0x80) fail("invalid UTF-8 in string");
            cp = (cp << 6) | (b & 0x3F);
        }
        const bool overlong = (extra == 2 && cp < 0x800) || (extra == 3 && cp < 0x10000);
        if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)
            fail("invalid UTF-8 in string");
        for (int k = 0; k <= extra; ++k) {
            out += peek();
            advance();
        }
    }

    std::string parseString() {
        const SourcePos start = here();
        advance();  // opening quote
        std::string out;
        while (true) {
            if (atEnd()) failAt(start, "unterminated string");
            if (out.size() > limits_.maxStringBytes) {
                failAt(start,
                       "string longer than " + std::to_string(limits_.maxStringBytes) + " bytes");
            }
            const char c = peek();
            const auto u = static_cast<unsigned char>(c);
            if (c == '"') {
                advance();
                return out;
            }
            if (u < 0x20) {
                if (c == '\n')
                    failAt(start, "unterminated string (a string cannot span lines; write \\n)");
                fail("control character " + printable(c) + " in a string must be escaped");
            }
            if (c == '\\') {
                advance();
                if (atEnd()) failAt(start, "unterminated string");
                const char e = peek();
                advance();
                switch (e) {
                    case '"':
                        out += '"';
                        break;
                    case '\\':
                        out += '\\';
                        break;
                    case '/':
                        out += '/';
                        break;
                    case 'b':
                        out += '\b';
                        break;
                    case 'f':
                        out += '\f';
                        break;
                    case 'n':
                        out += '\n';
                        break;
                    case 'r':
                        out += '\r';
                        break;
                    case 't':
                        out += '\t';
                        break;
                    case 'u': {
                        std::uint32_t cp = parseHex4();
                        if (cp >= 0xD800 && cp <= 0xDBFF) {
                            if (text_.substr(i_, 2) != "\\u")
                                fail("unpaired UTF-16 surrogate in \\u escape");
                            advance();
                            advance();
                            const std::uint32_t lo = parseHex4();
                            if (lo < 0xDC00 || lo > 0xDFFF)
                                fail("unpaired UTF-16 surrogate in \\u escape");
                            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                        } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
                            fail("unpaired UTF-16 surrogate in \\u escape");
                        }
                        appendUtf8(out, cp);
                        break;
                    }
                    default:
                        fail("invalid escape '\\" + std::string(1, e) + "' in a string");
                }
                continue;
            }
            if (u < 0x80) {
                out += c;
                advance();
            } else {
                copyUtf8(out);
            }
        }
    }

    void enter(std::size_t depth) {
        if (depth > limits_.maxDepth) {
            fail("nesting deeper than " + std::to_string(limits_.maxDepth) + " levels");
        }
    }

    JsonValue parseArray(std::size_t depth) {
        enter(depth);
        JsonValue array = JsonValue::array(here());
        advance();
        skipWhitespace();
        if (!atEnd() && peek() == ']') {
            advance();
            return array;
        }
        path_.push_back({{}, 0, true});
        while (true) {
            skipWhitespace();
            if (atEnd()) fail("unexpected end of file inside an array (missing ']')");
            path_.back().index = array.size();
            array.push(parseValue(depth));
            skipWhitespace();
            if (atEnd()) fail("unexpected end of file inside an array (missing ']')");
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == ']') {
                advance();
                break;
            }
            fail("expected ',' or ']' after an array element, got " + printable(peek()));
        }
        path_.pop_back();
        return array;
    }

    JsonValue parseObject(std::size_t depth) {
        enter(depth);
        JsonValue object = JsonValue::object(here());
        advance();
        skipWhitespace();
        if (!atEnd() && peek() == '}') {
            advance();
            return object;
        }
        while (true) {
            skipWhitespace();
            if (atEnd()) fail("unexpected end of file inside an object (missing '}')");
            if (peek() != '"') {
                if (peek() == '}') fail("expected a key before '}' (trailing comma?)");
                fail("expected a key in double quotes, got " + printable(peek()));
            }
            const SourcePos keyPos = here();
            std::string key = parseString();
            skipWhitespace();
            path_.push_back({key, 0, false});
            if (atEnd() || peek() != ':') fail("expected ':' after the key");
            advance();
            skipWhitespace();
            if (atEnd()) fail("unexpected end of file: expected a value");
            JsonValue value = parseValue(depth);
            path_.pop_back();
            object.set(std::move(key), std::move(value), keyPos);
            skipWhitespace();
            if (atEnd()) fail("unexpected end of file inside an object (missing '}')");
            if (peek() == ',') {
                advance();
                continue;
            }
            if (peek() == '}') {
                advance();
                break;
            }
            fail("expected ',' or '}' after an object member, got " + printable(peek()));
        }
        rejectDuplicateKeys(object);
        return object;
    }

    // O(n log n): an object with 100,000 members must not take quadratic time.
    void rejectDuplicateKeys(const JsonValue& object) {
        const auto& members = object.children();
        std::vector<std::size_t> order(members.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            return members[a].key() < members[b].key();
        });
        std::size_t worst = members.size();
        std::size_t first = 0;
        for (std::size_t k = 1; k < order.size(); ++k) {
            if (members[order[k]].key() == members[order[k - 1]].key() && order[k] < worst) {
                worst = order[k];
                first = order[k - 1];
            }
        }
        if (worst == members.size()) return;
        const JsonValue& dup = members[worst];
        path_.push_back({dup.key(), 0, false});
        failAt(dup.keyPos(), "duplicate key '" + dup.key() + "' (first at line " +
                                 std::to_string(members[first].keyPos().line) + ")");
    }

    std::string_view text_;
    const JsonLimits& limits_;
    std::size_t i_ = 0;
    std::uint32_t line_ = 1;
    std::uint32_t column_ = 1;
    std::size_t values_ = 0;
    std::vector<PathStep> path_;
};

}  // namespace

JsonSyntaxError::JsonSyntaxError(SourcePos pos, std::string path, std::string message)
    : std::runtime_error(formatWhat(pos, path, message)),
      pos_(pos),
      path_(std::move(path)),
      message_(std::move(message)) {}

JsonValue parseJson(std::string_view text, const JsonLimits& limits) {
    Parser parser(text, limits);
    return parser.parseDocument();
}

}  // namespace hbf::io
