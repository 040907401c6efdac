#include "io/JsonValue.h"

#include "io/NumberFormat.h"

#include <utility>

namespace hbf::io {

JsonValue JsonValue::null(SourcePos pos) {
    JsonValue v;
    v.pos_ = pos;
    return v;
}

JsonValue JsonValue::boolean(bool value, SourcePos pos) {
    JsonValue v;
    v.type_ = Type::Bool;
    v.bool_ = value;
    v.pos_ = pos;
    return v;
}

JsonValue JsonValue::number(double value, std::string token, SourcePos pos) {
    JsonValue v;
    v.type_ = Type::Number;
    v.number_ = value;
    v.text_ = std::move(token);
    v.pos_ = pos;
    return v;
}

JsonValue JsonValue::number(double value) {
    return number(value, formatDouble(value));
}

JsonValue JsonValue::integer(std::int64_t value) {
    return number(static_cast<double>(value), std::to_string(value));
}

JsonValue JsonValue::unsignedInteger(std::uint64_t value) {
    return number(static_cast<double>(value), std::to_string(value));
}

JsonValue JsonValue::string(std::string value, SourcePos pos) {
    JsonValue v;
    v.type_ = Type::String;
    v.text_ = std::move(value);
    v.pos_ = pos;
    return v;
}

JsonValue JsonValue::array(SourcePos pos) {
    JsonValue v;
    v.type_ = Type::Array;
    v.pos_ = pos;
    return v;
}

JsonValue JsonValue::object(SourcePos pos) {
    JsonValue v;
    v.type_ = Type::Object;
    v.pos_ = pos;
    return v;
}

bool JsonValue::isIntegerToken() const {
    if (type_ != Type::Number || text_.empty()) return false;
    return text_.find_first_of(".eE") == std::string::npos;
}

const JsonValue* JsonValue::find(std::string_view key) const {
    if (type_ != Type::Object) return nullptr;
    for (const JsonValue& member : children_) {
        if (member.key_ == key) return &member;
    }
    return nullptr;
}

JsonValue& JsonValue::push(JsonValue value) {
    children_.push_back(std::move(value));
    return children_.back();
}

JsonValue& JsonValue::set(std::string key, JsonValue value, SourcePos keyPos) {
    value.key_ = std::move(key);
    value.keyPos_ = keyPos;
    children_.push_back(std::move(value));
    return children_.back();
}

const char* JsonValue::typeName(Type type) {
    switch (type) {
        case Type::Null:
            return "null";
        case Type::Bool:
            return "boolean";
        case Type::Number:
            return "number";
        case Type::String:
            return "string";
        case Type::Array:
            return "array";
        case Type::Object:
            return "object";
    }
    return "?";
}

std::string describeType(JsonValue::Type type) {
    switch (type) {
        case JsonValue::Type::Null:
            return "null";
        case JsonValue::Type::Bool:
            return "a boolean";
        case JsonValue::Type::Number:
            return "a number";
        case JsonValue::Type::String:
            return "a string";
        case JsonValue::Type::Array:
            return "an array";
        case JsonValue::Type::Object:
            return "an object";
    }
    return "?";
}

}  // namespace hbf::io
