// JSON for everything Ponder writes or reads as JSON (rollout lines, run
// files such as config.json and summary.json, cost profiles, reference data
// in tests): nlohmann's ordered_json, which keeps an object's keys in
// insertion order so that output is stable, and a few functions that report
// problems as an absl::Status naming the key instead of throwing.
//
//   Json line = {{"t", 0}, {"obs", std::vector<double>{0.25, -1.5}}};
//   line["terminated"] = false;
//   std::string text = DumpJson(line);  // {"t":0,"obs":[0.25,-1.5],...}
//   PONDER_ASSIGN_OR_RETURN(Json parsed, ParseJson(text));
//   PONDER_ASSIGN_OR_RETURN(int64_t t, JsonGet<int64_t>(parsed, "t"));
//   PONDER_ASSIGN_OR_RETURN(double plan,
//                           JsonGet<double>(budget, {"total", "wall",
//                           "plan"}));
//
// Integers stay integers, so int64 and uint64 values are exact (a 64-bit seed
// survives); doubles are written in the shortest form that parses back to the
// same bits, always with a fraction or an exponent (60.0); NaN and
// infinities, which JSON cannot express, are written as null.
//
// nlohmann throws on misuse (get<double>() of a string, at() of a missing
// key, dump() of a string that is not UTF-8): read values with JsonGet and
// friends, or check their type first, and write text with DumpJson.
#ifndef PONDER_COMMON_JSON_H_
#define PONDER_COMMON_JSON_H_

#include <initializer_list>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "nlohmann/json.hpp"

namespace ponder {

using Json = nlohmann::ordered_json;

// Nesting deeper than this is a parse error: copying, comparing and dumping a
// value recurse, so hostile input must not be able to exhaust the stack.
inline constexpr int kMaxJsonDepth = 256;

// Parses one JSON value (RFC 8259) surrounded by optional whitespace. Errors
// are InvalidArgument giving the line, column and byte offset; nesting deeper
// than kMaxJsonDepth and a key repeated in an object (named by its path) are
// errors too. Meant for Ponder's files, which are small: the checks run in
// nlohmann's callback parser, which rescans an array after each object in it
// (an array of 50,000 objects takes 0.4 s).
absl::StatusOr<Json> ParseJson(absl::string_view text);

// Compact one-line text. Never throws: bytes of strings that are not UTF-8
// are written as U+FFFD.
std::string DumpJson(const Json& json);

// Names a value in nested objects by its keys, outermost first: "seed" or
// {"total", "wall", "plan"}. Errors write it with dots: 'total.wall.plan'.
class JsonPath {
 public:
  JsonPath(const char* key) : keys_{key} {}
  JsonPath(absl::string_view key) : keys_{key} {}
  JsonPath(const std::string& key) : keys_{key} {}
  JsonPath(std::initializer_list<absl::string_view> keys) : keys_(keys) {}

  const std::vector<absl::string_view>& keys() const { return keys_; }
  // The first `count` keys joined by dots.
  std::string Prefix(size_t count) const;

 private:
  std::vector<absl::string_view> keys_;
};

// The value at `path` in `json`: NotFound("missing key 'total.wall'") if a key
// is absent, InvalidArgument if a step on the way is not an object.
absl::StatusOr<const Json*> JsonFind(const Json& json, const JsonPath& path);

// `value` as a T, one of bool, int, int64_t, uint64_t, double, std::string.
// Otherwise InvalidArgument("<what> holds a string, expected a number").
// Integer types take only JSON integers in their range (no fraction, no
// exponent), exactly; double takes any number.
template <typename T>
absl::StatusOr<T> JsonAs(const Json& value, absl::string_view what);

// The value at `path` as a T (see JsonAs), errors naming the key path:
// NotFound("missing key 'a.b'"), InvalidArgument("key 'a.b' holds a string,
// expected a number").
template <typename T>
absl::StatusOr<T> JsonGet(const Json& json, const JsonPath& path);

// The object or array at `path`, errors as JsonGet's.
absl::StatusOr<const Json*> JsonGetObject(const Json& json,
                                          const JsonPath& path);
absl::StatusOr<const Json*> JsonGetArray(const Json& json,
                                         const JsonPath& path);

}  // namespace ponder

#endif  // PONDER_COMMON_JSON_H_
