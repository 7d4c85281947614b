#pragma once
// What the report's views share (views.cpp, views_latency.cpp): the records
// grouped into families, instances and backend labels, and small number
// helpers. Private to the runner.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "exsched/problem/types.hpp"
#include "exsched/runner/views.hpp"

namespace exsched::runner::views_detail {

using ojson = nlohmann::ordered_json;


inline std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Integers without decimals, others with up to 6 significant digits.
inline std::string num(double v) {
  if (!std::isfinite(v)) return "-";
  if (v == std::round(v) && std::fabs(v) < 1e12) return fmt("%.0f", v);
  return fmt("%.6g", v);
}

inline const ojson& field(const ojson& r, const char* name) {
  static const ojson null_value = nullptr;
  const auto it = r.find(name);
  return it == r.end() ? null_value : *it;
}

/// The group a record is reported in: its family, with " m=M" for a team of
/// M > 1 robots (one-robot records keep their family: their reports do not change).
inline std::string family_of(const ojson& r) {
  const std::string f = r.value("family", "?");
  const ojson& m = field(r, "robots");
  if (m.is_number_unsigned() && m.get<std::size_t>() > 1) return f + " m=" + std::to_string(m.get<std::size_t>());
  return f;
}

/// The family name a record carries (family_of() without the team suffix).
inline std::string base_family(const std::string& group) {
  const auto at = group.rfind(" m=");
  return at == std::string::npos ? group : group.substr(0, at);
}

inline std::optional<double> number(const ojson& j) {
  if (j.is_number()) return j.get<double>();
  return std::nullopt;
}

struct Run {
  std::size_t index = 0;
  std::uint64_t seed = 1;
  std::size_t repeat = 1;
  std::string status;
  bool valid = false;
  double value = 0.0;  // first objective; 0 without a valid schedule
  double time = 0.0;   // solve time (the runner's wall time when the child wrote none)
  std::optional<double> ttb, bound, gap;
  std::vector<std::pair<double, double>> trajectory;
};

struct Known {
  bool present = false;
  double value = 0.0;
  bool proven = false;
};

struct Family {
  std::string name;
  bool maximize = true;
  std::vector<std::string> labels, instances;                     // suite order
  std::map<std::string, Known> known;                              // per instance
  std::map<std::pair<std::string, std::string>, std::vector<Run>> cells;  // (instance, label), by seed and repeat
  const std::vector<Run>* cell(const std::string& inst, const std::string& label) const {
    const auto it = cells.find({inst, label});
    return it == cells.end() || it->second.empty() ? nullptr : &it->second;
  }
};

inline Run to_run(const ojson& r) {
  Run x;
  x.index = r.contains("index") && r["index"].is_number_unsigned() ? r["index"].get<std::size_t>() : 0;
  x.seed = r.contains("seed") && r["seed"].is_number_unsigned() ? r["seed"].get<std::uint64_t>() : 1;
  x.repeat = r.contains("repeat") && r["repeat"].is_number_unsigned() ? r["repeat"].get<std::size_t>() : 1;
  x.status = r.value("status", "");
  x.valid = field(r, "check").is_object() && field(r, "check").value("valid", false);
  const ojson& obj = field(r, "objective");
  if (x.valid && obj.is_object() && !obj.empty() && obj.begin()->is_number()) x.value = obj.begin()->get<double>();
  x.time = number(field(r, "solve_time_s")).value_or(number(field(r, "wall_time_s")).value_or(0.0));
  if (field(r, "stats").is_object()) x.ttb = number(field(field(r, "stats"), "time_to_best_s"));
  x.bound = number(field(r, "bound"));
  x.gap = number(field(r, "gap"));
  for (const auto& p : field(r, "trajectory"))
    if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
      x.trajectory.emplace_back(p[0].get<double>(), p[1].get<double>());
  return x;
}

inline std::vector<Family> group(const std::vector<ojson>& records) {
  std::vector<Family> fams;
  std::map<std::string, std::size_t> at;
  std::map<std::string, std::map<std::string, std::size_t>> first_label, first_inst;
  std::map<std::string, std::size_t> first_fam;
  for (const auto& r : records) {
    const std::string f = family_of(r), l = r.value("label", r.value("backend", "?")),
                      i = r.value("instance", "?");
    if (!at.count(f)) {
      at[f] = fams.size();
      fams.push_back({});
      fams.back().name = f;
    }
    Family& F = fams[at[f]];
    const Run run = to_run(r);
    auto lower = [&](std::map<std::string, std::size_t>& m, const std::string& k) {
      if (!m.count(k)) m[k] = run.index;
      else m[k] = std::min(m[k], run.index);
    };
    if (!first_label[f].count(l)) F.labels.push_back(l);
    if (!first_inst[f].count(i)) F.instances.push_back(i);
    lower(first_label[f], l);
    lower(first_inst[f], i);
    lower(first_fam, f);
    if (field(r, "senses").is_array() && !r["senses"].empty() && r["senses"][0].is_string())
      F.maximize = r["senses"][0] != "min";
    Known& k = F.known[i];
    if (auto v = number(field(r, "known"))) k = {true, *v, field(r, "known_proven").is_boolean() && r["known_proven"].get<bool>()};
    F.cells[{i, l}].push_back(run);
  }
  std::stable_sort(fams.begin(), fams.end(),
                   [&](const Family& a, const Family& b) { return first_fam[a.name] < first_fam[b.name]; });
  for (auto& F : fams) {
    std::stable_sort(F.labels.begin(), F.labels.end(), [&](const std::string& a, const std::string& b) {
      return first_label[F.name][a] < first_label[F.name][b];
    });
    std::stable_sort(F.instances.begin(), F.instances.end(), [&](const std::string& a, const std::string& b) {
      return first_inst[F.name][a] < first_inst[F.name][b];
    });
    for (auto& [key, runs] : F.cells)
      std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) {
        return std::tie(a.seed, a.repeat, a.index) < std::tie(b.seed, b.repeat, b.index);
      });
  }
  return fams;
}

// The instance id without the family's prefix ("optw/solomon/c101" in family
// "optw" -> "solomon/c101").
inline std::string short_name(const Family& F, const std::string& id) {
  const std::string pre = base_family(F.name) + "/";
  return id.rfind(pre, 0) == 0 && id.size() > pre.size() ? id.substr(pre.size()) : id;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

inline double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

inline double max_of(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}

inline double min_of(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::min_element(v.begin(), v.end());
}

// Latency of one cell: the median or the minimum over its runs (repeats, seeds).
inline double latency(const std::vector<Run>& runs, const std::string& how) {
  std::vector<double> t;
  for (const auto& r : runs) t.push_back(r.time);
  return how == "min" ? min_of(t) : median(t);
}

inline bool better(double a, double b, bool maximize) { return maximize ? a > b + 1e-6 : a < b - 1e-6; }
inline bool at_least(double a, double b, bool maximize) { return maximize ? a >= b - 1e-6 : a <= b + 1e-6; }

inline std::string known_text(const Known& k) { return k.present ? num(k.value) + (k.proven ? "*" : "") : "-"; }

inline std::string ms(double s) { return std::isfinite(s) ? fmt("%.3f", 1e3 * s) : "-"; }
inline std::string secs(double s) { return std::isfinite(s) ? fmt("%.3f", s) : "-"; }
inline std::string pct(double x) { return std::isfinite(x) ? fmt("%.2f", 100.0 * x) : "-"; }


// The latency, quality and anytime views (views_latency.cpp).
std::vector<Table> speedup_tables(const Family& F, const ViewOptions& o);
Table gaps_table(const Family& F, const ViewOptions& o);
Table anytime_table(const Family& F);

/// The `limits` view (views_limits.cpp): over every record, whatever its family.
Table limits_table(const std::vector<ojson>& records);

}  // namespace exsched::runner::views_detail
