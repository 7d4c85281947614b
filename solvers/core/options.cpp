#include "exsched/solvers/options.hpp"

#include <charconv>
#include <cmath>

namespace exsched {

namespace option_detail {

bool parse_bool(const std::string& v, bool& out) {
  if (v == "true" || v == "1" || v == "yes" || v == "on") return out = true, true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return out = false, true;
  return false;
}

bool parse_double(const std::string& v, double& out) {
  if (v.empty()) return false;
  std::size_t pos = 0;
  try {
    out = std::stod(v, &pos);
  } catch (...) {
    return false;
  }
  return pos == v.size() && std::isfinite(out);
}

bool parse_int(const std::string& v, long long& out) {
  const char* b = v.data();
  const char* e = v.data() + v.size();
  auto r = std::from_chars(b, e, out);
  return !v.empty() && r.ec == std::errc() && r.ptr == e;
}

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest form that reads back exactly
  return std::string(buf, r.ptr);
}

}  // namespace option_detail

namespace {

// "[1, 10]" with the bounds as a person writes them ("inf" for an open end).
std::string bound_text(double x) {
  if (x >= 1e299) return "inf";
  if (x <= -1e299) return "-inf";
  return option_detail::format_number(x);
}

std::string range_text(const OptionSpec& s) {
  std::string out = "[";
  out += bound_text(s.min);
  out += ", ";
  out += bound_text(s.max);
  out += "]";
  return out;
}

}  // namespace

void validate_params(const std::string& backend, const std::vector<OptionSpec>& specs,
                     const Params& params) {
  using namespace option_detail;
  for (const auto& [k, v] : params) {
    const OptionSpec* s = nullptr;
    for (const auto& c : specs)
      if (c.name == k) s = &c;
    if (!s) {
      std::string known;
      for (const auto& c : specs) known += (known.empty() ? "" : ", ") + c.name;
      throw InputError("backend '" + backend + "': unknown option '" + k + "' (known: " +
                       (known.empty() ? "none" : known) + ")");
    }
    const std::string where = "backend '" + backend + "': option '" + k + "'";
    switch (s->type) {
      case OptionSpec::Type::boolean: {
        bool b;
        if (!parse_bool(v, b)) throw InputError(where + ": expected true or false, got '" + v + "'");
        break;
      }
      case OptionSpec::Type::integer: {
        long long x;
        if (!parse_int(v, x)) throw InputError(where + ": expected an integer, got '" + v + "'");
        if (static_cast<double>(x) < s->min || static_cast<double>(x) > s->max)
          throw InputError(where + ": " + v + " is out of range " + range_text(*s));
        break;
      }
      case OptionSpec::Type::real: {
        double x;
        if (!parse_double(v, x)) throw InputError(where + ": expected a number, got '" + v + "'");
        if (x < s->min || x > s->max) throw InputError(where + ": " + v + " is out of range " + range_text(*s));
        break;
      }
      case OptionSpec::Type::text:
        if (!s->choices.empty() && std::find(s->choices.begin(), s->choices.end(), v) == s->choices.end()) {
          std::string known;
          for (const auto& c : s->choices) known += (known.empty() ? "" : ", ") + c;
          throw InputError(where + ": unknown value '" + v + "' (known: " + known + ")");
        }
        break;
    }
  }
}

Params parse_params(const std::vector<std::string>& items) {
  Params p;
  for (const std::string& kv : items) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--opt: expected KEY=VALUE, got '" + kv + "'");
    const std::string k = kv.substr(0, eq);
    if (p.count(k)) throw InputError("--opt: option '" + k + "' given twice");
    p[k] = kv.substr(eq + 1);
  }
  return p;
}

}  // namespace exsched
