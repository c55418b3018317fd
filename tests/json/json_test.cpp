// The JSON parser refuses what RFC 8259 refuses (with the line and column), never recurses past its depth
// limit, and the writer's numbers parse back to the same double.
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "json/json_writer.h"

namespace qv {
namespace {

TEST(JsonParse, ReadsEveryKindOfValueAndKeepsKeyOrder) {
  Expected<JsonValue> r = parse_json(R"({"b":[1,-2.5e3,true,false,null],"a":"x\u00e9\n","c":{}})");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_EQ(r->object.size(), 3u);
  EXPECT_EQ(r->object[0].first, "b");
  const JsonValue& b = *r->find("b");
  ASSERT_EQ(b.array.size(), 5u);
  EXPECT_EQ(b.array[1].number, -2500.0);
  EXPECT_TRUE(b.array[2].boolean);
  EXPECT_TRUE(b.array[4].is_null());
  EXPECT_EQ(r->find("a")->string, "x\xc3\xa9\n");
  EXPECT_TRUE(r->find("c")->is_object());
  EXPECT_EQ(r->find("missing"), nullptr);
}

TEST(JsonParse, RefusesWhatTheRfcRefusesWithAPosition) {
  for (const char* bad : {"", "{", "[1,]", "{\"a\":1,}", "01", "1.", ".5", "NaN", "Infinity", "'x'", "{a:1}", "\"\\x\"",
                          "\"\x01\"", "[1] 2", "tru", "\"\\ud800\""}) {
    Expected<JsonValue> r = parse_json(bad);
    ASSERT_FALSE(r.has_value()) << bad;
    EXPECT_EQ(r.error().kind, ErrorKind::bad_input) << bad;
    EXPECT_EQ(r.error().message.rfind("line 1, column ", 0), 0u) << bad << ": " << r.error().message;
  }
  Expected<JsonValue> r = parse_json("{\n  \"a\" 1}");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().message, "line 2, column 7: expected ':'");
}

TEST(JsonParse, DeepNestingIsRefusedNotRecursedInto) {
  std::string deep(100000, '[');
  Expected<JsonValue> r = parse_json(deep, 64);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("nesting deeper than 64"), std::string::npos) << r.error().message;
  std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_TRUE(parse_json(ok, 64).has_value());
}

TEST(JsonValue, ARepeatedKeyIsNamedByItsPath) {
  // Written by hand: the paths are the ones a reader of the text would give.
  const struct {
    const char* text;
    const char* path;
  } cases[] = {
      {R"({"a":1,"b":2})", ""},
      {R"({"a":1,"a":2})", "a"},
      {R"({"accessors":[{"count":3},{"count":3,"type":"SCALAR","count":4294967295}]})", "accessors[1].count"},
      {R"({"x":{"y":[[{"k":1,"\u006b":2}]]}})", "x.y[0][0].k"},  // the same key after unescaping
      {R"([{"a":1},{"a":1}])", ""},                              // equal objects in an array are no repeat
      {R"({"a":{"b":1},"c":{"b":1}})", ""},
  };
  for (const auto& c : cases) {
    Expected<JsonValue> parsed = parse_json(c.text);
    ASSERT_TRUE(parsed.has_value()) << c.text;
    EXPECT_EQ(first_repeated_key(*parsed), c.path) << c.text;
  }
}

TEST(JsonWriter, DelAndC1ControlsAreEscapedAndReadBackTheSame) {
  // ESC, DEL and U+009B (CSI, C2 9B in UTF-8) act on a terminal; U+00A0 (C2 A0) is text.
  const std::string text =
      "a\x1b[2J\x7f\xc2\x9b"
      "31m\xc2\xa0z";
  const std::string quoted = json_quote(text);
  EXPECT_EQ(quoted, "\"a\\u001b[2J\\u007f\\u009b31m\xc2\xa0z\"");
  const Expected<JsonValue> back = parse_json(quoted);
  ASSERT_TRUE(back.has_value()) << back.error().message;
  EXPECT_EQ(back->string, text);
}

TEST(JsonWriter, DoublesAndFloatsRoundTripExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 2000; ++i) {
    double d = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
    float f = static_cast<float>(d);
    JsonWriter json(false);
    json.begin_array().value(d).value_float(f).end_array();
    Expected<JsonValue> r = parse_json(json.str());
    ASSERT_TRUE(r.has_value()) << json.str();
    EXPECT_EQ(r->array[0].number, d);
    EXPECT_EQ(static_cast<float>(r->array[1].number), f);
  }
}

TEST(JsonWriter, NonFiniteBecomesNullAndStringsAreEscaped) {
  JsonWriter json(false);
  json.begin_object()
      .key("nan")
      .value(std::numeric_limits<double>::quiet_NaN())
      .key("text")
      .value("a\"b\\c\n\x01")
      .key("raw")
      .raw("{\"x\":1}")
      .end_object();
  EXPECT_EQ(json.str(), "{\"nan\":null,\"text\":\"a\\\"b\\\\c\\n\\u0001\",\"raw\":{\"x\":1}}");
  Expected<JsonValue> r = parse_json(json.str());
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->find("text")->string, "a\"b\\c\n\x01");
  EXPECT_EQ(r->find("raw")->find("x")->number, 1.0);
}

}  // namespace
}  // namespace qv
