// The office suite: generated office intervals (Section 6: four requests in a
// 30-minute interval), the requests scheduled as the pipeline does (Eqs. 1-2,
// then as early as possible), and every interval of exploration between them
// solved by each backend as its own gap Problem. Each gap is built with only
// the requests marked used, so all backends see the same gap. The reference
// is the best value of any backend or of a longer run of `reference` — a
// best-found value unless that backend proves it optimal (the summary counts).
#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "exsched/problem/check.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/registry.hpp"
#include "suites.hpp"

namespace exsched::bench {

namespace {

struct GapRun {
  std::uint64_t instance = 0;
  std::size_t gap = 0, visits = 0;
  double length = 0;
  std::map<std::string, double> reward, latency;
  std::map<std::string, bool> valid;
  std::map<std::string, std::string> status;
  double reference = 0;
  std::string reference_status;  // of the `reference` backend's own run
};

std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

// Solves `repeats` times (same seed: same schedule); the fastest wall time is the latency.
void measure(const std::string& backend, const Problem& p, double time_limit, int repeats, GapRun& g) {
  double best = 1e300;
  for (int i = 0; i < repeats; ++i) {
    const BackendRun run = parse_backend(backend);
    auto solver = make_gap_solver(run.name);
    SolveOptions opt;
    opt.time_limit_s = run.time_limit_s >= 0 ? run.time_limit_s : time_limit;
    opt.params = run.params;
    const Result r = solver->solve(p, opt);
    best = std::min(best, r.wall_time_s);
    if (i == 0) {
      g.status[backend] = to_string(r.status);
      const bool ok = has_schedule(r);
      const CheckReport rep = ok ? check(p, r.schedule) : CheckReport{};
      g.valid[backend] = ok && rep.valid();
      g.reward[backend] = ok && !rep.objective.empty() ? rep.objective[0] : 0.0;
    }
  }
  g.latency[backend] = best;
}

// (instance, gap) -> (reference, reference_status) of an earlier --csv output.
using ReferenceTable = std::map<std::pair<std::uint64_t, std::size_t>, std::pair<double, std::string>>;

ReferenceTable read_reference_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line.rfind("instance,gap,", 0) != 0) throw InputError(path + ": not an office-suite CSV (header)");
  ReferenceTable table;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    // The backend label (5th field) may be quoted; the reference and its
    // status are always the last two fields.
    const auto last = line.rfind(',');
    const auto before = last == std::string::npos ? std::string::npos : line.rfind(',', last - 1);
    const auto c1 = line.find(',');
    const auto c2 = c1 == std::string::npos ? std::string::npos : line.find(',', c1 + 1);
    if (before == std::string::npos || c2 == std::string::npos)
      throw InputError(path + ":" + std::to_string(row) + ": expected the office-suite columns");
    try {
      const std::uint64_t instance = std::stoull(line.substr(0, c1));
      const std::size_t gap = std::stoul(line.substr(c1 + 1, c2 - c1 - 1));
      const double ref = std::stod(line.substr(before + 1, last - before - 1));
      table[{instance, gap}] = {ref, line.substr(last + 1)};
    } catch (const std::exception&) {
      throw InputError(path + ":" + std::to_string(row) + ": expected numbers in instance, gap and reference");
    }
  }
  return table;
}

}  // namespace

int run_office(const OfficeSuite& s) {
  for (const std::string& b : s.backends) parse_backend(b);
  parse_backend(s.reference);
  const ReferenceTable old_reference = s.reference_csv.empty() ? ReferenceTable{} : read_reference_csv(s.reference_csv);
  std::vector<GapRun> gaps;
  for (int i = 0; i < s.instances; ++i) {
    OfficeParams op;
    op.seed = s.first_seed + static_cast<std::uint64_t>(i);
    const Problem p = generate_office(op);
    const IntervalGaps between = interval_gaps(p);
    if (between.status != Status::optimal)
      throw InputError("office seed " + std::to_string(op.seed) + ": " + between.message);
    for (std::size_t k = 0; k < between.problems.size(); ++k) {
      const GapProblem& gp = between.problems[k];
      if (gp.problem.visits.empty()) continue;
      GapRun g;
      g.instance = op.seed;
      g.gap = k;
      g.visits = gp.problem.visits.size();
      g.length = between.gaps[k].t_end - between.gaps[k].t_begin;
      for (const std::string& b : s.backends) measure(b, gp.problem, s.time_limit_s, s.repeats, g);
      if (s.reference_csv.empty()) {
        GapRun ref;
        measure(s.reference, gp.problem, s.reference_time_limit_s, 1, ref);
        g.reference = ref.reward[s.reference];
        g.reference_status = ref.status[s.reference];
      } else {
        const auto it = old_reference.find({g.instance, g.gap});
        if (it == old_reference.end())
          throw InputError(s.reference_csv + ": no row for office seed " + std::to_string(g.instance) + " gap " +
                           std::to_string(g.gap));
        g.reference = it->second.first;
        g.reference_status = it->second.second;
      }
      for (const auto& [b, v] : g.reward) g.reference = std::max(g.reference, v);
      gaps.push_back(std::move(g));
    }
    std::cerr << "office seed " << op.seed << " done\n";
  }

  std::ofstream csv(s.csv);
  if (!csv) throw InputError(s.csv + ": cannot write");
  csv << "instance,gap,visits,length_min,backend,reward,valid,status,latency_s,reference,reference_status\n";
  for (const GapRun& g : gaps)
    for (const std::string& b : s.backends)
      csv << g.instance << ',' << g.gap << ',' << g.visits << ',' << g.length << ',' << csv_field(b) << ','
          << g.reward.at(b) << ',' << (g.valid.at(b) ? 1 : 0) << ',' << g.status.at(b) << ','
          << fixed(g.latency.at(b), 9) << ',' << g.reference << ',' << g.reference_status << '\n';

  std::ofstream md(s.summary);
  if (!md) throw InputError(s.summary + ": cannot write");
  double visits = 0;
  int proven = 0;
  for (const GapRun& g : gaps) {
    visits += static_cast<double>(g.visits);
    proven += g.reference_status == "optimal" ? 1 : 0;
  }
  md << "# Office gaps\n\nCommand:\n\n    " << s.command << "\n\n"
     << gaps.size() << " non-empty gaps from " << s.instances << " office intervals (seeds " << s.first_seed
     << ".." << s.first_seed + static_cast<std::uint64_t>(s.instances) - 1 << "), "
     << fixed(gaps.empty() ? 0 : visits / static_cast<double>(gaps.size()), 1)
     << " candidate tasks per gap on average. Latency: fastest of " << s.repeats
     << " identical solves. ";
  if (s.reference_csv.empty())
    md << "Reference: best of every backend and of `" << s.reference << "` at " << s.reference_time_limit_s
       << " s per gap; `" << s.reference << "` proved its value optimal on " << proven << " of " << gaps.size()
       << " gaps (elsewhere the reference is a best-found value).\n\n";
  else
    md << "Reference: best of every backend and of the `reference` column of " << s.reference_csv
       << " (an earlier run of this suite); that run proved its value optimal on " << proven << " of "
       << gaps.size() << " gaps (elsewhere the reference is a best-found value).\n\n";
  md
     << "| backend | gaps | checker-valid | mean reward | % of reference | gaps at reference | "
        "closes % of hill-climb's shortfall | mean latency ms | max latency ms |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  const bool have_hc = std::find(s.backends.begin(), s.backends.end(), "hill-climb") != s.backends.end();
  for (const std::string& b : s.backends) {
    double n = 0, valid = 0, reward = 0, ref = 0, at = 0, lat = 0, lat_max = 0, hc_short = 0, gain = 0;
    for (const GapRun& g : gaps) {
      n += 1;
      valid += g.valid.at(b) ? 1 : 0;
      reward += g.reward.at(b);
      ref += g.reference;
      at += g.reward.at(b) >= g.reference - 1e-9 ? 1 : 0;
      lat += g.latency.at(b);
      lat_max = std::max(lat_max, g.latency.at(b));
      if (have_hc) {
        hc_short += g.reference - g.reward.at("hill-climb");
        gain += g.reward.at(b) - g.reward.at("hill-climb");
      }
    }
    if (n == 0) continue;
    md << "| " << b << " | " << n << " | " << fixed(100 * valid / n, 1) << "% | " << fixed(reward / n, 3) << " | "
       << fixed(ref > 0 ? 100 * reward / ref : 100, 2) << " | " << at << " | "
       << (have_hc && hc_short > 0 ? fixed(100 * gain / hc_short, 1) : std::string("-")) << " | "
       << fixed(1e3 * lat / n, 4) << " | " << fixed(1e3 * lat_max, 4) << " |\n";
  }
  return 0;
}

}  // namespace exsched::bench
