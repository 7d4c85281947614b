// The bounded primal simplex: composite phase 1 (minimise the sum of the
// basic variables' bound violations, Wolfe's method) and phase 2. It is the
// fallback of the dual simplex: it removes the dual infeasibilities left by
// the cost perturbation, decides unboundedness, and handles LPs whose start
// basis cannot be made dual feasible.
#include <algorithm>
#include <cmath>

#include "lp/simplex_runs.hpp"

namespace exsched::mip::detail {

RunResult run_primal(SimplexState& s, bool phase1) {
  const auto m = static_cast<std::size_t>(s.m);
  const auto N = static_cast<std::size_t>(s.total());
  std::vector<double> y(m), alpha(m), rho(m), tau(m);
  const double ptol = s.opt.primal_tol, dtol = s.opt.dual_tol, htol = s.opt.harris_primal_tol;
  for (;;) {
    if (s.need_refactor) {
      // A singular basis is repaired by swapping slacks in, which moves the
      // displaced variables to bounds: x_B is no longer primal feasible, and
      // phase 2 would go on from a point it cannot handle. The caller starts
      // a dual round from the repaired basis instead.
      const std::int64_t repairs = s.repairs;
      if (!s.refactor()) return RunResult::numerical;
      s.compute_primal();
      if (!phase1 && s.repairs != repairs) return RunResult::numerical;
    }
    if (s.iteration_cap_reached()) return RunResult::iteration_limit;
    if (s.time_is_up()) return RunResult::time_limit;

    // Prices: phase 1 costs are -1 / +1 on the basic variables below / above
    // their bounds, 0 elsewhere; phase 2 uses the work costs.
    bool any_infeasible = false;
    for (std::size_t i = 0; i < m; ++i) {
      const auto k = static_cast<std::size_t>(s.head[i]);
      if (phase1) {
        y[i] = s.x[k] < s.work_lb[k] - ptol ? -1.0 : s.x[k] > s.work_ub[k] + ptol ? 1.0 : 0.0;
        any_infeasible = any_infeasible || y[i] != 0.0;
      } else {
        y[i] = s.work_cost[k];
      }
    }
    if (phase1 && !any_infeasible) return RunResult::done;
    s.factor.btran(y);

    // Dantzig pricing on the dual infeasibilities.
    int q = -1;
    double best = 0.0, dir = 0.0;
    for (std::size_t j = 0; j < N; ++j) {
      if (s.pos[j] >= 0) continue;
      const double dj = (phase1 ? 0.0 : s.work_cost[j]) - s.dot_column(static_cast<int>(j), y);
      if (!phase1) s.d[j] = dj;
      if (s.is_fixed(static_cast<int>(j))) continue;
      double gain = 0.0;
      switch (s.status[j]) {
        case VarStatus::at_lower: gain = -dj; break;
        case VarStatus::at_upper: gain = dj; break;
        default: gain = std::abs(dj); break;
      }
      if (gain > dtol && gain > best) {
        best = gain;
        q = static_cast<int>(j);
        dir = dj < 0.0 ? 1.0 : -1.0;
      }
    }
    if (q < 0) return phase1 ? RunResult::infeasible : RunResult::done;
    const auto qu = static_cast<std::size_t>(q);

    std::fill(alpha.begin(), alpha.end(), 0.0);
    s.add_column(q, 1.0, alpha);
    s.factor.ftran(alpha);

    // Harris' two-pass ratio test on x_B(t) = x_B - dir t alpha.
    auto limit = [&](std::size_t i, double tol, double& bound) -> double {
      const double a = alpha[i];
      if (std::abs(a) <= s.opt.pivot_tol) return kInf;
      const double g = -dir * a;  // rate of change of the basic variable
      const auto k = static_cast<std::size_t>(s.head[i]);
      const double v = s.x[k], lo = s.work_lb[k], hi = s.work_ub[k];
      if (phase1 && v < lo - ptol) {
        if (g <= 0.0) return kInf;  // moving away: no limit (its cost already counts it)
        bound = lo;
        return (lo - v + tol) / g;
      }
      if (phase1 && v > hi + ptol) {
        if (g >= 0.0) return kInf;
        bound = hi;
        return (v - hi + tol) / -g;
      }
      if (g > 0.0 && std::isfinite(hi)) {
        bound = hi;
        return std::max(hi + tol - v, 0.0) / g;
      }
      if (g < 0.0 && std::isfinite(lo)) {
        bound = lo;
        return std::max(v - (lo - tol), 0.0) / -g;
      }
      return kInf;
    };
    double theta_max = kInf, dummy = 0.0;
    for (std::size_t i = 0; i < m; ++i) theta_max = std::min(theta_max, limit(i, htol, dummy));
    int r = -1;
    double best_alpha = 0.0, theta = kInf, leave_bound = 0.0;
    if (theta_max < kInf)
      for (std::size_t i = 0; i < m; ++i) {
        double bound = 0.0;
        const double t = limit(i, 0.0, bound);
        if (t <= theta_max && std::abs(alpha[i]) > best_alpha) {
          best_alpha = std::abs(alpha[i]);
          r = static_cast<int>(i);
          theta = std::max(t, 0.0);
          leave_bound = bound;
        }
      }

    // The entering variable may reach its own other bound first: a flip.
    const double range = s.is_boxed(q) ? s.work_ub[qu] - s.work_lb[qu] : kInf;
    if (std::isfinite(range) && range <= theta) {
      const double step = dir * range;
      s.status[qu] = s.status[qu] == VarStatus::at_lower ? VarStatus::at_upper : VarStatus::at_lower;
      s.place_nonbasic(q);
      for (std::size_t i = 0; i < m; ++i) s.x[static_cast<std::size_t>(s.head[i])] -= step * alpha[i];
      ++s.iterations;
      ++s.primal_iterations;
      ++s.total_iterations;
      continue;
    }
    if (r < 0) return phase1 ? RunResult::numerical : RunResult::unbounded;

    const auto ru = static_cast<std::size_t>(r);
    const int p = s.head[ru];
    const double step = dir * theta;
    for (std::size_t i = 0; i < m; ++i) s.x[static_cast<std::size_t>(s.head[i])] -= step * alpha[i];
    s.x[qu] += step;
    const auto pu = static_cast<std::size_t>(p);
    s.x[pu] = leave_bound;
    const VarStatus leaving = leave_bound == s.work_lb[pu] ? VarStatus::at_lower : VarStatus::at_upper;
    // The dual simplex's weights stay exact across primal pivots (the
    // cleanup after the perturbation is followed by the next node's dual
    // simplex on the same basis).
    std::fill(rho.begin(), rho.end(), 0.0);
    rho[ru] = 1.0;
    s.factor.btran(rho);
    update_edge_weights(s, ru, alpha, rho, tau);
    s.pivot(r, q, alpha, leaving);
    ++s.iterations;
    ++s.primal_iterations;
    ++s.total_iterations;
  }
}

}  // namespace exsched::mip::detail
