#include "common/json.h"

#include <cstdint>
#include <limits>
#include <set>
#include <type_traits>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace ponder {
namespace {

// nlohmann's message without its "[json.exception.parse_error.101] " tag.
absl::string_view Message(const Json::exception& error) {
  absl::string_view what = error.what();
  const size_t tag_end = what.find("] ");
  return tag_end == absl::string_view::npos ? what : what.substr(tag_end + 2);
}

// Thrown by ParseGuard to stop the parser; the reason is in the guard.
struct Refused {};

// The parser callback: refuses what nlohmann accepts but Ponder's files must
// not hold (deep nesting, repeated keys, which nlohmann resolves silently by
// keeping the last). It follows the open objects and arrays to name the path
// of a repeated key.
class ParseGuard {
 public:
  bool operator()(int depth, Json::parse_event_t event, const Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth) {
          Refuse(absl::StrCat("nesting deeper than ", kMaxJsonDepth));
        }
        open_.emplace_back(event == Json::parse_event_t::object_start);
        break;
      case Json::parse_event_t::key: {
        Open& object = open_.back();
        object.key = parsed.get<std::string>();
        if (!object.keys.insert(object.key).second) {
          Refuse(absl::StrCat("duplicate key '", Path(), "'"));
        }
        break;
      }
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        open_.pop_back();
        EndElement();
        break;
      case Json::parse_event_t::value:
        EndElement();
        break;
    }
    return true;
  }

  const absl::Status& error() const { return error_; }

 private:
  // An object or array being parsed.
  struct Open {
    explicit Open(bool is_object) : is_object(is_object) {}
    bool is_object;
    std::set<std::string> keys;  // an object's keys so far
    std::string key;             // an object's key being parsed
    int64_t elements = 0;        // an array's elements so far
  };

  [[noreturn]] void Refuse(absl::string_view why) {
    error_ =
        absl::InvalidArgumentError(absl::StrCat("JSON parse error: ", why));
    throw Refused();
  }

  // A value just ended; in an array, that is one more element.
  void EndElement() {
    if (!open_.empty() && !open_.back().is_object) ++open_.back().elements;
  }

  // Where the parser is, e.g. "processes[1].name".
  std::string Path() const {
    std::string path;
    for (const Open& open : open_) {
      if (!open.is_object) {
        absl::StrAppend(&path, "[", open.elements, "]");
      } else {
        absl::StrAppend(&path, path.empty() ? "" : ".", open.key);
      }
    }
    return path;
  }

  std::vector<Open> open_;
  absl::Status error_;
};

// "a string", "an object", ...; a number as its text.
std::string Describe(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a bool";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    default:
      return DumpJson(value);
  }
}

absl::Status Mistyped(absl::string_view what, const Json& value,
                      absl::string_view expected) {
  return absl::InvalidArgumentError(
      absl::StrCat(what, " holds ", Describe(value), ", expected ", expected));
}

template <typename T>
absl::StatusOr<T> AsInteger(const Json& value, absl::string_view what) {
  // nlohmann keeps non-negative integers as uint64 and negative ones as
  // int64; either converts exactly if T can hold it.
  if (value.is_number_unsigned()) {
    const uint64_t number = value.get<uint64_t>();
    if (std::in_range<T>(number)) return static_cast<T>(number);
  } else if (value.is_number_integer()) {
    const int64_t number = value.get<int64_t>();
    if (std::in_range<T>(number)) return static_cast<T>(number);
  } else {
    return Mistyped(what, value, "an integer");
  }
  return Mistyped(
      what, value,
      absl::StrCat("an integer from ", std::numeric_limits<T>::min(), " to ",
                   std::numeric_limits<T>::max()));
}

std::string KeyName(const JsonPath& path, size_t count) {
  return absl::StrCat("key '", path.Prefix(count), "'");
}

absl::StatusOr<const Json*> Container(const Json& json, const JsonPath& path,
                                      bool object) {
  absl::StatusOr<const Json*> value = JsonFind(json, path);
  if (!value.ok()) return value.status();
  if (object ? !(*value)->is_object() : !(*value)->is_array()) {
    return Mistyped(KeyName(path, path.keys().size()), **value,
                    object ? "an object" : "an array");
  }
  return value;
}

}  // namespace

absl::StatusOr<Json> ParseJson(absl::string_view text) {
  ParseGuard guard;
  try {
    return Json::parse(
        text.begin(), text.end(),
        [&guard](int depth, Json::parse_event_t event, Json& parsed) {
          return guard(depth, event, parsed);
        });
  } catch (const Refused&) {
    return guard.error();
  } catch (const Json::parse_error& error) {
    // The message gives the line and column.
    return absl::InvalidArgumentError(absl::StrCat(
        "JSON ", Message(error), " (byte offset ", error.byte, ")"));
  } catch (const Json::exception& error) {
    // Such as a number out of the range of a double.
    return absl::InvalidArgumentError(
        absl::StrCat("JSON parse error: ", Message(error)));
  }
}

std::string DumpJson(const Json& json) {
  return json.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string JsonPath::Prefix(size_t count) const {
  return absl::StrJoin(keys_.begin(), keys_.begin() + count, ".");
}

absl::StatusOr<const Json*> JsonFind(const Json& json, const JsonPath& path) {
  const Json* value = &json;
  for (size_t i = 0; i < path.keys().size(); ++i) {
    if (!value->is_object()) {
      if (i == 0) {
        return absl::InvalidArgumentError(
            absl::StrCat("expected an object holding ", KeyName(path, 1),
                         ", got ", Describe(*value)));
      }
      return Mistyped(KeyName(path, i), *value, "an object");
    }
    const absl::string_view key = path.keys()[i];
    auto member = value->find(std::string_view(key.data(), key.size()));
    if (member == value->end()) {
      return absl::NotFoundError(
          absl::StrCat("missing ", KeyName(path, i + 1)));
    }
    value = &*member;
  }
  return value;
}

template <typename T>
absl::StatusOr<T> JsonAs(const Json& value, absl::string_view what) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!value.is_boolean()) return Mistyped(what, value, "a bool");
    return value.get<bool>();
  } else if constexpr (std::is_same_v<T, double>) {
    if (!value.is_number()) return Mistyped(what, value, "a number");
    return value.get<double>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!value.is_string()) return Mistyped(what, value, "a string");
    return value.get<std::string>();
  } else {
    return AsInteger<T>(value, what);
  }
}

template <typename T>
absl::StatusOr<T> JsonGet(const Json& json, const JsonPath& path) {
  absl::StatusOr<const Json*> value = JsonFind(json, path);
  if (!value.ok()) return value.status();
  return JsonAs<T>(**value, KeyName(path, path.keys().size()));
}

absl::StatusOr<const Json*> JsonGetObject(const Json& json,
                                          const JsonPath& path) {
  return Container(json, path, /*object=*/true);
}

absl::StatusOr<const Json*> JsonGetArray(const Json& json,
                                         const JsonPath& path) {
  return Container(json, path, /*object=*/false);
}

// The types JsonAs and JsonGet support.
#define PONDER_JSON_TYPE(T)                                             \
  template absl::StatusOr<T> JsonAs<T>(const Json&, absl::string_view); \
  template absl::StatusOr<T> JsonGet<T>(const Json&, const JsonPath&);
PONDER_JSON_TYPE(bool)
PONDER_JSON_TYPE(int)
PONDER_JSON_TYPE(int64_t)
PONDER_JSON_TYPE(uint64_t)
PONDER_JSON_TYPE(double)
PONDER_JSON_TYPE(std::string)
#undef PONDER_JSON_TYPE

}  // namespace ponder
