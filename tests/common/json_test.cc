// The JSON adapter: exact numbers, statuses naming the key, refused input.
#include "common/json.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using ::testing::HasSubstr;

uint64_t Bits(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

Json Parsed(absl::string_view text) {
  absl::StatusOr<Json> parsed = ParseJson(text);
  EXPECT_TRUE(parsed.ok()) << parsed.status();
  return parsed.value_or(Json());
}

double RoundTrip(double value) {
  absl::StatusOr<double> back =
      JsonGet<double>(Parsed(DumpJson({{"x", value}})), "x");
  EXPECT_TRUE(back.ok()) << back.status();
  return back.value_or(0.0);
}

TEST(JsonTest, DoublesRoundTripBitExact) {
  const double specials[] = {0.0,
                             -0.0,
                             0.1,
                             1.0 / 3.0,
                             -2.4,
                             60.0,
                             0.20943951023931953,
                             9007199254740993.0,
                             1e300,
                             1e-300,
                             -1e-300,
                             5e-324,
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest()};
  for (double value : specials) {
    EXPECT_EQ(Bits(RoundTrip(value)), Bits(value)) << DumpJson(value);
  }
  std::mt19937_64 rng(1);
  for (int i = 0; i < 100000; ++i) {
    double value;
    const uint64_t bits = rng();
    std::memcpy(&value, &bits, sizeof(value));
    if (!std::isfinite(value)) continue;
    ASSERT_EQ(Bits(RoundTrip(value)), Bits(value)) << DumpJson(value);
  }
}

TEST(JsonTest, DoublesKeepAFractionIntegersDoNot) {
  EXPECT_EQ(DumpJson(60.0), "60.0");
  EXPECT_EQ(DumpJson(-0.0), "-0.0");
  EXPECT_EQ(DumpJson(0.1), "0.1");
  EXPECT_EQ(DumpJson(200), "200");
  EXPECT_EQ(DumpJson(int64_t{1} << 40), "1099511627776");
}

TEST(JsonTest, Int64AndUint64ExtremesAreExact) {
  const int64_t int64_min = std::numeric_limits<int64_t>::min();
  const int64_t int64_max = std::numeric_limits<int64_t>::max();
  const uint64_t uint64_max = std::numeric_limits<uint64_t>::max();
  const uint64_t above_2_63 = (uint64_t{1} << 63) + 1;
  const Json json = Parsed(DumpJson({{"min", int64_min},
                                     {"max", int64_max},
                                     {"umax", uint64_max},
                                     {"big", above_2_63}}));
  EXPECT_EQ(DumpJson(json["big"]), "9223372036854775809");
  EXPECT_EQ(JsonGet<int64_t>(json, "min").value(), int64_min);
  EXPECT_EQ(JsonGet<int64_t>(json, "max").value(), int64_max);
  EXPECT_EQ(JsonGet<uint64_t>(json, "max").value(),
            static_cast<uint64_t>(int64_max));
  EXPECT_EQ(JsonGet<uint64_t>(json, "umax").value(), uint64_max);
  EXPECT_EQ(JsonGet<uint64_t>(json, "big").value(), above_2_63);
}

TEST(JsonTest, IntegersOutOfRangeOrFractionalAreRefused) {
  const Json json = Parsed(
      R"({"big": 9223372036854775809, "negative": -1, "half": 2.5,
          "whole": 3.0, "wide": 2147483648})");
  absl::StatusOr<int64_t> big = JsonGet<int64_t>(json, "big");
  EXPECT_EQ(big.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(big.status().message(),
              HasSubstr("key 'big' holds 9223372036854775809, expected an "
                        "integer from -9223372036854775808 to "
                        "9223372036854775807"));
  EXPECT_FALSE(JsonGet<uint64_t>(json, "negative").ok());
  EXPECT_FALSE(JsonGet<int>(json, "wide").ok());
  absl::StatusOr<int64_t> half = JsonGet<int64_t>(json, "half");
  EXPECT_EQ(half.status().message(),
            "key 'half' holds 2.5, expected an integer");
  // A number written with a fraction is a double, even a whole one.
  EXPECT_FALSE(JsonGet<int>(json, "whole").ok());
  EXPECT_EQ(JsonGet<double>(json, "whole").value(), 3.0);
  // Any number reads as a double.
  EXPECT_EQ(JsonGet<double>(json, "negative").value(), -1.0);
}

TEST(JsonTest, NonFiniteNumbersDumpAsNull) {
  EXPECT_EQ(DumpJson(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(DumpJson(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(DumpJson(-std::numeric_limits<double>::infinity()), "null");
}

TEST(JsonTest, ObjectsKeepInsertionOrderAndAssignmentReplacesInPlace) {
  Json object = Json::object();
  object["b"] = 1;
  object["a"] = true;
  object["c"] = nullptr;
  object["b"] = "two";
  EXPECT_EQ(DumpJson(object), R"({"b":"two","a":true,"c":null})");
  EXPECT_EQ(DumpJson(Parsed(R"({"z":1,"y":2,"x":3})")),
            R"({"z":1,"y":2,"x":3})");
}

TEST(JsonTest, NestedValuesRoundTrip) {
  const Json value = {{"obs", {0.25, -1.5, 1e-9}},
                      {"nested", {Json::object(), Json::array()}},
                      {"name", "cart\"pole\"\n\t\\"},
                      {"empty", ""}};
  const Json parsed = Parsed(DumpJson(value));
  EXPECT_EQ(parsed, value);
  EXPECT_EQ(DumpJson(parsed), DumpJson(value));
}

TEST(JsonTest, StringsThatAreNotUtf8DumpWithoutThrowing) {
  EXPECT_EQ(DumpJson("a\xff"), "\"a\xEF\xBF\xBD\"");  // U+FFFD
  EXPECT_EQ(DumpJson("\xC3\xA9"), "\"\xC3\xA9\"");    // UTF-8 passes through
  EXPECT_EQ(DumpJson("bell\x07"), R"("bell\u0007")");
}

TEST(JsonTest, TypedReadersNameTheKeyPath) {
  const Json json =
      Parsed(R"({"n": 1, "s": "x", "total": {"wall": {"plan": 2.5}}})");
  EXPECT_EQ(JsonGet<int>(json, "n").value(), 1);
  EXPECT_EQ(JsonGet<std::string>(json, "s").value(), "x");
  EXPECT_EQ(JsonGet<double>(json, {"total", "wall", "plan"}).value(), 2.5);

  absl::StatusOr<double> missing = JsonGet<double>(json, "m");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(missing.status().message(), "missing key 'm'");
  absl::StatusOr<double> deep = JsonGet<double>(json, {"total", "cpu", "plan"});
  EXPECT_EQ(deep.status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(deep.status().message(), "missing key 'total.cpu'");

  absl::StatusOr<double> wrong = JsonGet<double>(json, "s");
  EXPECT_EQ(wrong.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(wrong.status().message(),
            "key 's' holds a string, expected a number");
  EXPECT_EQ(JsonGet<bool>(json, "n").status().message(),
            "key 'n' holds 1, expected a bool");
  EXPECT_EQ(JsonGet<double>(json, {"n", "x"}).status().message(),
            "key 'n' holds 1, expected an object");
  EXPECT_EQ(JsonGet<double>(Json::array(), "x").status().message(),
            "expected an object holding key 'x', got an array");
  EXPECT_EQ(JsonGetArray(json, {"total", "wall"}).status().message(),
            "key 'total.wall' holds an object, expected an array");
  absl::StatusOr<const Json*> wall = JsonGetObject(json, {"total", "wall"});
  ASSERT_TRUE(wall.ok()) << wall.status();
  EXPECT_EQ(JsonAs<double>((**wall)["plan"], "plan").value(), 2.5);
}

TEST(JsonTest, ParseErrorsGiveThePosition) {
  absl::StatusOr<Json> parsed = ParseJson("{\"a\": 1,\n  \"b\": tru}");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(parsed.status().message(), HasSubstr("line 2, column"));
  EXPECT_THAT(parsed.status().message(), HasSubstr("byte offset 20"));
}

TEST(JsonTest, RejectsMalformedInput) {
  const char* bad[] = {"",           "   ",         "{",
                       "[1,]",       "[1 2]",       "{\"a\" 1}",
                       "{\"a\":1,}", "{1:2}",       "01",
                       "1.",         ".5",          "1e",
                       "+1",         "-",           "nul",
                       "truex",      "\"abc",       "\"\\x\"",
                       "\"\\u12\"",  "\"\\ud800\"", "\"\\udc00\"",
                       "\"a\nb\"",   "\"a\xff\"",   "NaN",
                       "Infinity",   "1e999",       "{} x",
                       "1 2"};
  for (const char* text : bad) {
    absl::StatusOr<Json> parsed = ParseJson(text);
    ASSERT_FALSE(parsed.ok()) << "accepted: " << text;
    EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(parsed.status().message(), HasSubstr("JSON parse error"));
  }
}

TEST(JsonTest, DuplicateKeysAreRefusedNamingTheirPath) {
  absl::StatusOr<Json> parsed = ParseJson(R"({"a":1,"a":2})");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(parsed.status().message(), HasSubstr("duplicate key 'a'"));
  parsed = ParseJson(
      R"({"processes": [{"name": "learner"}, {"name": "actor-0"},
                        {"name": "x", "wall": [[], {"plan": 1, "plan": 2}]}]})");
  ASSERT_FALSE(parsed.ok());
  EXPECT_THAT(parsed.status().message(),
              HasSubstr("duplicate key 'processes[2].wall[1].plan'"));
  // The same key in different objects is fine.
  EXPECT_TRUE(ParseJson(R"([{"a": 1}, {"a": 2, "b": {"a": 3}}])").ok());
}

TEST(JsonTest, DeepNestingIsAnErrorNotACrash) {
  const std::string deep(1000000, '[');
  absl::StatusOr<Json> parsed = ParseJson(deep);
  ASSERT_FALSE(parsed.ok());
  EXPECT_THAT(parsed.status().message(), HasSubstr("nesting deeper than 256"));
  EXPECT_TRUE(ParseJson(std::string(kMaxJsonDepth, '[') +
                        std::string(kMaxJsonDepth, ']'))
                  .ok());
  EXPECT_FALSE(ParseJson(std::string(kMaxJsonDepth + 1, '[') +
                         std::string(kMaxJsonDepth + 1, ']'))
                   .ok());
  std::string objects;
  for (int i = 0; i <= kMaxJsonDepth; ++i) objects += "{\"a\":";
  objects += '1';
  objects.append(kMaxJsonDepth + 1, '}');
  EXPECT_FALSE(ParseJson(objects).ok());
}

}  // namespace
}  // namespace ponder
