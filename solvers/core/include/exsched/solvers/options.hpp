#pragma once
// Backend options. A backend keeps its options in one plain struct (each
// field's initial value is its default) and binds every field to a key in one
// OptionTable. The table is the single source of truth: it validates user
// input (`--opt KEY=VALUE`, a suite's "options"), fills the struct, and
// drives `exsched backends --options` and the docs. Keys are kebab-case.
#include <algorithm>
#include <concepts>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "exsched/problem/types.hpp"

namespace exsched {

using Params = std::map<std::string, std::string>;

struct OptionSpec {
  enum class Type { boolean, integer, real, text };
  std::string name;
  Type type = Type::real;
  std::string default_value;
  std::string description;
  double min = -1e300;  // numeric types only
  double max = 1e300;
  std::vector<std::string> choices{};  // text only: the accepted values (empty: any text)
};

/// Throws InputError ("backend 'x': unknown option 'y' (known: a, b)" or a bad
/// value naming the option) unless every key of `params` is in `specs` and its
/// value parses within range (or, for a text option with choices, is one of
/// them: "backend 'x': option 'y': unknown value 'v' (known: a, b)").
void validate_params(const std::string& backend, const std::vector<OptionSpec>& specs,
                     const Params& params);

/// `KEY=VALUE` items (the command line's repeated `--opt`) as Params. Throws
/// InputError ("--opt: expected KEY=VALUE, got 'x'", "--opt: option 'k' given
/// twice") naming the item.
Params parse_params(const std::vector<std::string>& items);

namespace option_detail {
// Parsers shared by validate_params and the tables' setters (false: not of the type).
bool parse_bool(const std::string& v, bool& out);
bool parse_double(const std::string& v, double& out);
bool parse_int(const std::string& v, long long& out);
std::string format_number(double v);
}  // namespace option_detail

/// The options of one backend: a key, a description and a range per field of `P`.
/// Build it once (a function-local static or a member built in the constructor):
///
///   struct MyOptions { int rounds = 40; bool cuts = true; };
///   OptionTable<MyOptions> t;
///   t.number("rounds", &MyOptions::rounds, 0, 10000, "separation rounds")
///    .flag("cuts", &MyOptions::cuts, "separate cuts");
///
/// The default shown and used is the field's value in `P{}`: it exists once.
template <class P>
class OptionTable {
 public:
  /// A boolean option (true/false, 1/0, yes/no, on/off).
  OptionTable& flag(std::string key, bool P::*field, std::string description) {
    add({std::move(key), OptionSpec::Type::boolean, P{}.*field ? "true" : "false", std::move(description)},
        [field](P& p, const std::string& v) { option_detail::parse_bool(v, p.*field); });
    return *this;
  }

  /// A numeric option within [min, max]; integer fields take integers only.
  template <class T>
    requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
  OptionTable& number(std::string key, T P::*field, double min, double max, std::string description) {
    constexpr bool integral = std::is_integral_v<T>;
    add({std::move(key), integral ? OptionSpec::Type::integer : OptionSpec::Type::real,
         integral ? std::to_string(static_cast<long long>(P{}.*field))
                  : option_detail::format_number(static_cast<double>(P{}.*field)),
         std::move(description), min, max},
        [field](P& p, const std::string& v) {
          if constexpr (integral) {
            long long x = 0;
            option_detail::parse_int(v, x);
            p.*field = static_cast<T>(x);
          } else {
            double x = 0;
            option_detail::parse_double(v, x);
            p.*field = static_cast<T>(x);
          }
        });
    return *this;
  }

  /// A text option; with `choices`, only those values are accepted.
  OptionTable& text(std::string key, std::string P::*field, std::vector<std::string> choices,
                    std::string description) {
    OptionSpec s{std::move(key), OptionSpec::Type::text, P{}.*field, std::move(description)};
    s.choices = std::move(choices);
    add(std::move(s), [field](P& p, const std::string& v) { p.*field = v; });
    return *this;
  }

  /// An enumerated option: each accepted value names one enumerator.
  template <class E>
    requires std::is_enum_v<E>
  OptionTable& choice(std::string key, E P::*field, std::vector<std::pair<std::string, E>> values,
                      std::string description) {
    OptionSpec s{std::move(key), OptionSpec::Type::text, "", std::move(description)};
    for (const auto& [name, e] : values) {
      s.choices.push_back(name);
      if (e == P{}.*field) s.default_value = name;
    }
    add(std::move(s), [field, values](P& p, const std::string& v) {
      for (const auto& [name, e] : values)
        if (name == v) p.*field = e;
    });
    return *this;
  }

  /// Every option of `sub`, bound to the member `part` of P (tables shared by several backends).
  template <class Q>
  OptionTable& include(const OptionTable<Q>& sub, Q P::*part) {
    for (std::size_t i = 0; i < sub.specs().size(); ++i)
      add(sub.specs()[i], [part, set = sub.setter(i)](P& p, const std::string& v) { set(p.*part, v); });
    return *this;
  }

  const std::vector<OptionSpec>& specs() const { return specs_; }

  /// P{} with every key of `params` applied. Throws InputError (see
  /// validate_params) for an unknown key or a bad value.
  P parse(const std::string& backend, const Params& params) const {
    validate_params(backend, specs_, params);
    return values(params);
  }
  /// As parse, for params already validated against specs().
  P values(const Params& params) const {
    P p{};
    for (const auto& [k, v] : params)
      for (std::size_t i = 0; i < specs_.size(); ++i)
        if (specs_[i].name == k) setters_[i](p, v);
    return p;
  }
  /// Option `i`'s setter (used by include()).
  const std::function<void(P&, const std::string&)>& setter(std::size_t i) const { return setters_[i]; }

 private:
  void add(OptionSpec s, std::function<void(P&, const std::string&)> setter) {
    for (const OptionSpec& o : specs_)
      if (o.name == s.name) throw InputError("internal: option '" + s.name + "' declared twice");
    specs_.push_back(std::move(s));
    setters_.push_back(std::move(setter));
  }

  std::vector<OptionSpec> specs_;
  std::vector<std::function<void(P&, const std::string&)>> setters_;
};

}  // namespace exsched
