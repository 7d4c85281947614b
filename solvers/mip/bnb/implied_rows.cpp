// After the root's fixings: the rows the root bounds imply leave the LP, and
// rows left with one unfixed column become bounds on it.
#include <algorithm>
#include <cmath>

#include "bnb/search.hpp"

namespace exsched::mip::detail {

int Search::drop_implied_rows() {
  const LpModel& m = lp_.model();
  // Work on copies of the bounds: nothing changes unless enough rows go.
  std::vector<double> lb(static_cast<std::size_t>(m.num_cols())), ub(lb.size());
  for (int j = 0; j < m.num_cols(); ++j) {
    lb[static_cast<std::size_t>(j)] = m.col_lb(j);
    ub[static_cast<std::size_t>(j)] = m.col_ub(j);
  }
  std::vector<int> tightened_cols;
  std::vector<char> drop(static_cast<std::size_t>(m.num_rows()), 0);
  for (int pass = 0; pass < 4; ++pass) {
    bool tightened = false;
    for (int i = 0; i < m.num_rows(); ++i) {
      if (drop[static_cast<std::size_t>(i)]) continue;
      // Activity range over the bounds (sums of finite or same-signed infinite terms).
      double lo = 0.0, hi = 0.0, fixed = 0.0, a = 0.0;
      int free_col = -1, nfree = 0;
      for (const Entry& e : m.row(i)) {
        const double l = lb[static_cast<std::size_t>(e.index)], u = ub[static_cast<std::size_t>(e.index)];
        if (l == u) {
          fixed += e.value * l;
        } else {
          ++nfree;
          free_col = e.index;
          a = e.value;
        }
        lo += e.value > 0.0 ? e.value * l : e.value * u;
        hi += e.value > 0.0 ? e.value * u : e.value * l;
      }
      const double rl = m.row_lb(i), ru = m.row_ub(i);
      const double scale = 1.0 + std::max(std::isfinite(rl) ? std::abs(rl) : 0.0, std::isfinite(ru) ? std::abs(ru) : 0.0);
      // Dropping asks for a margin far below the LP's tolerances; calling
      // the bounds contradictory asks for more than the LP and the
      // incumbent check accept (the LP solution itself satisfies the row
      // within its primal tolerance).
      const double tol = opt_.feasibility_tol * 1e-3 * scale;
      const double contradiction = opt_.feasibility_tol * 10.0 * scale;
      if (lo >= rl - tol && hi <= ru + tol) {
        drop[static_cast<std::size_t>(i)] = 1;
        continue;
      }
      if (nfree == 0) {
        if (lo < rl - contradiction || hi > ru + contradiction) return -1;  // every column fixed, and the row violated
        continue;                                                          // (within the tolerances: keep the row)
      }
      if (nfree > 1) continue;
      // rl <= fixed + a x <= ru.
      const auto k = static_cast<std::size_t>(free_col);
      double nl = a > 0.0 ? (rl - fixed) / a : (ru - fixed) / a;
      double nu = a > 0.0 ? (ru - fixed) / a : (rl - fixed) / a;
      if (model_.integer[k]) {
        nl = std::ceil(nl - opt_.integrality_tol);
        nu = std::floor(nu + opt_.integrality_tol);
      } else {
        // Round-off must not cut off what the row allows.
        const double slack = tol / std::max(1.0, std::abs(a));
        nl -= slack;
        nu += slack;
      }
      nl = std::max(nl, lb[k]);
      nu = std::min(nu, ub[k]);
      if (nl > nu + contradiction) return -1;
      if (nl > nu) {  // crossed within the tolerances: keep the row and the bounds
        continue;
      }
      lb[k] = nl;
      ub[k] = nu;
      tightened_cols.push_back(free_col);
      drop[static_cast<std::size_t>(i)] = 1;
      tightened = true;
    }
    if (!tightened) break;
  }
  std::vector<int> rows;
  for (int i = 0; i < m.num_rows(); ++i)
    if (drop[static_cast<std::size_t>(i)]) rows.push_back(i);
  // Removing rows costs a fresh factorisation and a re-solve: only worth it
  // when a good share of the LP goes.
  if (rows.empty() || static_cast<double>(rows.size()) < opt_.drop_implied_rows_share * m.num_rows()) return 0;
  for (int j : tightened_cols) {
    const auto k = static_cast<std::size_t>(j);
    root_lb_[k] = lb[k];
    root_ub_[k] = ub[k];
    lp_.set_col_bounds(j, lb[k], ub[k]);
  }
  lp_.remove_rows(rows);
  return static_cast<int>(rows.size());
}

}  // namespace exsched::mip::detail
