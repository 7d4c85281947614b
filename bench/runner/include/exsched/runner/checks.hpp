#pragma once
// CLI11 validators whose messages say what is allowed in a few words
// ("must be a positive number, got -1"), for every command of the CLI.
// CLI11's own PositiveNumber / NonNegativeNumber print their range with the
// largest double written out.
#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace exsched::cli_checks {

inline CLI::Validator number_check(bool allow_zero) {
  return CLI::Validator(
      [allow_zero](std::string& s) -> std::string {
        std::size_t pos = 0;
        double x = 0.0;
        try {
          x = std::stod(s, &pos);
        } catch (...) {
          pos = 0;
        }
        const bool ok = pos == s.size() && std::isfinite(x) && (allow_zero ? x >= 0.0 : x > 0.0);
        if (ok) return {};
        return std::string(allow_zero ? "must be a number >= 0" : "must be a number > 0") + ", got '" + s + "'";
      },
      allow_zero ? "NUMBER >= 0" : "NUMBER > 0");
}

/// A finite number > 0.
inline const CLI::Validator& positive() {
  static const CLI::Validator v = number_check(false);
  return v;
}
/// A finite number >= 0.
inline const CLI::Validator& non_negative() {
  static const CLI::Validator v = number_check(true);
  return v;
}

}  // namespace exsched::cli_checks
