#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hbf::io {

// Where a JSON token starts in its file: 1-based line and column (columns count Unicode code
// points, so a message points at the character a user sees in an editor).
struct SourcePos {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

// A parsed JSON value that remembers its position in the source text. nlohmann::json (3.11) does
// not record positions, and every error a scene loader reports must name a line and column
// (docs/scene-format.md), hence this small tree. Objects keep their members in file order and
// each member carries its key and the key's position.
class JsonValue {
  public:
    enum class Type { Null, Bool, Number, String, Array, Object };

    JsonValue() = default;
    static JsonValue null(SourcePos pos = {});
    static JsonValue boolean(bool value, SourcePos pos = {});
    // `token` is the number as written (kept so integers beyond 2^53 are read exactly).
    static JsonValue number(double value, std::string token, SourcePos pos = {});
    static JsonValue number(double value);
    static JsonValue integer(std::int64_t value);
    static JsonValue unsignedInteger(std::uint64_t value);
    static JsonValue string(std::string value, SourcePos pos = {});
    static JsonValue array(SourcePos pos = {});
    static JsonValue object(SourcePos pos = {});

    Type type() const { return type_; }
    bool isNull() const { return type_ == Type::Null; }
    bool isBool() const { return type_ == Type::Bool; }
    bool isNumber() const { return type_ == Type::Number; }
    bool isString() const { return type_ == Type::String; }
    bool isArray() const { return type_ == Type::Array; }
    bool isObject() const { return type_ == Type::Object; }

    SourcePos pos() const { return pos_; }
    bool boolValue() const { return bool_; }
    double numberValue() const { return number_; }
    // The number exactly as written in the file, or as the writer will write it.
    const std::string& numberToken() const { return text_; }
    // True when the token has no fraction and no exponent ("12", "-3").
    bool isIntegerToken() const;
    const std::string& stringValue() const { return text_; }

    // Array elements, or object members in file order.
    const std::vector<JsonValue>& children() const { return children_; }
    std::vector<JsonValue>& children() { return children_; }
    std::size_t size() const { return children_.size(); }
    const JsonValue& operator[](std::size_t i) const { return children_[i]; }

    // Object members only: the key of this value within its parent object.
    const std::string& key() const { return key_; }
    SourcePos keyPos() const { return keyPos_; }
    // The member with this key, or nullptr.
    const JsonValue* find(std::string_view key) const;

    // Building (writer side, parser side).
    JsonValue& push(JsonValue value);
    JsonValue& set(std::string key, JsonValue value, SourcePos keyPos = {});

    static const char* typeName(Type type);

  private:
    Type type_ = Type::Null;
    SourcePos pos_;
    bool bool_ = false;
    double number_ = 0.0;
    std::string text_;
    std::vector<JsonValue> children_;
    std::string key_;
    SourcePos keyPos_;
};

// The name of a JSON type with an article, for messages: "a string", "an array".
std::string describeType(JsonValue::Type type);

}  // namespace hbf::io
