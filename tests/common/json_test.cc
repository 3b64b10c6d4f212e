#include "common/json.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "gtest/gtest.h"

namespace ponder {
namespace {

uint64_t Bits(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

double RoundTrip(double value) {
  absl::StatusOr<Json> parsed = Json::Parse(Json(value).Dump());
  EXPECT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_TRUE(parsed->is_number());
  return parsed->number();
}

TEST(JsonTest, DoublesRoundTripBitExact) {
  const double specials[] = {0.0,
                             -0.0,
                             0.1,
                             1.0 / 3.0,
                             -2.4,
                             0.20943951023931953,
                             9007199254740992.0,
                             9007199254740993.0,
                             1e300,
                             -1e-300,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest()};
  for (double value : specials) {
    EXPECT_EQ(Bits(RoundTrip(value)), Bits(value)) << Json(value).Dump();
  }
  std::mt19937_64 rng(1);
  for (int i = 0; i < 100000; ++i) {
    double value;
    const uint64_t bits = rng();
    std::memcpy(&value, &bits, sizeof(value));
    if (!std::isfinite(value)) continue;
    ASSERT_EQ(Bits(RoundTrip(value)), Bits(value)) << Json(value).Dump();
  }
}

TEST(JsonTest, IntegersPrintWithoutFraction) {
  EXPECT_EQ(Json(200).Dump(), "200");
  EXPECT_EQ(Json(-3.0).Dump(), "-3");
  EXPECT_EQ(Json(9007199254740992.0).Dump(), "9007199254740992");
  EXPECT_EQ(Json(int64_t{1} << 40).Dump(), "1099511627776");
  EXPECT_EQ(Json(-0.0).Dump(), "-0");
}

TEST(JsonTest, NonFiniteNumbersBecomeNull) {
  EXPECT_EQ(Json(std::numeric_limits<double>::quiet_NaN()).Dump(), "null");
  EXPECT_EQ(Json(-std::numeric_limits<double>::infinity()).Dump(), "null");
}

TEST(JsonTest, ObjectsKeepInsertionOrderAndSetReplacesInPlace) {
  Json object = Json::Object();
  object.Set("b", 1).Set("a", true).Set("c", nullptr).Set("b", "two");
  EXPECT_EQ(object.Dump(), R"({"b":"two","a":true,"c":null})");
  ASSERT_NE(object.Find("a"), nullptr);
  EXPECT_TRUE(object.Find("a")->bool_value());
  EXPECT_EQ(object.Find("missing"), nullptr);
}

TEST(JsonTest, NestedValuesRoundTrip) {
  Json value = Json::Object();
  value.Set("obs", Json::NumberArray({0.25, -1.5, 1e-9}))
      .Set("nested", Json::Array().Append(Json::Object()).Append(Json::Array()))
      .Set("name", "cart\"pole\"\n\t\\")
      .Set("empty", "");
  absl::StatusOr<Json> parsed = Json::Parse(value.Dump());
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(*parsed, value);
  EXPECT_EQ(parsed->Dump(), value.Dump());
}

TEST(JsonTest, EscapesAreWrittenAndRead) {
  std::string with_nul = "quote\" slash\\ nl\n cr\r tab\t bell\x07 nul";
  with_nul += '\0';
  with_nul += "end";
  const std::string dumped = Json(with_nul).Dump();
  EXPECT_EQ(dumped.find('\n'), std::string::npos);
  EXPECT_NE(dumped.find("\\u0007"), std::string::npos);
  EXPECT_NE(dumped.find("\\u0000"), std::string::npos);
  absl::StatusOr<Json> parsed = Json::Parse(dumped);
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(parsed->string_value(), with_nul);
}

TEST(JsonTest, UnicodeEscapesDecodeToUtf8) {
  absl::StatusOr<Json> parsed = Json::Parse(R"("\u00e9\u20ac\ud83d\ude00\/")");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(parsed->string_value(), "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80/");
  // UTF-8 passes through unescaped.
  EXPECT_EQ(Json(parsed->string_value()).Dump(),
            "\"\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80/\"");
}

TEST(JsonTest, ParsesWhitespaceAndLiterals) {
  absl::StatusOr<Json> parsed =
      Json::Parse(" \n{ \"a\" : [ true , false , null , -0.5e+2 ] }\r\n ");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  absl::StatusOr<const Json*> a = parsed->GetArray("a");
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_EQ((*a)->size(), 4u);
  EXPECT_TRUE((*a)->array()[0].bool_value());
  EXPECT_TRUE((*a)->array()[1].is_bool());
  EXPECT_TRUE((*a)->array()[2].is_null());
  EXPECT_EQ((*a)->array()[3].number(), -50.0);
}

TEST(JsonTest, TypedGettersNameTheKey) {
  absl::StatusOr<Json> parsed = Json::Parse(R"({"n": 1, "s": "x"})");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(*parsed->GetNumber("n"), 1.0);
  EXPECT_EQ(*parsed->GetString("s"), "x");
  absl::StatusOr<double> missing = parsed->GetNumber("m");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("\"m\""), std::string::npos);
  absl::StatusOr<double> wrong = parsed->GetNumber("s");
  EXPECT_EQ(wrong.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(wrong.status().message().find("\"s\""), std::string::npos);
  EXPECT_FALSE(parsed->GetBool("n").ok());
}

TEST(JsonTest, ParseErrorsGivePosition) {
  absl::StatusOr<Json> parsed = Json::Parse("{\"a\": 1,\n  \"b\": tru}");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(parsed.status().message().find("line 2, column 8"),
            std::string::npos)
      << parsed.status();
}

TEST(JsonTest, RejectsMalformedInput) {
  const char* bad[] = {"",
                       "   ",
                       "{",
                       "[1,]",
                       "[1 2]",
                       "{\"a\" 1}",
                       "{\"a\":1,}",
                       "{1:2}",
                       "01",
                       "1.",
                       ".5",
                       "1e",
                       "+1",
                       "-",
                       "nul",
                       "truex",
                       "\"abc",
                       "\"\\x\"",
                       "\"\\u12\"",
                       "\"\\ud800\"",
                       "\"\\udc00\"",
                       "\"a\nb\"",
                       "NaN",
                       "Infinity",
                       "1e999",
                       "{\"a\":1,\"a\":2}"};
  for (const char* text : bad) {
    EXPECT_FALSE(Json::Parse(text).ok()) << "accepted: " << text;
  }
}

TEST(JsonTest, RejectsTrailingGarbage) {
  absl::StatusOr<Json> parsed = Json::Parse("{} x");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("after the JSON value"),
            std::string::npos);
  EXPECT_FALSE(Json::Parse("1 2").ok());
}

TEST(JsonTest, DeepNestingIsAnErrorNotACrash) {
  const std::string deep(1000000, '[');
  absl::StatusOr<Json> parsed = Json::Parse(deep);
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("nesting"), std::string::npos);
  const std::string ok_depth =
      std::string(Json::kMaxDepth, '[') + std::string(Json::kMaxDepth, ']');
  EXPECT_TRUE(Json::Parse(ok_depth).ok());
}

}  // namespace
}  // namespace ponder
