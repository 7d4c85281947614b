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
#include "views_data.hpp"

namespace exsched::runner {

using ojson = nlohmann::ordered_json;

using namespace views_detail;

namespace {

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


}  // namespace

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> v = {"families", "per-instance", "optw", "speedup", "gaps", "anytime",
                                             "limits"};
  return v;
}

std::vector<Table> make_view(const std::vector<ojson>& records, const ViewOptions& o) {
  if (std::find(view_names().begin(), view_names().end(), o.view) == view_names().end() || o.view == "families")
    throw InputError("--view: unknown view '" + o.view + "'");
  if (o.latency != "median" && o.latency != "min")
    throw InputError("--latency: expected median or min, got '" + o.latency + "'");
  std::vector<Table> out;
  if (o.view == "limits") return {limits_table(records)};
  for (const auto& F : group(records)) {
    if (!o.family.empty() && F.name != o.family && base_family(F.name) != o.family) continue;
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
