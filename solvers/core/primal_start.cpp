#include "exsched/solvers/primal_start.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "exsched/solvers/log.hpp"

namespace exsched {

OptionTable<PrimalStart> primal_start_table(const Collaborators& c) {
  using O = PrimalStart;
  std::vector<std::string> starts = {"none"};
  for (const std::string& n : c.heuristic_names()) starts.push_back(n);
  OptionTable<O> t;
  t.text("primal-start", &O::heuristic, starts, "gap heuristic whose schedule is the first incumbent (none: no start)")
      .number("primal-start-time", &O::max_time_s, 0, 1e6,
              "seconds at most for the primal start (also capped at 5% of the limit)")
      .number("primal-start-idle", &O::idle, 1, 1e9,
              "the primal start stops after this many iterations without a better solution (its max-no-improve)");
  return t;
}

SolveOptions heuristic_options(std::uint64_t seed, double time_limit_s, long long idle) {
  SolveOptions sub;
  sub.seed = seed;
  sub.log_level = LogLevel::quiet;
  sub.time_limit_s = time_limit_s;
  sub.idle_limit = idle;
  return sub;
}

std::optional<Result> run_primal_start(const PrimalStart& ps, const Collaborators& c, const Problem& p,
                                       const SolveOptions& opt, const std::string& who) {
  if (ps.heuristic == "none") return std::nullopt;
  auto heuristic = c.make_heuristic(ps.heuristic);
  if (!heuristic) return std::nullopt;
  double limit = ps.max_time_s;
  if (std::isfinite(opt.time_limit_s)) limit = std::min(limit, 0.05 * opt.time_limit_s);
  Result r = heuristic->solve(p, heuristic_options(opt.seed, limit, ps.idle));
  if (!has_schedule(r)) {
    log(opt.log_level, LogLevel::warning, who + ": no primal start: " + r.message);
    return std::nullopt;
  }
  return r;
}

}  // namespace exsched
