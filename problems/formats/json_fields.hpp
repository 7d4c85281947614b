#pragma once
// Internal to problems/formats: strict access to one JSON object of an input
// file. Every error is an InputError "source: path: message" naming the JSON
// path (e.g. "fig.json: visits[2].rewrd: unknown field"), so the readers never
// format messages by hand and never accept a field they do not know.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "exsched/problem/types.hpp"

namespace exsched::formats_detail {

using Json = nlohmann::json;

/// "a" + "b" -> "a.b"; "" + "b" -> "b"; "a" + "b c" -> "a[\"b c\"]".
std::string join(const std::string& path, std::string_view key);
/// "visits" + 2 -> "visits[2]".
std::string index(const std::string& path, std::size_t i);
/// A user string json_quoted and escaped as JSON, so a message stays one line.
std::string json_quoted(std::string_view s);
/// Shortest decimal text that reads back as the same double (for messages).
std::string number_text(double x);

/// Throws InputError "source: path: message" ("source: message" at the root).
[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& message);

/// Checks a value's type and converts it; `path` names it in errors.
class JsonValue {
 public:
  JsonValue(const Json& j, std::string path, const std::string& source)
      : j_(j), path_(std::move(path)), source_(source) {}
  const Json& raw() const { return j_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }
  bool is_null() const { return j_.is_null(); }

  double number() const;        // any finite JSON number
  double non_negative() const;  // finite and >= 0
  long long integer() const;    // a number with an integral value
  bool boolean() const;
  const std::string& string() const;  // any JSON string
  const Json::array_t& array() const;
  /// An array of exactly `n` elements.
  const Json::array_t& array_of(std::size_t n) const;
  JsonValue element(std::size_t i) const;  // of an array

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void wrong_type(const char* expected) const;

 private:
  const Json& j_;
  std::string path_;
  const std::string& source_;
};

/// One JSON object whose keys must all be in `allowed`; rejects any other key
/// at construction (so a misspelt required field reads "unknown field", not
/// "missing").
class JsonObject {
 public:
  JsonObject(const JsonValue& v, std::initializer_list<std::string_view> allowed);
  bool has(std::string_view key) const;
  /// The member, or throws "path.key: missing required field".
  JsonValue required(std::string_view key) const;
  /// True and sets `out` when present (null counts as present).
  bool optional(std::string_view key, const Json*& out) const;
  JsonValue member(std::string_view key) const;  // present (checked by has())
  const std::string& path() const { return v_.path(); }
  const std::string& source() const { return v_.source(); }
  [[noreturn]] void fail(const std::string& message) const { v_.fail(message); }

 private:
  JsonValue v_;
};

/// Parses JSON text; syntax errors become "source: line L column C: ...", and a
/// key repeated inside one object is rejected ("source: path.key: duplicate key")
/// because nlohmann would otherwise keep the last one silently.
Json parse_json_text(const std::string& text, const std::string& source);

}  // namespace exsched::formats_detail
