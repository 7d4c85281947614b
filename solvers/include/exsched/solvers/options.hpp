#pragma once
// Backend options: each backend declares a table of OptionSpec; the same table
// validates user input, drives `exsched backends --options` and the docs.
#include <map>
#include <string>
#include <utility>
#include <vector>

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

  /// A text option whose value must be one of `choices` (checked by validate_params).
  static OptionSpec one_of(std::string name, std::string default_value, std::string description,
                           std::vector<std::string> choices) {
    OptionSpec s{std::move(name), Type::text, std::move(default_value), std::move(description)};
    s.choices = std::move(choices);
    return s;
  }
};

/// Throws InputError ("backend 'x': unknown option 'y' (known: a, b)" or a bad
/// value naming the option) unless every key of `params` is in `specs` and its
/// value parses within range (or, for a text option with choices, is one of
/// them: "backend 'x': option 'y': unknown value 'v' (known: a, b)").
void validate_params(const std::string& backend, const std::vector<OptionSpec>& specs,
                     const Params& params);

/// Typed lookups that fall back to the spec's default. Call after validate_params.
double param_real(const std::vector<OptionSpec>& specs, const Params& p, const std::string& name);
long long param_int(const std::vector<OptionSpec>& specs, const Params& p, const std::string& name);
bool param_bool(const std::vector<OptionSpec>& specs, const Params& p, const std::string& name);
std::string param_text(const std::vector<OptionSpec>& specs, const Params& p,
                       const std::string& name);

}  // namespace exsched
