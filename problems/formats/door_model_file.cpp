// The door-model text file (docs/formats.md), read line by line.
#include "exsched/problem/office/door_model_file.hpp"

#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "json_fields.hpp"
#include "text_lines.hpp"

namespace exsched::office {

namespace {

constexpr const char* kMagic = "exsched-door-model";

std::string number_text(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::vector<CurvePoint> read_points(const formats_detail::TextReader& r, const formats_detail::TextLine& l,
                                    std::size_t first, Time length) {
  const std::size_t n = l.tokens.size() - first;
  if (n == 0 || n % 2 != 0) r.fail(l.number, "expected pairs 'minute probability' (got " + std::to_string(n) + " numbers)");
  std::vector<CurvePoint> pts;
  for (std::size_t i = first; i < l.tokens.size(); i += 2) {
    const double t = r.number(l, i, "minute");
    const double p = r.number(l, i + 1, "probability");
    if (t < 0.0 || t > length)
      r.fail(l.number, "minute (token " + std::to_string(i + 1) + "): " + l.tokens[i] + " outside the interval [0, " +
                           number_text(length) + "]");
    if (p < 0.0 || p > 1.0)
      r.fail(l.number, "probability (token " + std::to_string(i + 2) + "): " + l.tokens[i + 1] + " outside [0, 1]");
    if (!pts.empty() && !(t > pts.back().t))
      r.fail(l.number, "minute (token " + std::to_string(i + 1) + "): " + l.tokens[i] + " does not increase");
    pts.push_back({t, p});
  }
  return pts;
}

}  // namespace

Truth parse_door_model(std::istream& in, const std::string& source, const Building& b, Time length) {
  formats_detail::TextReader r(in, source);
  std::map<std::string, std::size_t> by_name;
  for (std::size_t d = 0; d < b.doors().size(); ++d) by_name.emplace(b.door(door_id(d)).name, d);
  std::vector<std::optional<std::vector<CurvePoint>>> curves(b.doors().size());
  std::vector<int> defined_at(b.doors().size(), 0);
  std::optional<std::vector<CurvePoint>> fallback;
  int default_line = 0;
  bool header = false;
  int last = 0;
  while (const formats_detail::TextLine* l = r.next()) {
    last = l->number;
    const std::string& key = l->tokens[0];
    if (key[0] == '#') continue;
    if (!header) {
      if (key != kMagic || l->tokens.size() != 2 || l->tokens[1] != "1")
        r.fail(l->number, std::string("expected the header '") + kMagic + " 1'");
      header = true;
      continue;
    }
    if (key == "default") {
      if (fallback) r.fail(l->number, "a second 'default' line (the first is line " + std::to_string(default_line) + ")");
      fallback = read_points(r, *l, 1, length);
      default_line = l->number;
    } else if (key == "door") {
      if (l->tokens.size() < 2) r.fail(l->number, "'door' needs a door name");
      const auto it = by_name.find(l->tokens[1]);
      if (it == by_name.end()) r.fail(l->number, "unknown door " + formats_detail::json_quoted(l->tokens[1]));
      if (curves[it->second])
        r.fail(l->number, "door " + l->tokens[1] + " given twice (first on line " +
                              std::to_string(defined_at[it->second]) + ")");
      curves[it->second] = read_points(r, *l, 2, length);
      defined_at[it->second] = l->number;
    } else {
      r.fail(l->number, "unknown line kind " + formats_detail::json_quoted(key) + " (known: door, default, # comment)");
    }
  }
  if (!header) r.fail(r.line_count(), std::string("empty file: expected the header '") + kMagic + " 1'");
  std::vector<std::vector<CurvePoint>> out(curves.size());
  for (std::size_t d = 0; d < curves.size(); ++d) {
    if (curves[d]) out[d] = std::move(*curves[d]);
    else if (fallback) out[d] = *fallback;
    else r.fail(last, "door " + b.door(door_id(d)).name + " has no curve and there is no 'default' line");
  }
  return Truth::piecewise(std::move(out));
}

Truth read_door_model(const std::string& path, const Building& b, Time length) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the door-model file");
  return parse_door_model(in, path, b, length);
}

}  // namespace exsched::office
