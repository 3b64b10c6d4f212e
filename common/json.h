// A small JSON value: build it, dump it on one line, parse it back.
//
// Used for everything Ponder writes or reads as JSON (rollout lines, run files
// such as config.json and summary.json, reference data in tests). Numbers are
// doubles and are written so that parsing gives back the same bits; objects
// keep their keys in insertion order, so output is stable.
//
//   Json line = Json::Object();
//   line.Set("t", 0).Set("obs", Json::Array().Append(0.25).Append(-1.5));
//   std::string text = line.Dump();  // {"t":0,"obs":[0.25,-1.5]}
//   PONDER_ASSIGN_OR_RETURN(Json parsed, Json::Parse(text));
//   PONDER_ASSIGN_OR_RETURN(double t, parsed.GetNumber("t"));
//
// Accessors of the wrong type (e.g. number() on a string) return a neutral
// value (0, false, empty) rather than crash; the Get* helpers return a status
// naming the key instead, which is what file readers want.
#ifndef PONDER_COMMON_JSON_H_
#define PONDER_COMMON_JSON_H_

#include <concepts>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ponder {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  // Nesting deeper than this is a parse error, so hostile input cannot
  // exhaust the stack.
  static constexpr int kMaxDepth = 256;

  Json() = default;  // null
  Json(std::nullptr_t) {}
  Json(bool value) : type_(Type::kBool), number_(value ? 1.0 : 0.0) {}
  Json(double value) : type_(Type::kNumber), number_(value) {}
  template <std::integral T>
  requires(!std::same_as<T, bool>) Json(T value)
      : type_(Type::kNumber), number_(static_cast<double>(value)) {}
  Json(const char* value) : type_(Type::kString), string_(value) {}
  Json(std::string value) : type_(Type::kString), string_(std::move(value)) {}
  Json(absl::string_view value) : type_(Type::kString), string_(value) {}
#ifndef ABSL_USES_STD_STRING_VIEW
  // Debian's Abseil has its own string_view; accept the standard one too.
  Json(std::string_view value) : type_(Type::kString), string_(value) {}
#endif

  static Json Array();
  static Json Object();
  // An array of numbers, e.g. an observation.
  static Json NumberArray(const std::vector<double>& values);

  // On an object: sets `key`, replacing an existing value in place (so the
  // key keeps its position). Turns a null into an object first. Returns *this
  // for chaining. Ignored on other types.
  Json& Set(absl::string_view key, Json value);
  // On an array: appends. Turns a null into an array first. Ignored on other
  // types.
  Json& Append(Json value);

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_bool() const { return type_ == Type::kBool; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_object() const { return type_ == Type::kObject; }

  bool bool_value() const { return is_bool() && number_ != 0.0; }
  double number() const { return is_number() ? number_ : 0.0; }
  const std::string& string_value() const { return string_; }
  // Elements of an array, or the values of an object (in key order).
  const std::vector<Json>& array() const { return elements_; }
  // Keys of an object, parallel to array().
  const std::vector<std::string>& keys() const { return keys_; }
  // Elements of an array or members of an object; 0 otherwise.
  size_t size() const { return elements_.size(); }

  // The member named `key` of an object, or nullptr.
  const Json* Find(absl::string_view key) const;

  // Typed member access for readers of files: NotFound if `key` is missing,
  // InvalidArgument if it holds another type; both name the key.
  absl::StatusOr<double> GetNumber(absl::string_view key) const;
  absl::StatusOr<bool> GetBool(absl::string_view key) const;
  absl::StatusOr<std::string> GetString(absl::string_view key) const;
  absl::StatusOr<const Json*> GetArray(absl::string_view key) const;
  absl::StatusOr<const Json*> GetObject(absl::string_view key) const;

  // Parses one JSON value (RFC 8259) surrounded by optional whitespace.
  // Errors are InvalidArgument and give the line, column and byte offset.
  // Duplicate keys in an object are an error.
  static absl::StatusOr<Json> Parse(absl::string_view text);

  // Compact one-line text. Doubles use the shortest form that parses back to
  // the same bits (integers up to 2^53 without a fraction or exponent);
  // NaN and infinities, which JSON cannot express, are written as null.
  std::string Dump() const;
  void DumpTo(std::string* out) const;

  // Structural equality; object key order matters, numbers compare by value.
  bool operator==(const Json& other) const;

 private:
  Type type_ = Type::kNull;
  double number_ = 0.0;  // also holds a bool as 0/1
  std::string string_;
  std::vector<Json> elements_;
  std::vector<std::string> keys_;
};

// Appends the shortest text that parses back to exactly `value` (see Dump()).
void AppendJsonNumber(double value, std::string* out);

}  // namespace ponder

#endif  // PONDER_COMMON_JSON_H_
