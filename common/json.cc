#include "common/json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace ponder {
namespace {

// Doubles with |v| <= 2^53 that are whole numbers print as integers: every
// such value is exactly representable, so the text round-trips.
constexpr double kMaxExactInteger = 9007199254740992.0;

const char* TypeName(Json::Type type) {
  switch (type) {
    case Json::Type::kNull:
      return "null";
    case Json::Type::kBool:
      return "a bool";
    case Json::Type::kNumber:
      return "a number";
    case Json::Type::kString:
      return "a string";
    case Json::Type::kArray:
      return "an array";
    case Json::Type::kObject:
      return "an object";
  }
  return "unknown";
}

// JSON's two-character escapes: the letter after the backslash and the byte
// it stands for. '/' may be escaped on input but need not be on output.
struct Escape {
  char letter;
  char byte;
};
constexpr Escape kEscapes[] = {{'"', '"'},  {'\\', '\\'}, {'/', '/'},
                               {'b', '\b'}, {'f', '\f'},  {'n', '\n'},
                               {'r', '\r'}, {'t', '\t'}};

void AppendEscaped(const std::string& text, std::string* out) {
  out->push_back('"');
  for (unsigned char c : text) {
    const Escape* escape = nullptr;
    for (const Escape& candidate : kEscapes) {
      if (candidate.byte == static_cast<char>(c) && c != '/') {
        escape = &candidate;
      }
    }
    if (escape != nullptr) {
      out->push_back('\\');
      out->push_back(escape->letter);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
      out->append(buffer);
    } else {
      out->push_back(static_cast<char>(c));
    }
  }
  out->push_back('"');
}

void AppendUtf8(uint32_t code_point, std::string* out) {
  if (code_point < 0x80) {
    out->push_back(static_cast<char>(code_point));
  } else if (code_point < 0x800) {
    out->push_back(static_cast<char>(0xC0 | (code_point >> 6)));
    out->push_back(static_cast<char>(0x80 | (code_point & 0x3F)));
  } else if (code_point < 0x10000) {
    out->push_back(static_cast<char>(0xE0 | (code_point >> 12)));
    out->push_back(static_cast<char>(0x80 | ((code_point >> 6) & 0x3F)));
    out->push_back(static_cast<char>(0x80 | (code_point & 0x3F)));
  } else {
    out->push_back(static_cast<char>(0xF0 | (code_point >> 18)));
    out->push_back(static_cast<char>(0x80 | ((code_point >> 12) & 0x3F)));
    out->push_back(static_cast<char>(0x80 | ((code_point >> 6) & 0x3F)));
    out->push_back(static_cast<char>(0x80 | (code_point & 0x3F)));
  }
}

// Recursive-descent parser over a string; `pos_` is the next byte to read.
class Parser {
 public:
  explicit Parser(absl::string_view text) : text_(text) {}

  absl::StatusOr<Json> ParseDocument() {
    Json value;
    if (!ParseValue(0, &value)) return error_;
    SkipWhitespace();
    if (pos_ != text_.size()) {
      Fail("unexpected text after the JSON value");
      return error_;
    }
    return value;
  }

 private:
  // Records the first error at the current position; returns false so that
  // callers can `return Fail(...)`.
  bool Fail(absl::string_view message) {
    if (!error_.ok()) return false;
    int line = 1;
    size_t line_start = 0;
    for (size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    error_ = absl::InvalidArgumentError(
        absl::StrCat("JSON parse error at line ", line, ", column ",
                     pos_ - line_start + 1, " (offset ", pos_, "): ", message));
    return false;
  }

  void SkipWhitespace() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' ||
            text_[pos_] == '\r')) {
      ++pos_;
    }
  }

  bool Consume(absl::string_view literal) {
    if (text_.substr(pos_, literal.size()) != literal) return false;
    pos_ += literal.size();
    return true;
  }

  bool ParseValue(int depth, Json* out) {
    if (depth > Json::kMaxDepth) {
      return Fail(absl::StrCat("nesting deeper than ", Json::kMaxDepth));
    }
    SkipWhitespace();
    if (pos_ >= text_.size()) return Fail("unexpected end of input");
    switch (text_[pos_]) {
      case '{':
        return ParseObject(depth, out);
      case '[':
        return ParseArray(depth, out);
      case '"': {
        std::string text;
        if (!ParseString(&text)) return false;
        *out = Json(std::move(text));
        return true;
      }
      case 't':
        if (Consume("true")) {
          *out = Json(true);
          return true;
        }
        break;
      case 'f':
        if (Consume("false")) {
          *out = Json(false);
          return true;
        }
        break;
      case 'n':
        if (Consume("null")) {
          *out = Json();
          return true;
        }
        break;
      default:
        if (text_[pos_] == '-' || (text_[pos_] >= '0' && text_[pos_] <= '9')) {
          return ParseNumber(out);
        }
    }
    return Fail("expected a value");
  }

  bool ParseObject(int depth, Json* out) {
    ++pos_;  // '{'
    *out = Json::Object();
    SkipWhitespace();
    if (Consume("}")) return true;
    while (true) {
      SkipWhitespace();
      if (pos_ >= text_.size() || text_[pos_] != '"') {
        return Fail("expected a string key");
      }
      const size_t key_pos = pos_;
      std::string key;
      if (!ParseString(&key)) return false;
      if (out->Find(key) != nullptr) {
        pos_ = key_pos;
        return Fail(absl::StrCat("duplicate key \"", key, "\""));
      }
      SkipWhitespace();
      if (!Consume(":")) return Fail("expected ':' after an object key");
      Json value;
      if (!ParseValue(depth + 1, &value)) return false;
      out->Set(key, std::move(value));
      SkipWhitespace();
      if (Consume("}")) return true;
      if (!Consume(",")) return Fail("expected ',' or '}' in an object");
    }
  }

  bool ParseArray(int depth, Json* out) {
    ++pos_;  // '['
    *out = Json::Array();
    SkipWhitespace();
    if (Consume("]")) return true;
    while (true) {
      Json value;
      if (!ParseValue(depth + 1, &value)) return false;
      out->Append(std::move(value));
      SkipWhitespace();
      if (Consume("]")) return true;
      if (!Consume(",")) return Fail("expected ',' or ']' in an array");
    }
  }

  bool ParseHex4(uint32_t* out) {
    if (pos_ + 4 > text_.size()) return Fail("truncated \\u escape");
    uint32_t value = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = text_[pos_ + i];
      value <<= 4;
      if (c >= '0' && c <= '9') {
        value |= c - '0';
      } else if (c >= 'a' && c <= 'f') {
        value |= c - 'a' + 10;
      } else if (c >= 'A' && c <= 'F') {
        value |= c - 'A' + 10;
      } else {
        return Fail("bad hex digit in \\u escape");
      }
    }
    pos_ += 4;
    *out = value;
    return true;
  }

  bool ParseString(std::string* out) {
    ++pos_;  // opening quote
    while (true) {
      if (pos_ >= text_.size()) return Fail("unterminated string");
      const unsigned char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return true;
      }
      if (c < 0x20) return Fail("control character in a string");
      if (c != '\\') {
        out->push_back(static_cast<char>(c));
        ++pos_;
        continue;
      }
      ++pos_;
      if (pos_ >= text_.size()) return Fail("unterminated string");
      const char letter = text_[pos_++];
      if (letter != 'u') {
        bool known = false;
        for (const Escape& escape : kEscapes) {
          if (escape.letter == letter) {
            out->push_back(escape.byte);
            known = true;
          }
        }
        if (!known) {
          --pos_;
          return Fail("unknown escape in a string");
        }
        continue;
      }
      uint32_t code = 0;
      if (!ParseHex4(&code)) return false;
      if (code >= 0xDC00 && code <= 0xDFFF) {
        return Fail("unpaired low surrogate in \\u escape");
      }
      if (code >= 0xD800 && code <= 0xDBFF) {
        uint32_t low = 0;
        if (!Consume("\\u") || !ParseHex4(&low) || low < 0xDC00 ||
            low > 0xDFFF) {
          return Fail("unpaired high surrogate in \\u escape");
        }
        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
      }
      AppendUtf8(code, out);
    }
  }

  bool IsDigit(size_t at) const {
    return at < text_.size() && text_[at] >= '0' && text_[at] <= '9';
  }

  // Checks the RFC 8259 number grammar, then converts with from_chars, which
  // rounds correctly (so Dump's shortest form parses back to the same bits).
  bool ParseNumber(Json* out) {
    const size_t start = pos_;
    size_t at = pos_;
    if (text_[at] == '-') ++at;
    if (!IsDigit(at)) return Fail("expected a digit");
    if (text_[at] == '0') {
      ++at;
    } else {
      while (IsDigit(at)) ++at;
    }
    if (at < text_.size() && text_[at] == '.') {
      ++at;
      if (!IsDigit(at)) {
        pos_ = at;
        return Fail("expected a digit after '.'");
      }
      while (IsDigit(at)) ++at;
    }
    if (at < text_.size() && (text_[at] == 'e' || text_[at] == 'E')) {
      ++at;
      if (at < text_.size() && (text_[at] == '+' || text_[at] == '-')) ++at;
      if (!IsDigit(at)) {
        pos_ = at;
        return Fail("expected a digit in the exponent");
      }
      while (IsDigit(at)) ++at;
    }
    double value = 0.0;
    const auto [end, error] =
        std::from_chars(text_.data() + start, text_.data() + at, value);
    if (error != std::errc() || end != text_.data() + at) {
      return Fail("number out of the range of a double");
    }
    pos_ = at;
    *out = Json(value);
    return true;
  }

  absl::string_view text_;
  size_t pos_ = 0;
  absl::Status error_;
};

}  // namespace

void AppendJsonNumber(double value, std::string* out) {
  if (!std::isfinite(value)) {
    out->append("null");
    return;
  }
  char buffer[32];
  if (value == 0.0 && std::signbit(value)) {
    out->append("-0");
  } else if (std::fabs(value) <= kMaxExactInteger &&
             value == std::trunc(value)) {
    const int n = std::snprintf(buffer, sizeof(buffer), "%lld",
                                static_cast<long long>(value));
    out->append(buffer, n);
  } else {
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out->append(buffer, result.ptr);
  }
}

Json Json::Array() {
  Json json;
  json.type_ = Type::kArray;
  return json;
}

Json Json::Object() {
  Json json;
  json.type_ = Type::kObject;
  return json;
}

Json Json::NumberArray(const std::vector<double>& values) {
  Json json = Array();
  json.elements_.assign(values.begin(), values.end());
  return json;
}

Json& Json::Set(absl::string_view key, Json value) {
  if (is_null()) type_ = Type::kObject;
  if (!is_object()) return *this;
  for (size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) {
      elements_[i] = std::move(value);
      return *this;
    }
  }
  keys_.emplace_back(key);
  elements_.push_back(std::move(value));
  return *this;
}

Json& Json::Append(Json value) {
  if (is_null()) type_ = Type::kArray;
  if (is_array()) elements_.push_back(std::move(value));
  return *this;
}

const Json* Json::Find(absl::string_view key) const {
  if (!is_object()) return nullptr;
  for (size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) return &elements_[i];
  }
  return nullptr;
}

namespace {

// The member `key` of `json` if it has type `type`, else a status naming it.
absl::StatusOr<const Json*> Member(const Json& json, absl::string_view key,
                                   Json::Type type) {
  const Json* member = json.Find(key);
  if (member == nullptr) {
    return absl::NotFoundError(absl::StrCat("missing key \"", key, "\""));
  }
  if (member->type() != type) {
    return absl::InvalidArgumentError(
        absl::StrCat("key \"", key, "\" holds ", TypeName(member->type()),
                     ", expected ", TypeName(type)));
  }
  return member;
}

}  // namespace

absl::StatusOr<double> Json::GetNumber(absl::string_view key) const {
  absl::StatusOr<const Json*> member = Member(*this, key, Type::kNumber);
  if (!member.ok()) return member.status();
  return (*member)->number();
}

absl::StatusOr<bool> Json::GetBool(absl::string_view key) const {
  absl::StatusOr<const Json*> member = Member(*this, key, Type::kBool);
  if (!member.ok()) return member.status();
  return (*member)->bool_value();
}

absl::StatusOr<std::string> Json::GetString(absl::string_view key) const {
  absl::StatusOr<const Json*> member = Member(*this, key, Type::kString);
  if (!member.ok()) return member.status();
  return (*member)->string_value();
}

absl::StatusOr<const Json*> Json::GetArray(absl::string_view key) const {
  return Member(*this, key, Type::kArray);
}

absl::StatusOr<const Json*> Json::GetObject(absl::string_view key) const {
  return Member(*this, key, Type::kObject);
}

absl::StatusOr<Json> Json::Parse(absl::string_view text) {
  return Parser(text).ParseDocument();
}

std::string Json::Dump() const {
  std::string out;
  DumpTo(&out);
  return out;
}

void Json::DumpTo(std::string* out) const {
  switch (type_) {
    case Type::kNull:
      out->append("null");
      return;
    case Type::kBool:
      out->append(bool_value() ? "true" : "false");
      return;
    case Type::kNumber:
      AppendJsonNumber(number_, out);
      return;
    case Type::kString:
      AppendEscaped(string_, out);
      return;
    case Type::kArray:
      out->push_back('[');
      for (size_t i = 0; i < elements_.size(); ++i) {
        if (i > 0) out->push_back(',');
        elements_[i].DumpTo(out);
      }
      out->push_back(']');
      return;
    case Type::kObject:
      out->push_back('{');
      for (size_t i = 0; i < elements_.size(); ++i) {
        if (i > 0) out->push_back(',');
        AppendEscaped(keys_[i], out);
        out->push_back(':');
        elements_[i].DumpTo(out);
      }
      out->push_back('}');
      return;
  }
}

bool Json::operator==(const Json& other) const {
  return type_ == other.type_ && number_ == other.number_ &&
         string_ == other.string_ && elements_ == other.elements_ &&
         keys_ == other.keys_;
}

}  // namespace ponder
