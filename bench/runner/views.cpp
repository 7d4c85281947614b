// The report's views other than the per-family summary (docs/bench.md,
// "Views"): per instance, OPTW tables against known values, latency and
// speed-up per instance, quality against a reference, anytime curves. All of
// them are computed from the records alone.
#include "exsched/runner/views.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "exsched/problem/types.hpp"

namespace exsched::runner {

using ojson = nlohmann::ordered_json;

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Integers without decimals, others with up to 6 significant digits.
std::string num(double v) {
  if (!std::isfinite(v)) return "-";
  if (v == std::round(v) && std::fabs(v) < 1e12) return fmt("%.0f", v);
  return fmt("%.6g", v);
}

const ojson& field(const ojson& r, const char* name) {
  static const ojson null_value = nullptr;
  const auto it = r.find(name);
  return it == r.end() ? null_value : *it;
}

std::optional<double> number(const ojson& j) {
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

Run to_run(const ojson& r) {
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

std::vector<Family> group(const std::vector<ojson>& records) {
  std::vector<Family> fams;
  std::map<std::string, std::size_t> at;
  std::map<std::string, std::map<std::string, std::size_t>> first_label, first_inst;
  std::map<std::string, std::size_t> first_fam;
  for (const auto& r : records) {
    const std::string f = r.value("family", "?"), l = r.value("label", r.value("backend", "?")),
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
std::string short_name(const Family& F, const std::string& id) {
  const std::string pre = F.name + "/";
  return id.rfind(pre, 0) == 0 && id.size() > pre.size() ? id.substr(pre.size()) : id;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double max_of(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}

double min_of(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::min_element(v.begin(), v.end());
}

// Latency of one cell: the median or the minimum over its runs (repeats, seeds).
double latency(const std::vector<Run>& runs, const std::string& how) {
  std::vector<double> t;
  for (const auto& r : runs) t.push_back(r.time);
  return how == "min" ? min_of(t) : median(t);
}

bool better(double a, double b, bool maximize) { return maximize ? a > b + 1e-6 : a < b - 1e-6; }
bool at_least(double a, double b, bool maximize) { return maximize ? a >= b - 1e-6 : a <= b + 1e-6; }

std::string known_text(const Known& k) { return k.present ? num(k.value) + (k.proven ? "*" : "") : "-"; }

std::string ms(double s) { return std::isfinite(s) ? fmt("%.3f", 1e3 * s) : "-"; }
std::string secs(double s) { return std::isfinite(s) ? fmt("%.3f", s) : "-"; }
std::string pct(double x) { return std::isfinite(x) ? fmt("%.2f", 100.0 * x) : "-"; }

// ---- per-instance and optw ----

std::vector<std::string> value_cell(const std::vector<Run>* runs, bool maximize) {
  if (!runs) return {"-", "-", "-", "-"};
  std::vector<double> vals, gaps, ttb, time;
  std::size_t optimal = 0, invalid = 0;
  for (const auto& r : *runs) {
    time.push_back(r.time);
    if (r.ttb) ttb.push_back(*r.ttb);
    optimal += r.status == "optimal";
    if (!r.valid) {
      ++invalid;
      continue;
    }
    vals.push_back(r.value);
    if (r.gap) gaps.push_back(*r.gap);
  }
  std::string v;
  if (vals.empty()) {
    v = "- (" + runs->front().status + ")";
  } else if (runs->size() == 1) {
    const Run& r = runs->front();
    v = num(r.value);
    if (r.status == "optimal") {
      v = "**" + v + "** opt";
    } else {
      v += " (" + r.status;
      if (r.bound && r.value != 0)
        v += ", bound gap " + fmt("%.1f", 100.0 * (maximize ? *r.bound - r.value : r.value - *r.bound) / std::fabs(r.value)) + "%";
      v += ")";
    }
  } else {
    v = fmt("%.1f", mean(vals)) + " (" + num(min_of(vals)) + ".." + num(max_of(vals)) + ")";
    if (optimal == runs->size()) v += " opt";
    else if (optimal) v += " opt " + std::to_string(optimal) + "/" + std::to_string(runs->size());
  }
  if (invalid) v += " [" + std::to_string(invalid) + " without a valid schedule]";
  return {v, gaps.empty() ? "-" : pct(mean(gaps)), ttb.empty() ? "-" : secs(mean(ttb)), secs(mean(time))};
}

Table per_instance_table(const Family& F) {
  Table t;
  t.title = F.name + ": per instance";
  t.head = {"instance", "known"};
  for (const auto& l : F.labels)
    for (const char* c : {" value", " gap %", " ttb s", " time s"}) t.head.push_back(l + c);
  for (const auto& i : F.instances) {
    std::vector<std::string> row{short_name(F, i), known_text(F.known.at(i))};
    for (const auto& l : F.labels)
      for (auto& c : value_cell(F.cell(i, l), F.maximize)) row.push_back(std::move(c));
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back("value: the checker's first objective (one run: **bold** and opt when proven optimal, else the "
                    "status and the gap to the backend's bound; several runs: mean (min..max) over seeds); known: * = "
                    "proven optimal; gap % = 100 (known - value) / |known| (maximising), mean over runs, negative "
                    "when better than known; ttb = the backend's time to its best schedule; time = solve time, mean "
                    "over runs.");
  return t;
}

Table optw_summary(const Family& F) {
  Table t;
  t.title = F.name + ": summary";
  t.head = {"backend", "runs", "checker-valid", "proven optimal", "proven = known", "bound beyond a proven known",
            "files at known (all runs)", "files at known (best run)", "mean gap %", "worst gap %",
            "mean ttb s", "max ttb s", "mean time s", "max time s"};
  for (const auto& l : F.labels) {
    std::size_t runs = 0, valid = 0, proven = 0, proven_eq = 0, bound_bad = 0, all = 0, best = 0, with_known = 0;
    std::vector<double> gaps, ttb, time;
    for (const auto& i : F.instances) {
      const auto* c = F.cell(i, l);
      if (!c) continue;
      const Known& k = F.known.at(i);
      bool every = true, any = false;
      for (const auto& r : *c) {
        ++runs;
        valid += r.valid;
        time.push_back(r.time);
        if (r.ttb) ttb.push_back(*r.ttb);
        if (r.valid && r.gap) gaps.push_back(*r.gap);
        const bool hit = k.present && r.valid && at_least(r.value, k.value, F.maximize);
        every = every && hit;
        any = any || hit;
        if (r.status == "optimal") {
          ++proven;
          proven_eq += !k.present || !k.proven || std::fabs(r.value - k.value) < 1e-6;
        }
        // A proven bound that cuts off a proven optimum is a wrong bound.
        if (r.bound && k.present && k.proven && better(k.value, *r.bound, F.maximize)) ++bound_bad;
      }
      if (k.present) {
        ++with_known;
        all += every;
        best += any;
      }
    }
    auto ratio = [](std::size_t a, std::size_t b) { return std::to_string(a) + "/" + std::to_string(b); };
    t.rows.push_back({l, std::to_string(runs), ratio(valid, runs), std::to_string(proven), ratio(proven_eq, proven),
                      std::to_string(bound_bad), ratio(all, with_known), ratio(best, with_known),
                      gaps.empty() ? "-" : pct(mean(gaps)), gaps.empty() ? "-" : pct(max_of(gaps)),
                      ttb.empty() ? "-" : secs(mean(ttb)), ttb.empty() ? "-" : secs(max_of(ttb)), secs(mean(time)),
                      secs(max_of(time))});
  }
  t.notes.push_back("proven = known: proven-optimal runs whose value equals the known value (when that is proven) "
                    "/ proven-optimal runs; bound beyond a proven known: runs whose bound is worse than a proven "
                    "optimum (a wrong bound; must be 0); files at known: files with a known value whose every run / "
                    "best run reached it; gap % over the runs with a valid schedule (never clipped: negative when "
                    "better than known).");
  return t;
}

// ---- speed-up (latency per instance) ----

std::vector<Table> speedup_tables(const Family& F, const ViewOptions& o) {
  Table lat;
  lat.title = F.name + ": latency per instance";
  lat.head = {"backend", "instances", "optimal", "checker-valid", "median latency ms", "mean latency ms",
              "max latency ms"};
  for (const auto& l : F.labels) {
    std::vector<double> t;
    std::size_t n = 0, opt = 0, valid = 0;
    for (const auto& i : F.instances)
      if (const auto* c = F.cell(i, l)) {
        ++n;
        opt += c->front().status == "optimal";
        valid += c->front().valid;
        t.push_back(latency(*c, o.latency));
      }
    const std::string N = std::to_string(n);
    lat.rows.push_back({l, N, std::to_string(opt) + "/" + N, std::to_string(valid) + "/" + N,
                        ms(median(t)), ms(mean(t)), ms(max_of(t))});
  }
  lat.notes.push_back("Per instance, the latency of a backend is the " + o.latency +
                      " of its runs' solve times (repeats and seeds); the columns are the median, mean and maximum "
                      "of those over the instances. optimal and checker-valid: of the first run (seed, repeat 1).");

  std::vector<Table> out{lat};
  if (!o.baseline.empty()) {
    Table sp;
    sp.title = F.name + ": speed-up over " + o.baseline;
    sp.head = {"backend", "over", "instances", "median speed-up", "minimum speed-up", "maximum speed-up"};
    for (const auto& l : F.labels) {
      if (l == o.baseline) continue;
      std::vector<double> ratio;
      for (const auto& i : F.instances) {
        const auto *a = F.cell(i, l), *b = F.cell(i, o.baseline);
        if (a && b) ratio.push_back(latency(*b, o.latency) / std::max(latency(*a, o.latency), 1e-9));
      }
      sp.rows.push_back({l, o.baseline, std::to_string(ratio.size()),
                         ratio.empty() ? "-" : fmt("%.2fx", median(ratio)),
                         ratio.empty() ? "-" : fmt("%.2fx", min_of(ratio)),
                         ratio.empty() ? "-" : fmt("%.2fx", max_of(ratio))});
    }
    sp.notes.push_back("Speed-up on an instance = " + o.baseline + "'s latency / the backend's latency (> 1: faster "
                       "than " + o.baseline + ").");
    out.push_back(sp);
  }
  // Agreement of the first runs, against the first label.
  if (F.labels.size() > 1) {
    const std::string& first = F.labels.front();
    std::size_t all_opt = 0, mismatch = 0;
    std::map<std::string, std::pair<std::size_t, std::size_t>> bw;  // label -> (better, worse) than first
    for (const auto& i : F.instances) {
      bool every = true;
      for (const auto& l : F.labels) every = every && F.cell(i, l) && F.cell(i, l)->front().status == "optimal";
      const auto* f = F.cell(i, first);
      if (!f) continue;
      if (every) ++all_opt;
      for (const auto& l : F.labels) {
        const auto* c = F.cell(i, l);
        if (!c || l == first) continue;
        const double v = c->front().value, v0 = f->front().value;
        if (every && std::fabs(v - v0) > 1e-6) ++mismatch;
        if (!every && better(v, v0, F.maximize)) ++bw[l].first;
        if (!every && better(v0, v, F.maximize)) ++bw[l].second;
      }
    }
    out.front().notes.push_back("Instances that every backend solved to proven optimality: " + std::to_string(all_opt) +
                                ", with different values: " + std::to_string(mismatch) + ".");
    for (const auto& l : F.labels)
      if (l != first)
        out.front().notes.push_back("On the instances where some backend did not prove optimality, " + l +
                                    " returned a better schedule than " + first + " on " +
                                    std::to_string(bw[l].first) + " and a worse one on " +
                                    std::to_string(bw[l].second) + ".");
  }
  return out;
}

// ---- quality against a reference ----

// Reference of an instance: the known value, or the best first run of any
// label when that is better.
std::map<std::string, double> references(const Family& F) {
  std::map<std::string, double> ref;
  for (const auto& i : F.instances) {
    std::optional<double> best;
    const Known& k = F.known.at(i);
    if (k.present) best = k.value;
    for (const auto& l : F.labels)
      if (const auto* c = F.cell(i, l); c && c->front().valid)
        if (!best || better(c->front().value, *best, F.maximize)) best = c->front().value;
    if (best) ref[i] = *best;
  }
  return ref;
}

Table gaps_table(const Family& F, const ViewOptions& o) {
  const auto ref = references(F);
  Table t;
  t.title = F.name + ": value against the reference";
  t.head = {"backend", "instances", "checker-valid", "mean value", "% of reference", "at reference",
            o.baseline.empty() ? std::string("closes % of the first backend's shortfall")
                               : "closes % of " + o.baseline + "'s shortfall",
            "median latency ms", "mean latency ms", "max latency ms"};
  const std::string base = o.baseline.empty() ? F.labels.front() : o.baseline;
  std::size_t proven = 0, known = 0;
  for (const auto& i : F.instances) {
    known += F.known.at(i).present;
    proven += F.known.at(i).present && F.known.at(i).proven;
  }
  for (const auto& l : F.labels) {
    double n = 0, valid = 0, sum = 0, rsum = 0, at = 0, shortfall = 0, gain = 0;
    bool have_base = true;
    std::vector<double> lat;
    for (const auto& i : F.instances) {
      const auto* c = F.cell(i, l);
      if (!c || !ref.count(i)) continue;
      const Run& r = c->front();
      n += 1;
      valid += r.valid;
      sum += r.value;
      rsum += ref.at(i);
      at += r.valid && at_least(r.value, ref.at(i), F.maximize);
      lat.push_back(latency(*c, o.latency));
      if (const auto* b = F.cell(i, base)) {
        shortfall += std::fabs(ref.at(i) - b->front().value);
        gain += (F.maximize ? 1 : -1) * (r.value - b->front().value);
      } else {
        have_base = false;
      }
    }
    if (n == 0) continue;
    t.rows.push_back({l, num(n), fmt("%.1f%%", 100 * valid / n), fmt("%.3f", sum / n),
                      rsum != 0 ? fmt("%.2f", 100 * sum / rsum) : "-", num(at),
                      have_base && shortfall > 0 ? fmt("%.1f", 100 * gain / shortfall) : "-",
                      ms(median(lat)), ms(mean(lat)), ms(max_of(lat))});
  }
  t.notes.push_back("Reference of an instance: its known value (" + std::to_string(known) + " of " +
                    std::to_string(F.instances.size()) + " instances have one, " + std::to_string(proven) +
                    " proven optimal), or the best first run of any backend when that is better. value = the first "
                    "run's (seed, repeat 1) first objective, 0 without a valid schedule; latency per instance = the " +
                    o.latency + " over the runs (repeats), then the median, mean and maximum over the instances.");
  return t;
}

// ---- anytime ----

Table anytime_table(const Family& F) {
  std::map<std::string, double> ref;  // known, or the best final value of any run
  for (const auto& i : F.instances) {
    std::optional<double> best;
    if (F.known.at(i).present) best = F.known.at(i).value;
    for (const auto& l : F.labels)
      if (const auto* c = F.cell(i, l))
        for (const auto& r : *c)
          if (r.valid && (!best || better(r.value, *best, F.maximize))) best = r.value;
    if (best && *best != 0) ref[i] = *best;
  }
  double horizon = 0;
  for (const auto& [k, runs] : F.cells)
    for (const auto& r : runs) horizon = std::max(horizon, r.time);
  std::vector<double> ts;
  for (double t = 1e-4; t < 10 * horizon && t <= 1e4; t *= 10) ts.push_back(t);
  if (ts.empty()) ts.push_back(1e-4);
  Table t;
  t.title = F.name + ": anytime (mean value / reference at time t)";
  t.head = {"backend", "runs"};
  for (double x : ts) t.head.push_back("t=" + num(x) + " s");
  for (const auto& l : F.labels) {
    std::vector<double> sum(ts.size(), 0.0);
    std::size_t n = 0;
    for (const auto& i : F.instances) {
      const auto* c = F.cell(i, l);
      if (!c || !ref.count(i)) continue;
      for (const auto& r : *c) {
        ++n;
        if (!r.valid) continue;  // counts 0 throughout
        for (std::size_t k = 0; k < ts.size(); ++k) {
          std::optional<double> v;
          if (r.trajectory.empty()) {
            if (r.time <= ts[k]) v = r.value;
          } else {
            for (const auto& [at, val] : r.trajectory)
              if (at <= ts[k] && (!v || better(val, *v, F.maximize))) v = val;
          }
          if (v) sum[k] += *v / ref.at(i);
        }
      }
    }
    std::vector<std::string> row{l, std::to_string(n)};
    for (double s : sum) row.push_back(n ? fmt("%.3f", s / static_cast<double>(n)) : "-");
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back("At time t, a run counts the best value on its trajectory (the backend's anytime curve) reached "
                    "by t (0 before its first schedule; a run without a trajectory counts its final value from its "
                    "solve time on), divided by the instance's reference: the known value, or the best final value "
                    "of any run when that is better. Mean over runs.");
  return t;
}

}  // namespace

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> v = {"families", "per-instance", "optw", "speedup", "gaps", "anytime"};
  return v;
}

std::vector<Table> make_view(const std::vector<ojson>& records, const ViewOptions& o) {
  if (std::find(view_names().begin(), view_names().end(), o.view) == view_names().end() || o.view == "families")
    throw InputError("--view: unknown view '" + o.view + "'");
  if (o.latency != "median" && o.latency != "min")
    throw InputError("--latency: expected median or min, got '" + o.latency + "'");
  std::vector<Table> out;
  for (const auto& F : group(records)) {
    if (!o.family.empty() && F.name != o.family) continue;
    if (!o.baseline.empty() && std::find(F.labels.begin(), F.labels.end(), o.baseline) == F.labels.end()) {
      std::string ls;
      for (const auto& l : F.labels) ls += (ls.empty() ? "" : ", ") + l;
      throw InputError("--baseline: no backend label '" + o.baseline + "' in family " + F.name + " (labels: " + ls + ")");
    }
    if (o.view == "per-instance") out.push_back(per_instance_table(F));
    if (o.view == "optw") {
      out.push_back(optw_summary(F));
      out.push_back(per_instance_table(F));
    }
    if (o.view == "speedup")
      for (auto& t : speedup_tables(F, o)) out.push_back(std::move(t));
    if (o.view == "gaps") out.push_back(gaps_table(F, o));
    if (o.view == "anytime") out.push_back(anytime_table(F));
  }
  if (out.empty() && !o.family.empty()) throw InputError("--family: no records of family '" + o.family + "'");
  return out;
}

std::string table_text(const std::vector<Table>& tables) {
  std::ostringstream os;
  for (const auto& t : tables) {
    os << "\n" << t.title << "\n";
    std::vector<std::vector<std::string>> rows{t.head};
    rows.insert(rows.end(), t.rows.begin(), t.rows.end());
    std::vector<std::size_t> w(t.head.size(), 0);
    for (const auto& r : rows)
      for (std::size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], r[i].size());
    for (const auto& r : rows) {
      os << " ";
      for (std::size_t i = 0; i < r.size() && i < w.size(); ++i) {
        const std::string pad(w[i] - r[i].size(), ' ');
        os << (i == 0 ? r[i] + pad : pad + r[i]) << (i + 1 < r.size() ? "  " : "\n");
      }
    }
    for (const auto& n : t.notes) os << " " << n << "\n";
  }
  return os.str();
}

std::string table_markdown(const std::vector<Table>& tables) {
  std::ostringstream md;
  for (const auto& t : tables) {
    md << "## " << t.title << "\n\n|";
    for (const auto& h : t.head) md << ' ' << h << " |";
    md << "\n|";
    for (std::size_t i = 0; i < t.head.size(); ++i) md << (i == 0 ? "---|" : "---:|");
    md << '\n';
    for (const auto& r : t.rows) {
      md << '|';
      for (const auto& c : r) md << ' ' << c << " |";
      md << '\n';
    }
    md << '\n';
    for (const auto& n : t.notes) md << n << "\n\n";
  }
  return md.str();
}

std::string table_csv(const std::vector<Table>& tables) {
  auto q = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
  };
  std::ostringstream c;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const auto& t = tables[k];
    if (k) c << '\n';
    c << "table";
    for (const auto& h : t.head) c << ',' << q(h);
    c << '\n';
    for (const auto& r : t.rows) {
      c << q(t.title);
      for (const auto& x : r) c << ',' << q(x);
      c << '\n';
    }
  }
  return c.str();
}

}  // namespace exsched::runner
