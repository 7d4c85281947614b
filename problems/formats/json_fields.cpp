#include "json_fields.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <vector>

namespace exsched::formats_detail {

std::string join(const std::string& path, std::string_view key) {
  // A key that is not a plain name (empty, or with a dot, space, quote or
  // control character) is written as ["..."] in JSON escapes, so every path
  // reads back unambiguously and stays on one line.
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!plain) return path + "[" + json_quoted(key) + "]";
  if (path.empty()) return std::string(key);
  std::string out = path;
  out += '.';
  out += key;
  return out;
}

std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string json_quoted(std::string_view s) {
  // Replacing invalid UTF-8 keeps dump() from throwing on a garbled name.
  return Json(std::string(s)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string number_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

void fail(const std::string& source, const std::string& path, const std::string& message) {
  if (path.empty()) throw InputError(source + ": " + message);
  throw InputError(source + ": " + path + ": " + message);
}

// ---------------------------------------------------------------- JsonValue

void JsonValue::fail(const std::string& message) const { formats_detail::fail(source_, path_, message); }

void JsonValue::wrong_type(const char* expected) const {
  fail(std::string("expected ") + expected + ", got " + j_.type_name());
}

double JsonValue::number() const {
  if (!j_.is_number()) wrong_type("a number");
  const double x = j_.get<double>();
  if (!std::isfinite(x)) fail("number out of range");
  return x;
}

double JsonValue::non_negative() const {
  const double x = number();
  if (x < 0) fail("must be >= 0, got " + number_text(x));
  return x;
}

long long JsonValue::integer() const {
  if (j_.is_number_integer()) return j_.get<long long>();
  const double x = number();
  // 2^62 bounds the conversion; no field of ours comes near it.
  if (std::floor(x) != x || std::fabs(x) > 4.6e18) fail("expected an integer, got " + number_text(x));
  return static_cast<long long>(x);
}

bool JsonValue::boolean() const {
  if (!j_.is_boolean()) wrong_type("true or false");
  return j_.get<bool>();
}

const std::string& JsonValue::string() const {
  if (!j_.is_string()) wrong_type("a string");
  return j_.get_ref<const std::string&>();
}

const Json::array_t& JsonValue::array() const {
  if (!j_.is_array()) wrong_type("an array");
  return j_.get_ref<const Json::array_t&>();
}

const Json::array_t& JsonValue::array_of(std::size_t n) const {
  const auto& a = array();
  if (a.size() != n)
    fail("expected an array of " + std::to_string(n) + " elements, got " + std::to_string(a.size()));
  return a;
}

JsonValue JsonValue::element(std::size_t i) const {
  return JsonValue(array().at(i), index(path_, i), source_);
}

// --------------------------------------------------------------- JsonObject

JsonObject::JsonObject(const JsonValue& v, std::initializer_list<std::string_view> allowed) : v_(v) {
  if (!v.raw().is_object()) v.wrong_type("an object");
  for (const auto& [key, value] : v.raw().items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || a == key;
    if (!known) formats_detail::fail(v.source(), join(v.path(), key), "unknown field");
  }
}

bool JsonObject::has(std::string_view key) const { return v_.raw().contains(key); }

JsonValue JsonObject::member(std::string_view key) const {
  return JsonValue(v_.raw().find(key).value(), join(v_.path(), key), v_.source());
}

JsonValue JsonObject::required(std::string_view key) const {
  if (!has(key)) formats_detail::fail(v_.source(), join(v_.path(), key), "missing required field");
  return member(key);
}

bool JsonObject::optional(std::string_view key, const Json*& out) const {
  auto it = v_.raw().find(key);
  if (it == v_.raw().end()) return false;
  out = &it.value();
  return true;
}

// ---------------------------------------------------------------- parsing

namespace {

// Where the parser is, to name a repeated key by its JSON path.
struct Frame {
  bool array = false;
  std::size_t next_index = 0;  // arrays: index of the element being read
  std::string key;             // objects: the key being read
  std::set<std::string> keys;  // objects: keys seen so far
};

std::string path_of(const std::vector<Frame>& stack, std::size_t depth) {
  std::string p;
  for (std::size_t i = 0; i < depth; ++i) {
    const Frame& f = stack[i];
    p = f.array ? index(p, f.next_index) : join(p, f.key);
  }
  return p;
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error
// at line L, column C: " prefix.
std::string syntax_message(const std::string& what) {
  const auto at = what.find("parse error at line ");
  if (at != std::string::npos) {
    const auto colon = what.find(": ", at);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const auto b = what.find("] ");
  return b == std::string::npos ? what : what.substr(b + 2);
}

// Line and column (1-based) of the last character the parser read. nlohmann's
// own line/column says "column 0" when a token ends a line (it has already
// stepped back over the newline), so they are recomputed from the byte offset.
std::string position(const std::string& text, std::size_t byte) {
  const std::size_t pos = std::min(byte == 0 ? 0 : byte - 1, text.size());
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                   text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
  const auto nl = pos == 0 ? std::string::npos : text.rfind('\n', pos - 1);
  const std::size_t col = nl == std::string::npos ? pos + 1 : pos - nl;
  return "line " + std::to_string(line) + " column " + std::to_string(col);
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

Json parse_json_text(const std::string& text, const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) fail(source, "", "empty file");
  std::vector<Frame> stack;
  std::string duplicate;  // path of the first repeated key, if any
  // The callback only records; throwing through the parser is avoided.
  auto cb = [&](int /*depth*/, Json::parse_event_t ev, Json& parsed) {
    using E = Json::parse_event_t;
    auto element_done = [&] {
      if (!stack.empty() && stack.back().array) ++stack.back().next_index;
    };
    switch (ev) {
      case E::object_start:
        stack.push_back(Frame{});
        break;
      case E::array_start:
        stack.push_back(Frame{true, 0, {}, {}});
        break;
      case E::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second && duplicate.empty()) duplicate = path_of(stack, stack.size());
        break;
      }
      case E::object_end:
      case E::array_end:
        if (!stack.empty()) stack.pop_back();
        element_done();
        break;
      case E::value:
        element_done();
        break;
    }
    return true;
  };
  Json j;
  try {
    j = Json::parse(text, cb);
  } catch (const Json::parse_error& e) {
    fail(source, "", position(text, e.byte) + ": " + one_line(syntax_message(e.what())));
  } catch (const Json::out_of_range&) {
    // A number beyond the range of a double (e.g. 1e3085): the parser names
    // no position, so the message says what it was.
    fail(source, "", "a number is out of range (beyond about 1.8e308)");
  }
  if (!duplicate.empty()) fail(source, duplicate, "duplicate key");
  return j;
}

}  // namespace exsched::formats_detail

namespace exsched {
std::string json_field_path(const std::string& path, std::string_view key) { return formats_detail::join(path, key); }
}  // namespace exsched
