#include "exsched/solvers/options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "exsched/problem/types.hpp"

namespace exsched {

namespace {

const OptionSpec& spec_of(const std::vector<OptionSpec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return s;
  throw InputError("internal: option '" + name + "' is not declared");
}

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

const std::string& value_or_default(const OptionSpec& s, const Params& p) {
  auto it = p.find(s.name);
  return it == p.end() ? s.default_value : it->second;
}

}  // namespace

void validate_params(const std::string& backend, const std::vector<OptionSpec>& specs,
                     const Params& params) {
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
          throw InputError(where + ": " + v + " is out of range [" + std::to_string(s->min) + ", " +
                           std::to_string(s->max) + "]");
        break;
      }
      case OptionSpec::Type::real: {
        double x;
        if (!parse_double(v, x)) throw InputError(where + ": expected a number, got '" + v + "'");
        if (x < s->min || x > s->max)
          throw InputError(where + ": " + v + " is out of range [" + std::to_string(s->min) + ", " +
                           std::to_string(s->max) + "]");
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

double param_real(const std::vector<OptionSpec>& specs, const Params& p, const std::string& name) {
  double x = 0;
  const auto& s = spec_of(specs, name);
  if (!parse_double(value_or_default(s, p), x)) throw InputError("option '" + name + "': not a number");
  return x;
}
long long param_int(const std::vector<OptionSpec>& specs, const Params& p, const std::string& name) {
  long long x = 0;
  const auto& s = spec_of(specs, name);
  if (!parse_int(value_or_default(s, p), x)) throw InputError("option '" + name + "': not an integer");
  return x;
}
bool param_bool(const std::vector<OptionSpec>& specs, const Params& p, const std::string& name) {
  bool b = false;
  const auto& s = spec_of(specs, name);
  if (!parse_bool(value_or_default(s, p), b)) throw InputError("option '" + name + "': not a boolean");
  return b;
}
std::string param_text(const std::vector<OptionSpec>& specs, const Params& p, const std::string& name) {
  return value_or_default(spec_of(specs, name), p);
}

}  // namespace exsched
