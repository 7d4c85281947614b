// `dp` on a TSPTW problem (every visit required, travel minimised): the
// incumbent, the exact search of tsptw.cpp, and the Result.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "exsched/problem/check.hpp"
#include "exsched/solvers/objective.hpp"
#include "exsched/solvers/request_scheduling.hpp"
#include "tsptw.hpp"

namespace exsched::dp {

namespace {

// The route of `order` with every visit at its earliest start.
Schedule earliest_schedule(const Problem& p, const std::vector<int>& order) {
  Route route;
  SiteId at = p.robots[0].start;
  double t = p.robots[0].t_begin;
  for (int j : order) {
    const Visit& v = p.visits[static_cast<std::size_t>(j)];
    const double s = std::max(t + p.t(at, v.from), v.window_open);
    route.visits.push_back({visit_id(static_cast<std::size_t>(j)), s});
    t = s + v.duration;
    at = v.to;
  }
  return Schedule{{route}};
}

}  // namespace

Result solve_tsptw_problem(const Problem& p, const SolveOptions& opt, double label_limit, const Collaborators& c,
                           const Deadline& clock) {
  Result res;
  res.backend = "dp";
  double incumbent = std::numeric_limits<double>::infinity();
  Schedule best;
  auto offer = [&](const Schedule& s, const char* from) {
    if (!check(p, s).valid()) return;
    const double v = evaluate_objectives(p, s).front();
    if (v < incumbent) incumbent = v, best = s, res.stats[std::string("start_travel_") + from] = v;
  };
  if (opt.incumbent) offer(*opt.incumbent, "given");
  if (!std::isfinite(incumbent) && !c.request_schedulers.empty() && !p.visits.empty()) {
    // The first order the request search completes: a feasible route to prune against.
    const Deadline sub(std::min(clock.remaining_s() * 0.1, 5.0));
    std::vector<TimedVisit> all;
    for (std::size_t i = 0; i < p.visits.size(); ++i)
      all.push_back({visit_id(i), p.visits[i].window_open, p.visits[i].window_close});
    const EarliestResult er = c.request_schedulers.front().run(p, all, {-1, &sub, true});
    if (er.route.size() == p.visits.size()) offer(Schedule{{Route{er.route}}}, "search");
  }
  TsptwLimits lim;
  lim.clock = &clock;
  lim.label_limit = label_limit;
  lim.node_limit = opt.node_limit;
  const TsptwResult tr = tsptw_solve(p, incumbent, lim);
  res.stats["labels_created"] = static_cast<double>(tr.created);
  res.stats["labels_dominated"] = static_cast<double>(tr.dominated);
  res.stats["labels_eliminated"] = static_cast<double>(tr.eliminated);
  res.stats["labels_pruned"] = static_cast<double>(tr.pruned);
  res.stats["labels_extended"] = static_cast<double>(tr.extensions);
  res.stats["labels_peak"] = static_cast<double>(tr.peak);
  res.stats["layers"] = tr.layers;
  if (tr.found_better) best = earliest_schedule(p, tr.order), incumbent = tr.travel;
  if (tr.status == Status::infeasible)
    return [&] {
      Result r = no_schedule("dp", Status::infeasible, "no route holds every visit inside its window");
      r.stats = std::move(res.stats);
      return r;
    }();
  if (!std::isfinite(incumbent)) {  // stopped before any route was found
    Result r = no_schedule("dp", tr.status == Status::optimal ? Status::error : tr.status,
                           tr.status == Status::optimal ? "internal: optimal without a route"
                                                        : "stopped before a route holding every visit was found");
    r.stats = std::move(res.stats);
    return r;
  }
  res.status = tr.status;
  res.message = tr.message;
  res.schedule = best;
  res.objective = evaluate_objectives(p, best);
  res.trajectory.emplace_back(clock.elapsed_s(), incumbent);
  res.bound = std::min(tr.bound, incumbent);
  res.bound_objective = 0;
  return res;
}

}  // namespace exsched::dp
