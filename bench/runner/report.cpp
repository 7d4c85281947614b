#include "exsched/runner/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "exsched/problem/formats.hpp"
#include "exsched/runner/jsonl.hpp"
#include "views_data.hpp"

namespace exsched::runner {

using ojson = nlohmann::ordered_json;

namespace {

double record_time(const ojson& r) {
  if (r.contains("solve_time_s") && r["solve_time_s"].is_number()) return r["solve_time_s"].get<double>();
  return r.value("wall_time_s", 0.0);
}

// A field of a record, null when absent (hand-made or older records may lack some).
const ojson& field(const ojson& r, const char* name) {
  static const ojson null_value = nullptr;
  const auto it = r.find(name);
  return it == r.end() ? null_value : *it;
}

bool is_valid(const ojson& r) { return field(r, "check").is_object() && field(r, "check").value("valid", false); }

/// -1: a better than b, 1: worse, 0: tie (per-objective tolerance 1e-9 relative).
int compare(const std::vector<double>& a, const std::vector<double>& b, const std::vector<std::string>& senses) {
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const double tol = 1e-9 * std::max({1.0, std::fabs(a[i]), std::fabs(b[i])});
    if (std::fabs(a[i] - b[i]) <= tol) continue;
    const bool max = i < senses.size() ? senses[i] == "max" : true;
    return (max ? a[i] > b[i] : a[i] < b[i]) ? -1 : 1;
  }
  return 0;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string fmt_num(double v) {
  if (!std::isfinite(v)) return "-";
  if (v == std::round(v) && std::fabs(v) < 1e12) return fmt("%.0f", v);
  if (std::fabs(v) >= 100) return fmt("%.1f", v);
  if (std::fabs(v) >= 1) return fmt("%.2f", v);
  return fmt("%.3g", v);
}

std::string fmt_time(double s) {
  if (s < 1e-3) return fmt("%.0fus", s * 1e6);
  if (s < 1) return fmt("%.1fms", s * 1e3);
  return fmt("%.2fs", s);
}

std::string share(std::size_t k, std::size_t n) { return n == 0 ? "-" : fmt("%.0f%%", 100.0 * static_cast<double>(k) / static_cast<double>(n)); }

std::vector<std::string> headers() {
  return {"backend", "jobs", "solved", "valid", "optimal", "failed", "mean objective", "mean gap", "worst gap",
          "sgm time", "mean time", "max time", "wins"};
}

std::vector<std::string> cells(const ReportRow& r) {
  std::string obj;
  for (std::size_t i = 0; i < r.mean_objective.size(); ++i) {
    if (i) obj += " / ";
    obj += fmt_num(r.mean_objective[i]);
  }
  if (r.valid == 0) obj = "-";
  return {r.label,
          std::to_string(r.jobs),
          share(r.valid, r.jobs),
          share(r.valid, r.with_schedule),
          share(r.optimal, r.jobs),
          std::to_string(r.failed),
          obj,
          r.gap_count ? fmt("%+.2f%%", 100 * r.mean_gap) : "-",
          r.gap_count ? fmt("%+.2f%%", 100 * r.worst_gap) : "-",
          fmt_time(r.sgm_time_s),
          fmt_time(r.mean_time_s),
          fmt_time(r.max_time_s),
          std::to_string(r.wins) + "/" + std::to_string(r.instances)};
}

std::string objectives_line(const FamilyTable& t) {
  std::string s;
  for (std::size_t i = 0; i < t.objective_names.size(); ++i)
  {
    if (i) s += ", ";
    s += t.objective_names[i];
    s += " (";
    s += i < t.senses.size() ? t.senses[i] : std::string("?");
    s += ")";
  }
  return s.empty() ? "none recorded" : s;
}

void print_text(std::ostream& os, const std::vector<FamilyTable>& tables) {
  for (const auto& t : tables) {
    os << "\n" << t.family << "  (objectives: " << objectives_line(t) << ")\n";
    std::vector<std::vector<std::string>> rows{headers()};
    for (const auto& r : t.rows) rows.push_back(cells(r));
    std::vector<std::size_t> w(rows[0].size(), 0);
    for (const auto& r : rows)
      for (std::size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], r[i].size());
    for (const auto& r : rows) {
      os << " ";
      for (std::size_t i = 0; i < r.size(); ++i) {
        const std::string pad(w[i] - r[i].size(), ' ');
        os << (i == 0 ? r[i] + pad : pad + r[i]) << (i + 1 < r.size() ? "  " : "\n");
      }
    }
  }
}

std::string markdown_header(const std::vector<ojson>& recs, const ReportOptions& o) {
  std::ostringstream md;
  std::set<std::string> suites, builds, machines;
  std::string first = "~", last;
  for (const auto& r : recs) {
    suites.insert(r.value("suite", "?"));
    if (field(r, "exsched").is_object()) builds.insert(r["exsched"].value("version", "?") + " (" + r["exsched"].value("commit", "?") + ")");
    if (field(r, "machine").is_object())
      machines.insert(r["machine"].value("hostname", "?") + ": " + r["machine"].value("cpu", "?") + ", " +
                      std::to_string(r["machine"].value("cores", 0)) + " cores");
    const std::string at = r.value("finished_at", "");
    if (!at.empty()) first = std::min(first, at), last = std::max(last, at);
  }
  auto join = [](const std::set<std::string>& s) {
    std::string out;
    for (const auto& x : s) {
      if (!out.empty()) out += "; ";
      out += x;
    }
    return out;
  };
  md << "# exsched benchmark report\n\n";
  if (!o.note.empty()) md << o.note << "\n\n";
  md << "- results: `" << o.input << "` (" << recs.size() << " records)\n- suite: " << join(suites)
     << "\n- exsched: " << join(builds) << "\n- machine: " << join(machines) << "\n- finished: " << first << " to "
     << last << "\n- time: the harness's solve time (the runner's wall time when the child wrote none)";
  if (o.view.view == "families") md << "; sgm = shifted geometric mean, shift " << fmt_num(o.time_shift_s) << " s";
  md << "\n\n";
  return md.str();
}

std::string markdown(const std::vector<FamilyTable>& tables, const std::vector<ojson>& recs, const ReportOptions& o) {
  std::ostringstream md;
  md << markdown_header(recs, o);
  for (const auto& t : tables) {
    md << "## " << t.family << "\n\nObjectives, in priority order: " << objectives_line(t) << ".\n\n|";
    const auto h = headers();
    for (const auto& x : h) md << ' ' << x << " |";
    md << "\n|";
    for (std::size_t i = 0; i < h.size(); ++i) md << (i == 0 ? " --- |" : " ---: |");
    md << '\n';
    for (const auto& r : t.rows) {
      md << '|';
      for (const auto& c : cells(r)) md << ' ' << c << " |";
      md << '\n';
    }
    md << '\n';
  }
  md << "Columns: *solved* = jobs with a schedule the checker accepted; *valid* = accepted / schedules "
        "returned (must be 100%); *optimal* = status optimal (proven); *failed* = crashed, out of memory or "
        "killed by the watchdog; *mean objective* over the solved jobs, one value per objective; *gap* = "
        "relative gap of the first objective to the known value (negative: better than known); *wins* = "
        "instances on which the backend's mean objective vector is lexicographically best (ties all win).\n";
  return md.str();
}

std::string csv(const std::vector<FamilyTable>& tables) {
  std::ostringstream c;
  c << "family,backend,jobs,instances,with_schedule,valid,optimal,failed,mean_objective,mean_gap,worst_gap,"
       "sgm_time_s,mean_time_s,max_time_s,wins\n";
  auto q = [](const std::string& s) { return "\"" + s + "\""; };
  for (const auto& t : tables)
    for (const auto& r : t.rows) {
      std::string obj;
      for (std::size_t i = 0; i < r.mean_objective.size(); ++i) {
        if (i) obj += ';';
        obj += fmt("%.17g", r.mean_objective[i]);
      }
      c << q(t.family) << ',' << q(r.label) << ',' << r.jobs << ',' << r.instances << ',' << r.with_schedule << ','
        << r.valid << ',' << r.optimal << ',' << r.failed << ',' << q(r.valid ? obj : "") << ','
        << (r.gap_count ? fmt("%.17g", r.mean_gap) : "") << ',' << (r.gap_count ? fmt("%.17g", r.worst_gap) : "")
        << ',' << fmt("%.17g", r.sgm_time_s) << ',' << fmt("%.17g", r.mean_time_s) << ','
        << fmt("%.17g", r.max_time_s) << ',' << r.wins << '\n';
    }
  return c.str();
}

}  // namespace

double shifted_geometric_mean(const std::vector<double>& times, double shift) {
  if (times.empty()) return 0.0;
  double s = 0.0;
  for (double t : times) s += std::log(std::max(t, 0.0) + shift);
  return std::exp(s / static_cast<double>(times.size())) - shift;
}

std::vector<FamilyTable> summarize(const std::vector<ojson>& records, double shift) {
  std::vector<FamilyTable> tables;
  std::map<std::string, std::size_t> fam_at;
  std::map<std::pair<std::string, std::string>, std::vector<const ojson*>> groups;
  std::map<std::string, std::vector<std::string>> labels;  // family -> labels
  std::map<std::string, std::size_t> fam_first;
  std::map<std::string, std::map<std::string, std::size_t>> label_first;
  for (const auto& r : records) {
    const std::string f = views_detail::family_of(r), l = r.value("label", r.value("backend", "?"));
    if (!fam_at.count(f)) {
      fam_at[f] = tables.size();
      tables.push_back({f, {}, {}, {}});
    }
    FamilyTable& t = tables[fam_at[f]];
    if (t.objective_names.empty() && r.contains("objective") && r["objective"].is_object() && !r["objective"].empty()) {
      for (const auto& [k, v] : field(r, "objective").items()) t.objective_names.push_back(k);
      for (const auto& s : r.value("senses", ojson::array())) t.senses.push_back(s.get<std::string>());
    }
    auto& g = groups[{f, l}];
    if (g.empty()) labels[f].push_back(l);
    g.push_back(&r);
    const std::size_t ix = r.contains("index") && r["index"].is_number_unsigned() ? r["index"].get<std::size_t>()
                                                                                  : records.size();
    auto lower = [ix](std::map<std::string, std::size_t>& m, const std::string& k) {
      m[k] = m.count(k) ? std::min(m[k], ix) : ix;
    };
    lower(fam_first, f);
    lower(label_first[f], l);
  }
  // Suite order (the smallest job index), not the order in which jobs finished.
  std::stable_sort(tables.begin(), tables.end(),
                   [&](const FamilyTable& a, const FamilyTable& b) { return fam_first[a.family] < fam_first[b.family]; });
  for (auto& [f, ls] : labels)
    std::stable_sort(ls.begin(), ls.end(), [&, fam = f](const std::string& a, const std::string& b) {
      return label_first[fam][a] < label_first[fam][b];
    });
  auto vec = [](const ojson& r, const FamilyTable& t) {
    std::vector<double> v;
    const ojson& obj = field(r, "objective");
    for (const auto& n : t.objective_names)
      v.push_back(obj.is_object() && obj.contains(n) && obj[n].is_number() ? obj[n].get<double>() : std::nan(""));
    return v;
  };
  for (auto& t : tables) {
    // Wins: per instance, the mean objective vector of each label's valid runs.
    std::map<std::string, std::map<std::string, std::pair<std::vector<double>, std::size_t>>> per_inst;
    std::map<std::string, std::set<std::string>> inst_of_label;
    for (const auto& l : labels[t.family])
      for (const ojson* r : groups[{t.family, l}]) {
        const std::string inst = r->value("instance", "?") + "#" + r->value("instance_hash", "");
        inst_of_label[l].insert(inst);
        if (!is_valid(*r)) continue;
        auto& [sum, n] = per_inst[inst][l];
        const auto v = vec(*r, t);
        if (sum.empty()) sum.assign(v.size(), 0.0);
        for (std::size_t i = 0; i < v.size(); ++i) sum[i] += v[i];
        ++n;
      }
    std::map<std::string, std::size_t> wins;
    for (auto& [inst, by_label] : per_inst) {
      for (auto& [l, sn] : by_label)
        for (auto& x : sn.first) x /= static_cast<double>(sn.second);
      for (const auto& [l, sn] : by_label) {
        bool beaten = false;
        for (const auto& [l2, sn2] : by_label) beaten = beaten || compare(sn2.first, sn.first, t.senses) < 0;
        if (!beaten) ++wins[l];
      }
    }
    for (const auto& l : labels[t.family]) {
      ReportRow row;
      row.family = t.family;
      row.label = l;
      row.instances = inst_of_label[l].size();
      row.wins = wins[l];
      std::vector<double> times;
      row.mean_objective.assign(t.objective_names.size(), 0.0);
      double gap_sum = 0.0;
      row.worst_gap = -INFINITY;
      for (const ojson* r : groups[{t.family, l}]) {
        ++row.jobs;
        const std::string st = r->value("status", "");
        if (field(*r, "check").is_object()) ++row.with_schedule;
        if (st == "optimal") ++row.optimal;
        if (st == "error" || st == "memory_limit" || !field(*r, "killed").is_null()) ++row.failed;
        times.push_back(record_time(*r));
        if (!is_valid(*r)) continue;
        ++row.valid;
        const auto v = vec(*r, t);
        for (std::size_t i = 0; i < v.size(); ++i) row.mean_objective[i] += v[i];
        if (field(*r, "gap").is_number()) {
          const double g = field(*r, "gap").get<double>();
          gap_sum += g;
          row.worst_gap = std::max(row.worst_gap, g);
          ++row.gap_count;
        }
      }
      for (auto& x : row.mean_objective) x = row.valid ? x / static_cast<double>(row.valid) : std::nan("");
      row.mean_gap = row.gap_count ? gap_sum / static_cast<double>(row.gap_count) : 0.0;
      if (!row.gap_count) row.worst_gap = 0.0;
      row.sgm_time_s = shifted_geometric_mean(times, shift);
      double sum = 0.0;
      for (double x : times) sum += x, row.max_time_s = std::max(row.max_time_s, x);
      row.mean_time_s = times.empty() ? 0.0 : sum / static_cast<double>(times.size());
      t.rows.push_back(std::move(row));
    }
  }
  return tables;
}

namespace {

// Runs `f` on the records; a JSON type error (a field of the wrong type) is
// located by running `f` on each record alone, and becomes an InputError.
template <class F>
auto with_field_errors(const RecordSet& set, F&& f) -> decltype(f(set.records)) {
  try {
    return f(set.records);
  } catch (const nlohmann::json::exception& e) {
    for (std::size_t i = 0; i < set.records.size(); ++i) {
      try {
        (void)f(std::vector<ojson>{set.records[i]});
      } catch (const nlohmann::json::exception& one) {
        throw InputError(set.source + ": line " + std::to_string(set.lines[i]) + ": a field has the wrong type (" +
                         one.what() + ")");
      } catch (const InputError&) {
      }
    }
    throw InputError(set.source + ": a record field has the wrong type (" + std::string(e.what()) + ")");
  }
}

}  // namespace

RecordSet report_records(std::vector<JsonLine> lines, const std::string& source) {
  RecordSet set;
  set.source = source;
  std::set<std::string> seen;
  for (auto& l : lines) {
    const auto at = [&] { return source + ": line " + std::to_string(l.line) + ": "; };
    const auto format = l.value.find("format");
    if (format == l.value.end() || *format != "exsched-bench-result")
      throw InputError(at() + "not an exsched-bench-result record");
    const auto job = l.value.find("job");
    if (job != l.value.end() && !job->is_string()) throw InputError(at() + "job: expected a string (the job id)");
    if (!seen.insert(job == l.value.end() ? std::string() : job->get<std::string>()).second) {
      ++set.duplicates;
      continue;
    }
    set.records.push_back(std::move(l.value));
    set.lines.push_back(l.line);
  }
  return set;
}

std::vector<FamilyTable> summarize(const RecordSet& set, double time_shift_s) {
  return with_field_errors(set, [&](const std::vector<ojson>& r) { return summarize(r, time_shift_s); });
}

std::vector<Table> make_view(const RecordSet& set, const ViewOptions& o) {
  return with_field_errors(set, [&](const std::vector<ojson>& r) { return make_view(r, o); });
}

static int report_unguarded(const ReportOptions& opt) {
  auto say = [](const std::string& s) { std::cerr << "bench report: " << s << '\n'; };
  const RecordSet set = report_records(read_jsonl(opt.input, say), opt.input);
  const std::vector<ojson>& recs = set.records;
  if (set.duplicates) say(std::to_string(set.duplicates) + " duplicate job record(s) ignored (first kept)");
  if (opt.view.view != "families") {
    const auto tables = make_view(set, opt.view);
    std::cout << "exsched bench report: " << opt.input << " (" << recs.size() << " records; view " << opt.view.view
              << ")\n" << table_text(tables);
    std::cout.flush();
    if (!opt.markdown_path.empty())
      write_file_atomically(opt.markdown_path, markdown_header(recs, opt) + table_markdown(tables));
    if (!opt.csv_path.empty()) write_file_atomically(opt.csv_path, table_csv(tables));
    std::size_t rejected = 0;
    for (const auto& r : recs)
      rejected += field(r, "check").is_object() && !field(r, "check").value("valid", false);
    if (rejected) {
      say("WARNING: " + std::to_string(rejected) + " schedule(s) returned by a backend were rejected by the checker");
      return 1;
    }
    return 0;
  }
  const auto tables = summarize(set, opt.time_shift_s);
  std::cout << "exsched bench report: " << opt.input << " (" << recs.size() << " records; time = solve time, sgm shift "
            << fmt_num(opt.time_shift_s) << " s)\n";
  print_text(std::cout, tables);
  std::cout.flush();
  if (!opt.markdown_path.empty()) write_file_atomically(opt.markdown_path, markdown(tables, recs, opt));
  if (!opt.csv_path.empty()) write_file_atomically(opt.csv_path, csv(tables));
  std::size_t rejected = 0;
  for (const auto& t : tables)
    for (const auto& r : t.rows) rejected += r.with_schedule - r.valid;
  if (rejected) {
    say("WARNING: " + std::to_string(rejected) + " schedule(s) returned by a backend were rejected by the checker");
    return 1;
  }
  return 0;
}

int report(const ReportOptions& opt) {
  try {
    return report_unguarded(opt);
  } catch (const nlohmann::json::exception& e) {  // a field read outside summarize and make_view
    throw InputError(opt.input + ": a record field has the wrong type (" + std::string(e.what()) + ")");
  }
}

}  // namespace exsched::runner
