// Benchmarks of the exact stack (results/mip/README.md has the commands):
//   office  paper-scale office gaps, `mip` beside `cbc` (and `glpk`) on the
//           same gap models, latency per gap and the medians;
//   optw    the OPTW files at a fixed time limit per run, every backend beside
//           known.csv: proven optimal or the gap left.
// Rows are appended to the CSV as runs finish, so an interrupted optw sweep
// resumes (--resume skips the rows already there).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/registry.hpp"

namespace {

using namespace exsched;

std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

// --primal-start: the start every backend gets unless its spec names one
// (empty: each backend's default).
std::string g_primal_start;

// --set KEY=VALUE: an option every backend that has it gets unless its spec
// names it (e.g. formulation=time-flow for mip, cbc and glpk alike).
std::vector<std::pair<std::string, std::string>> g_common;

std::string primal_start_text() {
  if (!g_primal_start.empty()) return g_primal_start;
  const auto mip = make_gap_solver("mip");
  for (const OptionSpec& o : mip->options())
    if (o.name == "primal-start") return o.default_value + " (the default)";
  return "?";
}

// The --set options as a sentence for the summaries (empty without any).
std::string common_text() {
  if (g_common.empty()) return {};
  std::string s = " Set for every backend that has the option (--set):";
  for (const auto& [k, v] : g_common) s += " " + k + "=" + v;
  return s + ".";
}

void parse_common(const std::vector<std::string>& sets) {
  for (const std::string& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set '" + kv + "': expected KEY=VALUE");
    g_common.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
}

// A backend statistic as CSV text; empty when the backend does not report it.
std::string stat(const Result& r, const std::string& key) {
  const auto it = r.stats.find(key);
  if (it == r.stats.end()) return "";
  std::ostringstream s;
  s << it->second;
  return s.str();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

struct Run {
  Result result;
  bool valid = false;
  double value = 0.0;
  double cpu_s = 0.0;  // CPU time of this thread during the call
};

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// A backend spec: NAME or NAME:KEY=VALUE:KEY=VALUE... (backend options).
Run solve(const std::string& spec, const Problem& p, double limit) {
  SolveOptions o;
  o.time_limit_s = limit;
  std::stringstream ss(spec);
  std::string name, kv;
  std::getline(ss, name, ':');
  while (std::getline(ss, kv, ':')) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw InputError("backend spec '" + spec + "': expected KEY=VALUE, got '" + kv + "'");
    o.params[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  auto solver = make_gap_solver(name);
  if (!g_primal_start.empty() && !o.params.count("primal-start"))
    for (const OptionSpec& s : solver->options())
      if (s.name == "primal-start") o.params["primal-start"] = g_primal_start;
  for (const auto& [k, v] : g_common)
    if (!o.params.count(k))
      for (const OptionSpec& s : solver->options())
        if (s.name == k) o.params[k] = v;
  // Bad keys or values stop the run before any solve (validate_params checks
  // types, ranges and the choices of text options).
  try {
    validate_params(name, solver->options(), o.params);
  } catch (const InputError& e) {
    throw InputError("backend spec '" + spec + "': " + e.what());
  }
  const double c0 = thread_cpu_s();
  Run r{solver->solve(p, o)};
  r.cpu_s = thread_cpu_s() - c0;
  if (has_schedule(r.result)) {
    const CheckReport rep = check(p, r.result.schedule);
    r.valid = rep.valid();
    r.value = rep.objective.empty() ? 0.0 : rep.objective[0];
  }
  return r;
}

// The office summary, computed from the CSV rows alone (so --summary-only
// can redo it without solving again).
void office_summary(const std::string& csv_path, const std::string& md_path, const std::string& command,
                    int instances, std::uint64_t first_seed, int repeats) {
  std::ifstream in(csv_path);
  if (!in) throw InputError(csv_path + ": cannot read");
  std::string line;
  std::getline(in, line);
  struct Row {
    std::string status;
    double reward = 0, latency = 0;
    bool valid = false;
    int visits = 0;
    double cpu = 0;
  };
  std::map<std::pair<std::string, std::string>, std::map<std::string, Row>> gaps;  // (instance, gap) -> backend
  std::vector<std::string> backends;
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f.size() < 8) continue;
    if (std::find(backends.begin(), backends.end(), f[3]) == backends.end()) backends.push_back(f[3]);
    gaps[{f[0], f[1]}][f[3]] = {f[4], std::stod(f[5]), std::stod(f[7]), f[6] == "1", std::stoi(f[2]),
                                f.size() > 8 ? std::stod(f[8]) : 0.0};
  }
  std::map<std::string, std::vector<double>> latency, cpu;
  std::map<std::string, int> valid, optimal, better, worse;
  std::map<std::string, std::vector<double>> speedup, cpu_speedup;  // mip* backend -> cbc / it
  int mismatches = 0;
  double visits = 0;
  for (const auto& [key, by] : gaps) {
    visits += by.begin()->second.visits;
    bool all_optimal = true;
    for (const auto& [b, r] : by) {
      latency[b].push_back(r.latency);
      cpu[b].push_back(r.cpu);
      valid[b] += r.valid;
      optimal[b] += r.status == "optimal";
      all_optimal = all_optimal && r.status == "optimal";
    }
    if (by.count("cbc"))
      for (const auto& [b, r] : by)
        if (b.rfind("mip", 0) == 0) {
          speedup[b].push_back(by.at("cbc").latency / std::max(r.latency, 1e-9));
          cpu_speedup[b].push_back(by.at("cbc").cpu / std::max(r.cpu, 1e-9));
        }
    const Row& first = by.at(backends.front());
    for (const auto& [b, r] : by) {
      if (all_optimal && std::abs(r.reward - first.reward) > 1e-6) ++mismatches;
      if (!all_optimal && r.reward > first.reward + 1e-6) ++better[b];
      if (!all_optimal && r.reward < first.reward - 1e-6) ++worse[b];
    }
  }
  const double n = static_cast<double>(gaps.size());
  std::ofstream md(md_path);
  if (!md) throw InputError(md_path + ": cannot write");
  md << "# Exact backends on paper-scale office gaps\n\nCommand:\n\n    " << command << "\n\n"
     << gaps.size() << " non-empty gaps from " << instances << " office intervals (seeds " << first_seed << ".."
     << first_seed + static_cast<std::uint64_t>(instances) - 1 << "), " << fixed(n > 0 ? visits / n : 0, 1)
     << " candidate tasks per gap on average. Latency per gap: median of " << repeats
     << " identical solves (runs stopped by the time limit are not repeated; wall time of the whole backend call: model, primal start, solve; "
        "CPU: the thread's CPU time for the same call), all backends on the same gap one after the other. "
        "Primal start of every backend: " << primal_start_text() << "." << common_text() << "\n\n"
     << "| backend | optimal | checker-valid | median latency ms | mean latency ms | max latency ms | median CPU ms |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const std::string& b : backends) {
    const auto& v = latency[b];
    double mean = 0, mx = 0;
    for (double t : v) mean += t, mx = std::max(mx, t);
    md << "| " << b << " | " << optimal[b] << "/" << gaps.size() << " | " << valid[b] << "/" << gaps.size() << " | "
       << fixed(1e3 * median(v), 3) << " | " << fixed(v.empty() ? 0 : 1e3 * mean / static_cast<double>(v.size()), 3)
       << " | " << fixed(1e3 * mx, 3) << " | " << fixed(1e3 * median(cpu[b]), 3) << " |\n";
  }
  for (const auto& [b, v] : speedup)
    md << "\nPer-gap speed-up of " << b << " over cbc (cbc latency / " << b << " latency): median "
       << fixed(median(v), 1) << "x, minimum " << fixed(*std::min_element(v.begin(), v.end()), 2)
       << "x; in CPU time: median " << fixed(median(cpu_speedup[b]), 1) << "x.\n";
  md << "\nGaps that every backend solved to optimality, with different rewards: " << mismatches << ".\n";
  for (std::size_t i = 1; i < backends.size(); ++i)
    md << "On the gaps where some backend hit the limit, " << backends[i] << " returned a better schedule than "
       << backends.front() << " on " << better[backends[i]] << " and a worse one on " << worse[backends[i]] << ".\n";
}

int office(int instances, std::uint64_t first_seed, int repeats, double limit, int max_visits,
           const std::vector<std::string>& backends, const std::string& csv_path, const std::string& md_path, const std::string& command, bool summary_only) {
  if (summary_only) {
    office_summary(csv_path, md_path, command, instances, first_seed, repeats);
    return 0;
  }
  std::ofstream csv(csv_path);
  if (!csv) throw InputError(csv_path + ": cannot write");
  csv << "instance,gap,visits,backend,status,reward,valid,latency_s,cpu_s,nodes,lp_iterations,root_time_s\n";
  int gaps = 0;
  for (int i = 0; i < instances; ++i) {
    OfficeParams op;
    op.seed = first_seed + static_cast<std::uint64_t>(i);
    const Problem p = generate_office(op);
    const IntervalGaps between = interval_gaps(p);
    if (between.status != Status::optimal)
      std::cerr << "office seed " << op.seed << " skipped: " << between.message << '\n';
    for (std::size_t k = 0; k < between.problems.size(); ++k) {
      const GapProblem& gp = between.problems[k];
      if (gp.problem.visits.empty()) continue;
      if (max_visits >= 0 && static_cast<int>(gp.problem.visits.size()) > max_visits) continue;
      ++gaps;
      for (const std::string& b : backends) {
        std::vector<double> times, cpus;
        Run first;
        for (int rep = 0; rep < repeats; ++rep) {
          Run r = solve(b, gp.problem, limit);
          times.push_back(r.result.wall_time_s);
          cpus.push_back(r.cpu_s);
          const bool stopped = r.result.status == Status::time_limit;
          if (rep == 0) first = std::move(r);
          if (stopped) break;  // a run stopped by the limit takes the limit again: not repeated
        }
        csv << op.seed << ',' << k << ',' << gp.problem.visits.size() << ',' << b << ','
            << to_string(first.result.status) << ',' << first.value << ',' << first.valid << ','
            << fixed(median(times), 9) << ',' << fixed(median(cpus), 9) << ',' << stat(first.result, "nodes") << ','
            << stat(first.result, "lp_iterations") << ',' << stat(first.result, "root_time_s") << '\n';
      }
    }
    csv.flush();
    std::cerr << "office seed " << op.seed << " done (" << gaps << " gaps so far)\n";
  }
  csv.close();
  office_summary(csv_path, md_path, command, instances, first_seed, repeats);
  return 0;
}

struct Known {
  std::string name, set, proven;
  double value = 0;
};

std::vector<Known> read_known(const std::string& dir) {
  std::ifstream in(dir + "/known.csv");
  if (!in) throw InputError(dir + "/known.csv: cannot read");
  std::vector<Known> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f.size() < 5) continue;
    out.push_back({f[0], f[1], f[4], std::stod(f[3])});
  }
  return out;
}

int optw(const std::string& dir, double limit, const std::vector<std::string>& backends, const std::vector<std::string>& only,
         const std::string& csv_path, const std::string& md_path, bool resume, const std::string& command) {
  const auto known = read_known(dir);
  std::set<std::pair<std::string, std::string>> done;
  if (resume && std::filesystem::exists(csv_path)) {
    std::ifstream in(csv_path);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const auto f = split(line);
      if (f.size() > 2) done.insert({f[0], f[1]});
    }
  } else {
    std::ofstream(csv_path) << "instance,backend,status,value,bound,valid,time_s,nodes,known,known_proven\n";
  }
  for (const Known& k : known) {
    if (!only.empty() && std::find(only.begin(), only.end(), k.name) == only.end()) continue;
    const Problem p = read_problem(dir + "/" + k.set + "/" + k.name + ".txt");
    for (const std::string& b : backends) {
      if (done.count({k.name, b})) continue;
      const Run r = solve(b, p, limit);
      std::ofstream csv(csv_path, std::ios::app);
      csv << k.name << ',' << b << ',' << to_string(r.result.status) << ',' << r.value << ','
          << (r.result.bound ? fixed(*r.result.bound, 4) : std::string("")) << ',' << r.valid << ','
          << fixed(r.result.wall_time_s, 3) << ','
          << (r.result.stats.count("nodes") ? r.result.stats.at("nodes") : -1.0) << ',' << k.value << ','
          << k.proven << '\n';
      std::cerr << k.name << " " << b << " " << to_string(r.result.status) << " " << r.value << " in "
                << fixed(r.result.wall_time_s, 1) << " s\n";
    }
  }
  // Summary from the CSV alone.
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::map<std::string, std::vector<std::string>>> rows;  // instance -> backend -> fields
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string t; std::getline(ss, t, ',');) f.push_back(t);
    if (f.size() >= 10) rows[f[0]][f[1]] = f;
  }
  std::ofstream md(md_path);
  md << "# The OPTW files, exact backends at " << limit << " s per run\n\nCommand:\n\n    " << command
     << "\n\nOne thread each, the same gap orienteering model (big-M formulation unless stated here) for every backend, "
     << primal_start_text() << " as the primal start. `value` is the checker's objective of the returned schedule; "
        "`gap` = (bound - value) / value. known = ../shared/instances/optw/known.csv (* = proven optimal there)."
     << common_text() << "\n\n"
     << "| instance | known |";
  for (const std::string& b : backends) md << ' ' << b << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < backends.size(); ++i) md << "---|";
  md << '\n';
  std::map<std::string, int> proven, proven_match, valid, runs, at_known, bound_below;
  std::map<std::string, double> gap_sum;
  for (const Known& k : known) {
    if (!rows.count(k.name)) continue;
    md << "| " << k.name << " | " << k.value << (k.proven == "yes" ? "*" : "") << " |";
    for (const std::string& b : backends) {
      if (!rows[k.name].count(b)) {
        md << " - |";
        continue;
      }
      const auto& f = rows[k.name][b];
      const double value = std::stod(f[3]);
      ++runs[b];
      valid[b] += f[5] == "1";
      at_known[b] += value >= k.value - 1e-6;
      gap_sum[b] += 100.0 * (k.value - value) / k.value;
      // A proven bound below a proven optimum would be a wrong bound.
      if (!f[4].empty() && k.proven == "yes" && std::stod(f[4]) < k.value - 1e-6) ++bound_below[b];
      if (f[2] == "optimal") {
        ++proven[b];
        proven_match[b] += std::abs(value - k.value) < 1e-6 || k.proven != "yes";
        md << " **" << value << "** opt " << f[6] << " s |";
      } else {
        const double bound = f[4].empty() ? NAN : std::stod(f[4]);
        md << ' ' << value << " (" << f[2];
        if (std::isfinite(bound) && value > 0) md << ", gap " << fixed(100 * (bound - value) / value, 1) << "%";
        md << ") |";
      }
    }
    md << '\n';
  }
  md << "\n| backend | runs | proven optimal | proven values equal to known.csv | files at the known value | "
        "mean gap to known % | bounds below a proven known optimum | checker-valid |\n|---|---|---|---|---|---|---|---|\n";
  for (const std::string& b : backends)
    md << "| " << b << " | " << runs[b] << " | " << proven[b] << " | " << proven_match[b] << "/" << proven[b] << " | "
       << at_known[b] << " | " << fixed(runs[b] ? gap_sum[b] / runs[b] : 0.0, 2) << " | " << bound_below[b] << " | "
       << valid[b] << "/" << runs[b] << " |\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"exsched_mip_bench: benchmarks of the exact backends"};
  app.require_subcommand(1);
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  auto* of = app.add_subcommand("office", "paper-scale office gaps, mip beside cbc");
  int instances = 20, repeats = 5;
  std::uint64_t first_seed = 1;
  double office_limit = 10.0;
  std::string office_backends = "mip,cbc", office_csv = "results/mip/office.csv", office_md = "results/mip/office.md";
  of->add_option("--instances", instances, "office intervals");
  of->add_option("--first-seed", first_seed, "seed of the first interval");
  of->add_option("--repeats", repeats, "identical solves per gap (latency: their median)");
  of->add_option("--time-limit", office_limit, "seconds per solve");
  of->add_option("--backends", office_backends, "comma-separated gap backends (NAME or NAME:KEY=VALUE:...), the first is the reference");
  of->add_option("--csv", office_csv);
  of->add_option("--summary", office_md, "the Markdown summary (default: the CSV's path with .md)");
  int max_visits = -1;
  of->add_option("--max-visits", max_visits, "skip gaps with more candidate tasks than this (-1: none; for profiling)");
  of->add_option("--primal-start", g_primal_start,
                 "primal start of every backend whose spec does not set primal-start (default: the backends' own)");
  std::vector<std::string> office_sets;
  of->add_option("--set", office_sets, "KEY=VALUE for every backend that has option KEY and whose spec does not set it (repeatable)");
  bool summary_only = false;
  of->add_flag("--summary-only", summary_only, "recompute the summary from the CSV without solving");
  auto* op = app.add_subcommand("optw", "the OPTW files against known.csv");
  std::string dir = "../shared/instances/optw", backends = "mip,cbc,glpk", only, csv = "results/mip/optw.csv",
              md = "results/mip/optw.md";
  double limit = 60.0;
  bool resume = false;
  op->add_option("--dir", dir, "the OPTW folder (with known.csv)");
  op->add_option("--time-limit", limit, "seconds per run");
  op->add_option("--backends", backends, "comma-separated gap backends (NAME or NAME:KEY=VALUE:...)");
  op->add_option("--only", only, "comma-separated instance names (default: all of known.csv)");
  op->add_option("--csv", csv);
  op->add_option("--summary", md, "the Markdown summary (default: the CSV's path with .md)");
  op->add_option("--primal-start", g_primal_start,
                 "primal start of every backend whose spec does not set primal-start (default: the backends' own)");
  op->add_flag("--resume", resume, "skip the (instance, backend) rows already in the CSV");
  std::vector<std::string> optw_sets;
  op->add_option("--set", optw_sets, "KEY=VALUE for every backend that has option KEY and whose spec does not set it (repeatable)");
  CLI11_PARSE(app, argc, argv);
  // A CSV written elsewhere does not overwrite the summary in results/.
  auto beside = [](const std::string& csv_path) {
    return std::filesystem::path(csv_path).replace_extension(".md").string();
  };
  if (of->count("--csv") && !of->count("--summary")) office_md = beside(office_csv);
  if (op->count("--csv") && !op->count("--summary")) md = beside(csv);
  try {
    parse_common(*of ? office_sets : optw_sets);
    if (*of)
      return office(instances, first_seed, repeats, office_limit, max_visits, split(office_backends), office_csv, office_md,
                    command, summary_only);
    return optw(dir, limit, split(backends), split(only), csv, md, resume, command);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
