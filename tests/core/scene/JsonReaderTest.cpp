#include "io/JsonReader.h"
#include "io/JsonWriter.h"
#include "io/NumberFormat.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace {

using hbf::io::JsonSyntaxError;
using hbf::io::JsonValue;
using hbf::io::parseJson;

JsonSyntaxError errorOf(const std::string& text, const hbf::io::JsonLimits& limits = {}) {
    try {
        parseJson(text, limits);
    } catch (const JsonSyntaxError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for: " << text.substr(0, 80);
    return JsonSyntaxError({}, {}, {});
}

TEST(JsonReader, RecordsLineAndColumnOfEveryValue) {
    const JsonValue v = parseJson("{\n  \"a\": [1,\n        true],\n  \"b\": \"x\"\n}");
    ASSERT_TRUE(v.isObject());
    const JsonValue* a = v.find("a");
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->keyPos().line, 2u);
    EXPECT_EQ(a->keyPos().column, 3u);
    EXPECT_EQ(a->pos().line, 2u);
    EXPECT_EQ(a->pos().column, 8u);
    EXPECT_EQ((*a)[1].pos().line, 3u);
    EXPECT_EQ((*a)[1].pos().column, 9u);
    EXPECT_EQ(v.find("b")->stringValue(), "x");
}

TEST(JsonReader, ColumnsCountCharactersNotBytes) {
    const JsonSyntaxError e = errorOf("{\"näme\": \"é\" x}");
    EXPECT_EQ(e.pos().line, 1u);
    EXPECT_EQ(e.pos().column, 14u);
}

TEST(JsonReader, DecodesEscapesAndSurrogatePairs) {
    const JsonValue v = parseJson(R"(["a\"b\\\/\n\t", "\u00e9\ud83d\ude00"])");
    EXPECT_EQ(v[0].stringValue(), "a\"b\\/\n\t");
    EXPECT_EQ(v[1].stringValue(), "\xc3\xa9\xf0\x9f\x98\x80");
    EXPECT_NE(std::string(errorOf(R"(["\ud83d"])").what()).find("unpaired UTF-16 surrogate"),
              std::string::npos);
}

TEST(JsonReader, RejectsNanAndInfinityTokensWithAClearMessage) {
    for (const char* text : {"[NaN]", "[nan]", "[Infinity]", "[-Infinity]", "[+1]", "[inf]"}) {
        const std::string what = errorOf(text).what();
        EXPECT_NE(what.find("JSON has no NaN or Infinity"), std::string::npos)
            << text << ": " << what;
        EXPECT_NE(what.find("[0]"), std::string::npos) << what;
    }
}

TEST(JsonReader, RejectsNumbersThatOverflowOrUnderflowADouble) {
    EXPECT_NE(std::string(errorOf("[1e999]").what()).find("overflows to infinity"),
              std::string::npos);
    EXPECT_NE(std::string(errorOf("[-1e999]").what()).find("overflows to infinity"),
              std::string::npos);
    EXPECT_NE(std::string(errorOf("[1e-999]").what()).find("underflows to zero"),
              std::string::npos);
    EXPECT_DOUBLE_EQ(parseJson("[1.7976931348623157e308]")[0].numberValue(),
                     std::numeric_limits<double>::max());
}

TEST(JsonReader, NumbersReadBackExactlyFromTheirShortestForm) {
    for (const double x :
         {0.1, 1.0 / 3.0, -0.0, 1e-300, 5e-324, 123456789.123456789, 0.74, -2.356194490192345}) {
        std::string text = "[";
        text += hbf::io::formatDouble(x);
        text += ']';
        const double y = parseJson(text)[0].numberValue();
        EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << text;
    }
}

TEST(JsonReader, RejectsStrictJsonViolations) {
    EXPECT_NE(std::string(errorOf("[1,]").what()).find("trailing comma"), std::string::npos);
    EXPECT_NE(std::string(errorOf("{\"a\":1,}").what()).find("trailing comma"), std::string::npos);
    EXPECT_NE(std::string(errorOf("// x\n{}").what()).find("comments are not allowed"),
              std::string::npos);
    EXPECT_NE(std::string(errorOf("[01]").what()).find("leading zeros"), std::string::npos);
    EXPECT_NE(std::string(errorOf("['a']").what()).find("double quotes"), std::string::npos);
    EXPECT_NE(std::string(errorOf("[.5]").what()).find("must start with a digit"),
              std::string::npos);
    EXPECT_NE(std::string(errorOf("{} x").what()).find("after the end of the JSON value"),
              std::string::npos);
    EXPECT_NE(std::string(errorOf("").what()).find("empty document"), std::string::npos);
    EXPECT_NE(std::string(errorOf("[\"a\nb\"]").what()).find("unterminated string"),
              std::string::npos);
    EXPECT_NE(std::string(errorOf("[\"\xff\"]").what()).find("invalid UTF-8"), std::string::npos);
    EXPECT_NE(std::string(errorOf("[\"\xc0\xaf\"]").what()).find("invalid UTF-8"),
              std::string::npos);
    EXPECT_NE(std::string(errorOf("[tru]").what()).find("expected a JSON value"),
              std::string::npos);
}

TEST(JsonReader, RejectsDuplicateKeysAtTheSecondOccurrence) {
    const JsonSyntaxError e = errorOf("{\"a\": 1,\n \"b\": {\"x\": 1, \"x\": 2}}");
    EXPECT_EQ(e.pos().line, 2u);
    EXPECT_EQ(e.pos().column, 16u);
    EXPECT_EQ(e.path(), "b.x");
    EXPECT_EQ(e.message(), "duplicate key 'x' (first at line 2)");
}

TEST(JsonReader, DuplicateKeyCheckIsNotQuadratic) {
    std::string text = "{";
    for (int i = 0; i < 100000; ++i) text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":0";
    text += "}";
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(parseJson(text).size(), 100000u);
    // Linear takes ~0.1 s here; a pairwise check (5e9 key comparisons) takes far longer than the
    // bound, which leaves room for a loaded CI machine.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(JsonReader, TenThousandLevelsOfNestingFailCleanlyAtTheLimit) {
    const std::string deep = std::string(10000, '[') + std::string(10000, ']');
    const JsonSyntaxError e = errorOf(deep);
    EXPECT_EQ(e.message(), "nesting deeper than 64 levels");
    EXPECT_EQ(e.pos().column, 65u);
    const std::string objects = [] {
        std::string s;
        for (int i = 0; i < 10000; ++i) s += "{\"a\":";
        return s + "1" + std::string(10000, '}');
    }();
    EXPECT_EQ(errorOf(objects).message(), "nesting deeper than 64 levels");
    // 64 levels are fine.
    EXPECT_NO_THROW(parseJson(std::string(64, '[') + std::string(64, ']')));
}

TEST(JsonReader, BoundsTheNumberOfValues) {
    hbf::io::JsonLimits limits;
    limits.maxValues = 10;
    EXPECT_NE(
        std::string(errorOf("[0,0,0,0,0,0,0,0,0,0,0]", limits).what()).find("too many values"),
        std::string::npos);
}

TEST(JsonReader, SkipsAByteOrderMark) {
    EXPECT_TRUE(parseJson("\xef\xbb\xbf{}").isObject());
}

TEST(JsonWriter, WritesCanonicalTextThatParsesBackToTheSameText) {
    JsonValue root = JsonValue::object();
    root.set("name", JsonValue::string("tab\there \"quoted\""));
    JsonValue pose = JsonValue::object();
    JsonValue xyz = JsonValue::array();
    for (double x : {0.1, -0.0, 1e21}) xyz.push(JsonValue::number(x));
    pose.set("xyz", std::move(xyz));
    root.set("pose", std::move(pose));
    JsonValue list = JsonValue::array();
    for (int i = 0; i < 3; ++i) {
        JsonValue item = JsonValue::object();
        item.set("nested", root.children()[1]);
        list.push(std::move(item));
    }
    root.set("list", std::move(list));
    root.set("empty", JsonValue::array());
    const std::string text = hbf::io::writeJson(root);
    EXPECT_EQ(text,
              "{\n"
              "  \"name\": \"tab\\there \\\"quoted\\\"\",\n"
              "  \"pose\": {\"xyz\": [0.1, -0, 1e+21]},\n"
              "  \"list\": [\n"
              "    {\n"
              "      \"nested\": {\"xyz\": [0.1, -0, 1e+21]}\n"
              "    },\n"
              "    {\n"
              "      \"nested\": {\"xyz\": [0.1, -0, 1e+21]}\n"
              "    },\n"
              "    {\n"
              "      \"nested\": {\"xyz\": [0.1, -0, 1e+21]}\n"
              "    }\n"
              "  ],\n"
              "  \"empty\": []\n"
              "}\n");
    EXPECT_EQ(hbf::io::writeJson(parseJson(text)), text);
}

TEST(JsonWriter, WritesOneLineWithoutSpacesThatParsesBackToTheSameTree) {
    JsonValue root = JsonValue::object();
    root.set("name", JsonValue::string("a \"b\"\n"));
    JsonValue list = JsonValue::array();
    for (double x : {0.1, -0.0, 1e21}) list.push(JsonValue::number(x));
    JsonValue nested = JsonValue::object();
    nested.set("list", std::move(list));
    nested.set("empty", JsonValue::object());
    root.set("nested", std::move(nested));
    root.set("count", JsonValue::integer(-7));
    root.set("ok", JsonValue::boolean(true));
    root.set("none", JsonValue::null());
    const std::string line = hbf::io::writeJsonLine(root);
    EXPECT_EQ(line,
              "{\"name\":\"a \\\"b\\\"\\n\",\"nested\":{\"list\":[0.1,-0,1e+21],\"empty\":{}},"
              "\"count\":-7,\"ok\":true,\"none\":null}\n");
    EXPECT_EQ(hbf::io::writeJsonLine(parseJson(line)), line);
    EXPECT_EQ(hbf::io::writeJson(parseJson(line)), hbf::io::writeJson(root));
}

}  // namespace
