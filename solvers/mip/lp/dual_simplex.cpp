// The bounded dual simplex (Koberstein 2005, "The dual simplex method,
// techniques for a fast and stable implementation", ch. 3 and 6): dual
// steepest-edge pricing, the bound-flipping ("long step") ratio test with
// Harris' tolerances, and cost shifting for the small dual infeasibilities.
#include <algorithm>
#include <cmath>

#include "lp/simplex_runs.hpp"

namespace exsched::mip::detail {

namespace {

struct Candidate {
  int j;
  double ratio;      // |d_j| / |alpha_j| with a wrong-sign d_j counted as 0
  double relaxed;    // (|d_j| + Harris tolerance) / |alpha_j|
  double abs_alpha;
  double range;      // ub - lb, infinite when the variable cannot flip
};

struct HeapKey {
  double ratio;
  int cand;  // index into the candidates
};

// Relative mismatch between the pivot computed from the row (btran) and from
// the column (ftran) above which the factorisation is refreshed.
constexpr double kPivotMismatch = 1e-7;

}  // namespace

RunResult run_dual(SimplexState& s) {
  const auto m = static_cast<std::size_t>(s.m);
  const auto N = static_cast<std::size_t>(s.total());
  auto& [rho, alpha, tau, flipcol, row, mark, flips, touched] = s.dual_scratch;
  SimplexState::clear_row(row, touched, mark);
  rho.resize(m);
  alpha.resize(m);
  tau.resize(m);
  flipcol.resize(m);
  row.resize(N, 0.0);
  mark.resize(N, 0);
  if (s.active_rows_dirty) s.build_active_rows();
  std::vector<Candidate> cands;
  std::vector<HeapKey> heap;
  int retries = 0;
  for (;;) {
    if (s.need_refactor) {
      if (!s.refactor()) return RunResult::numerical;
      s.compute_primal();
      s.compute_dual();
      s.repair_dual(true);
    }
    if (s.iteration_cap_reached()) return RunResult::iteration_limit;
    if (s.time_is_up()) return RunResult::time_limit;
    // The objective cutoff: a margin above the bound against the round-off
    // in the updated reduced costs.
    if (s.cutoff_active && s.iterations % 4 == 0) {
      const double b = s.lagrangian_bound();
      if (b > s.cutoff + 1e-7 * (1.0 + std::abs(s.cutoff))) {
        s.cutoff_bound = b;
        return RunResult::cutoff;
      }
    }

    // Pricing: the basic variable with the largest infeasibility^2 / weight.
    int r = -1;
    double best = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const auto k = static_cast<std::size_t>(s.head[i]);
      double infeas = 0.0;
      if (s.x[k] < s.work_lb[k] - s.opt.primal_tol) infeas = s.work_lb[k] - s.x[k];
      else if (s.x[k] > s.work_ub[k] + s.opt.primal_tol) infeas = s.x[k] - s.work_ub[k];
      if (infeas > 0.0 && infeas * infeas > best * s.dse[i]) {
        best = infeas * infeas / s.dse[i];
        r = static_cast<int>(i);
      }
    }
    if (r < 0) return RunResult::done;
    const auto ru = static_cast<std::size_t>(r);
    const int p = s.head[ru];
    const auto pu = static_cast<std::size_t>(p);
    const bool to_lower = s.x[pu] < s.work_lb[pu];
    const double target = to_lower ? s.work_lb[pu] : s.work_ub[pu];
    const double sigma = to_lower ? -1.0 : 1.0;

    std::fill(rho.begin(), rho.end(), 0.0);
    rho[ru] = 1.0;
    s.factor.btran(rho);
    SimplexState::clear_row(row, touched, mark);
    s.pivot_row(rho, row, touched, mark);

    // Candidates of the ratio test: nonbasic variables whose move in their
    // feasible direction reduces the infeasibility of row r.
    cands.clear();
    for (const int jj : touched) {
      // Cheapest tests first: the row value was just written, the status is a byte.
      const auto j = static_cast<std::size_t>(jj);
      const double a = row[j];
      if (std::abs(a) <= s.opt.pivot_tol) continue;
      const VarStatus st = s.status[j];
      if (st == VarStatus::basic) continue;
      double signed_d = 0.0;
      switch (st) {
        case VarStatus::at_lower:
          if (!(sigma * a > 0.0)) continue;
          signed_d = s.d[j];
          break;
        case VarStatus::at_upper:
          if (!(sigma * a < 0.0)) continue;
          signed_d = -s.d[j];
          break;
        default:  // free: moves either way, its reduced cost is (close to) zero
          break;
      }
      if (s.is_fixed(jj)) continue;
      const double aa = std::abs(a);
      const double sd = std::max(signed_d, 0.0);
      const double range = s.is_boxed(static_cast<int>(j)) ? s.work_ub[j] - s.work_lb[j] : kInf;
      cands.push_back({static_cast<int>(j), sd / aa, (sd + s.opt.harris_dual_tol) / aa, aa, range});
    }

    // Bound-flipping ratio test: pass breakpoints while the slope of the dual
    // objective (the remaining infeasibility of row r) stays positive; at the
    // last one, Harris' rule picks the largest |alpha| among the near-ties.
    double slope = std::abs(s.x[pu] - target);
    int q = -1;
    flips.clear();
    // Breakpoints in ratio order from a heap (only the ones passed are
    // popped): a boxed candidate is flipped while the slope stays above
    // primal_tol after it; the first that would end the slope stops the pass.
    // The heap holds (ratio, candidate) keys, small to move. Most
    // iterations flip nothing: when no candidate at the smallest ratio can
    // be flipped, the pass would stop at once, and the heap is not built.
    bool flip_possible = false;
    {
      double r0 = kInf;
      for (const Candidate& c : cands) r0 = std::min(r0, c.ratio);
      for (const Candidate& c : cands)
        flip_possible = flip_possible || (c.ratio == r0 && slope - c.abs_alpha * c.range > s.opt.primal_tol);
    }
    // Harris' two passes over the candidates not flipped: the relaxed bound,
    // then the largest |alpha| among the ratios within it. `at(k)` is the
    // k-th of `count` such candidates.
    auto harris = [&](std::size_t count, auto at) {
      double theta_max = kInf;
      for (std::size_t k = 0; k < count; ++k) theta_max = std::min(theta_max, at(k).relaxed);
      double best_alpha = 0.0;
      for (std::size_t k = 0; k < count; ++k) {
        const Candidate& c = at(k);
        if (c.ratio <= theta_max && c.abs_alpha > best_alpha) {
          best_alpha = c.abs_alpha;
          q = c.j;
        }
      }
    };
    if (!flip_possible) {
      harris(cands.size(), [&](std::size_t k) -> const Candidate& { return cands[k]; });
    } else {
      heap.clear();
      for (std::size_t k = 0; k < cands.size(); ++k) heap.push_back({cands[k].ratio, static_cast<int>(k)});
      auto later = [](const HeapKey& a, const HeapKey& b) { return a.ratio > b.ratio; };
      std::make_heap(heap.begin(), heap.end(), later);
      std::size_t live = heap.size();  // heap[0, live) is the heap; the rest were flipped
      bool stopped = false;
      while (live > 0) {
        const Candidate& c = cands[static_cast<std::size_t>(heap.front().cand)];
        if (slope - c.abs_alpha * c.range <= s.opt.primal_tol) {
          stopped = true;
          break;
        }
        slope -= c.abs_alpha * c.range;
        flips.push_back(c.j);
        std::pop_heap(heap.begin(), heap.begin() + static_cast<std::ptrdiff_t>(live), later);
        --live;
      }
      if (stopped)
        harris(live, [&](std::size_t k) -> const Candidate& { return cands[static_cast<std::size_t>(heap[k].cand)]; });
    }
    if (q < 0) {
      // Dual unbounded: row r cannot be made feasible. Confirm it on a fresh
      // factorisation before calling the LP infeasible.
      if (s.factor.num_updates() > 0 && retries < 2) {
        ++retries;
        s.need_refactor = true;
        continue;
      }
      return RunResult::infeasible;
    }
    const auto qu = static_cast<std::size_t>(q);

    std::fill(alpha.begin(), alpha.end(), 0.0);
    s.add_column(q, 1.0, alpha);
    s.factor.ftran(alpha);
    const double aq = alpha[ru];
    if (std::abs(aq - row[qu]) > kPivotMismatch * (1.0 + std::abs(aq)) || std::abs(aq) <= s.opt.pivot_tol * 1e-2) {
      if (s.factor.num_updates() > 0 && retries < 2) {
        ++retries;
        s.need_refactor = true;
        continue;
      }
    }
    retries = 0;

    // Flip the passed boxed variables and update x_B for them.
    if (!flips.empty()) {
      std::fill(flipcol.begin(), flipcol.end(), 0.0);
      for (int j : flips) {
        const auto ju = static_cast<std::size_t>(j);
        const double old = s.x[ju];
        s.status[ju] = s.status[ju] == VarStatus::at_lower ? VarStatus::at_upper : VarStatus::at_lower;
        s.place_nonbasic(j);
        s.add_column(j, s.x[ju] - old, flipcol);
      }
      s.factor.ftran(flipcol);
      for (std::size_t i = 0; i < m; ++i) s.x[static_cast<std::size_t>(s.head[i])] -= flipcol[i];
    }

    // Dual step. A wrong-sign d_q (admitted by Harris) is shifted to zero.
    const bool q_wrong = (s.status[qu] == VarStatus::at_lower && s.d[qu] < 0.0) ||
                         (s.status[qu] == VarStatus::at_upper && s.d[qu] > 0.0);
    if (q_wrong || s.status[qu] == VarStatus::at_zero) {
      s.work_cost[qu] -= s.d[qu];
      s.d[qu] = 0.0;
      s.perturbed = true;
    }
    const double theta_d = s.d[qu] / aq;
    if (theta_d != 0.0)
      for (const int jj : touched) {
        const auto j = static_cast<std::size_t>(jj);
        if (s.pos[j] < 0) s.d[j] -= theta_d * row[j];
      }
    s.d[qu] = 0.0;
    s.d[pu] = -theta_d;

    // Primal step: x_p goes exactly to its violated bound.
    const double theta_p = (s.x[pu] - target) / aq;
    for (std::size_t i = 0; i < m; ++i) s.x[static_cast<std::size_t>(s.head[i])] -= theta_p * alpha[i];
    s.x[qu] += theta_p;
    s.x[pu] = target;

    update_edge_weights(s, ru, alpha, rho, tau);

    s.pivot(r, q, alpha, to_lower ? VarStatus::at_lower : VarStatus::at_upper);
    ++s.iterations;
    ++s.total_iterations;
  }
}

void update_edge_weights(SimplexState& s, std::size_t ru, const std::vector<double>& alpha,
                         const std::vector<double>& rho, std::vector<double>& tau) {
  const std::size_t m = alpha.size();
  const double aq = alpha[ru];
  double wr = 0.0;
  for (double v : rho) wr += v * v;
  if (s.opt.devex_pricing) {
    for (std::size_t i = 0; i < m; ++i) {
      if (i == ru || alpha[i] == 0.0) continue;
      const double ratio = alpha[i] / aq;
      s.dse[i] = std::max(s.dse[i], ratio * ratio * wr);
    }
  } else {
    tau = rho;
    s.factor.ftran(tau);
    for (std::size_t i = 0; i < m; ++i) {
      if (i == ru || alpha[i] == 0.0) continue;
      const double ratio = alpha[i] / aq;
      s.dse[i] = std::max(s.dse[i] - 2.0 * ratio * tau[i] + ratio * ratio * wr, kMinEdgeWeight);
    }
  }
  s.dse[ru] = std::max(wr / (aq * aq), kMinEdgeWeight);
}

}  // namespace exsched::mip::detail
