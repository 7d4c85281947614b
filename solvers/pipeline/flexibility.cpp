// Section 5.1: Eq. 1 restriction, widened by the flexibility rule of Eq. 2.
#include "exsched/solvers/pipeline/flexibility.hpp"

#include <algorithm>
#include <cmath>

namespace exsched {

Window effective_window(const Problem& p, VisitId id) {
  const Visit& v = p.visit(id);
  // A team: the hull of what each robot allows (the search then picks a robot
  // that can do the visit at its time).
  Window w{kInfTime, -kInfTime};
  for (const Robot& rb : p.robots) {
    w.open = std::min(w.open, std::max(v.window_open, rb.t_begin + p.t(rb.start, v.from)));
    w.close = std::max(w.close, std::min(v.window_close, rb.t_end - v.duration - p.t(v.to, rb.end)));
  }
  return w;
}

RestrictedRequests restrict_requests(const Problem& p, const FlexibilityParams& params,
                                     const EarliestOptions& search) {
  RestrictedRequests out;
  std::vector<TimedVisit> full;
  std::vector<Eq2Search> eq2;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    if (!p.visits[i].required) continue;
    const Window w = effective_window(p, visit_id(i));
    full.push_back({visit_id(i), w.open, w.close});
    eq2.emplace_back(p.visits[i].reward, w, params.restrict);
  }
  EarliestOptions feas = search;
  feas.first_feasible = true;

  // Returns true when the test decided the outcome (feasible, or a limit / error).
  auto test = [&](const std::vector<TimedVisit>& windows) {
    ++out.f_values_tried;
    EarliestResult r = schedule_earliest(p, windows, feas);
    out.nodes += r.nodes;
    if (r.status == Status::infeasible) return false;
    out.status = r.status == Status::feasible ? Status::optimal : r.status;
    out.windows = windows;
    out.message = r.message;
    return true;
  };

  std::vector<TimedVisit> windows = full;
  long long k = 0;
  for (int tries = 0; tries < params.max_steps; ++tries) {
    out.f = static_cast<double>(k) * params.flex_step;
    for (std::size_t i = 0; i < eq2.size(); ++i) {
      const Window w = eq2[i].best(out.f);
      windows[i].open = w.open;
      windows[i].close = w.close;
    }
    if (test(windows)) return out;
    double next = kInfTime;
    for (std::size_t i = 0; i < eq2.size(); ++i)
      next = std::min(next, eq2[i].next_change(out.f, {windows[i].open, windows[i].close}));
    if (!std::isfinite(next)) break;  // Eq. 2's windows never change again
    // The argmax is constant until `next`: jump to the last multiple of the
    // step not beyond it (at worst one extra test when it equals the current one).
    k = std::max(k + 1, static_cast<long long>(std::floor(next / params.flex_step + 1e-9)));
  }
  out.fell_back_to_full = true;
  if (test(full)) return out;
  out.status = Status::infeasible;
  out.windows = full;
  out.message = "the " + std::to_string(full.size()) +
                " required visits cannot all be done, even in their full windows";
  return out;
}

}  // namespace exsched
