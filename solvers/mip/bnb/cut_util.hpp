#pragma once
// What every generic cut of the branch-and-bound shares (Gomory, c-MIR): the
// dense accumulator a cut is built in, and the last step that cleans and
// checks it.
#include <algorithm>
#include <cmath>
#include <vector>

#include "exsched/mip/branch_and_bound.hpp"
#include "exsched/mip/lp_model.hpp"

namespace exsched::mip::detail {

/// A dense vector over the columns with the list of the positions written.
struct ColumnAccumulator {
  std::vector<double> v;
  std::vector<char> mark;
  std::vector<int> touched;
  explicit ColumnAccumulator(int n) : v(static_cast<std::size_t>(n), 0.0), mark(static_cast<std::size_t>(n), 0) {}
  void add(int j, double a) {
    const auto k = static_cast<std::size_t>(j);
    if (!mark[k]) {
      mark[k] = 1;
      touched.push_back(j);
    }
    v[k] += a;
  }
  void clear() {
    for (int j : touched) {
      v[static_cast<std::size_t>(j)] = 0.0;
      mark[static_cast<std::size_t>(j)] = 0;
    }
    touched.clear();
  }
};

struct CutLimits {
  double max_dynamism = 1e6;   // largest / smallest |coefficient| kept
  double min_efficacy = 1e-5;  // violation / ||coefficients||_2
  int max_support = -1;        // nonzeros; -1: no limit
};

/// Turns sum_c coef[c] x_c >= rhs into `cut`: columns fixed by
/// the bounds lb, ub go to the right-hand side, coefficients below 1e-9 of the
/// largest are dropped with the right-hand side relaxed by their largest
/// contribution over the bounds (no finite bound: rejected). Rejects the cut
/// when it breaks a limit or x does not violate it enough; otherwise scales
/// it to largest coefficient 1 with a hair of slack for round-off and
/// returns its efficacy (0 when rejected).
inline double finish_cut(const std::vector<double>& lb, const std::vector<double>& ub, const std::vector<double>& x,
                         const ColumnAccumulator& coef, double rhs, const CutLimits& lim, Cut& cut) {
  cut.entries.clear();
  double maxabs = 0.0;
  for (int c : coef.touched) maxabs = std::max(maxabs, std::abs(coef.v[static_cast<std::size_t>(c)]));
  if (!(maxabs > 0.0) || !std::isfinite(maxabs)) return 0.0;
  double minabs = kInf, norm2 = 0.0, activity = 0.0;
  for (int c : coef.touched) {
    const auto k = static_cast<std::size_t>(c);
    const double pi = coef.v[k];
    if (pi == 0.0) continue;
    const double l = lb[k], u = ub[k];
    if (l == u) {
      rhs -= pi * l;
      continue;
    }
    if (std::abs(pi) < 1e-9 * maxabs) {
      const double worst = pi > 0.0 ? u : l;  // pi x <= pi * worst
      if (!std::isfinite(worst)) return 0.0;
      rhs -= pi * worst;
      continue;
    }
    cut.entries.push_back({c, pi});
    minabs = std::min(minabs, std::abs(pi));
    norm2 += pi * pi;
    activity += pi * x[k];
  }
  if (cut.entries.empty() || !std::isfinite(rhs)) return 0.0;
  if (lim.max_support >= 0 && static_cast<int>(cut.entries.size()) > lim.max_support) return 0.0;
  if (maxabs / minabs > lim.max_dynamism) return 0.0;
  const double efficacy = (rhs - activity) / std::sqrt(norm2);
  if (!(efficacy >= lim.min_efficacy)) return 0.0;
  for (Entry& e : cut.entries) e.value /= maxabs;
  rhs /= maxabs;
  cut.lb = rhs - 1e-9 * std::max(1.0, std::abs(rhs));
  cut.ub = kInf;
  return efficacy;
}

}  // namespace exsched::mip::detail
