#pragma once
// Basic strong types shared by the whole model.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace exsched {

/// Time and durations are minutes as `double` (or the file's own unit: OPTW and
/// TSPTW files keep theirs). Each format documents its rounding.
using Time = double;
inline constexpr Time kInfTime = std::numeric_limits<double>::infinity();

/// Index of a site (location) in Problem::sites. Strong so that it never mixes
/// with a visit index.
enum class SiteId : std::int32_t {};
/// Index of a visit in Problem::visits.
enum class VisitId : std::int32_t {};

constexpr std::size_t idx(SiteId s) { return static_cast<std::size_t>(s); }
constexpr std::size_t idx(VisitId v) { return static_cast<std::size_t>(v); }
constexpr SiteId site_id(std::size_t i) { return static_cast<SiteId>(static_cast<std::int32_t>(i)); }
constexpr VisitId visit_id(std::size_t i) { return static_cast<VisitId>(static_cast<std::int32_t>(i)); }

/// Thrown at the edges only (reading files, building or validating a Problem,
/// parsing options). `what()` is one line naming the file, line or field: the
/// constructor writes line breaks and other control characters as escapes
/// (`\n`, `\x1b`), so a name read from a file cannot break the line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(one_line(message)) {}

  /// `message` with each byte below 0x20 and 0x7f written as an escape.
  static std::string one_line(const std::string& message) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(message.size());
    for (const char c : message) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x20 && u != 0x7f) {
        out += c;
      } else if (c == '\n') {
        out += "\\n";
      } else if (c == '\r') {
        out += "\\r";
      } else if (c == '\t') {
        out += "\\t";
      } else {
        out += "\\x";
        out += kHex[u >> 4];
        out += kHex[u & 0xf];
      }
    }
    return out;
  }
};

}  // namespace exsched
