// Gomory mixed-integer cuts. See gomory.hpp and docs/mip.md.
//
// A tableau row of basic integer column j, with every nonbasic variable v
// written as its distance z'_v >= 0 from the bound it sits at
// (z_v = l_v + z'_v at the lower bound, u_v - z'_v at the upper), reads
//     x_j + sum_v a_v z'_v = beta,   f0 = beta - floor(beta) in (0, 1).
// GMI (Gomory 1960; Cornuejols 2008, "Valid inequalities for mixed integer
// linear programs", eq. 8):
//     sum_{v int} min(f_v / f0, (1 - f_v) / (1 - f0)) z'_v
//   + sum_{v cont} max(a_v / f0, -a_v / (1 - f0)) z'_v >= 1,
// f_v = a_v - floor(a_v); v is integer when z'_v takes integer values only
// (an integer column at an integer bound, or the slack of a row whose
// coefficients and columns are integer, at an integer bound).
#include "bnb/gomory.hpp"

#include "bnb/cut_util.hpp"

#include <algorithm>
#include <cmath>

namespace exsched::mip::detail {

namespace {

bool is_integer_value(double v) { return std::isfinite(v) && v == std::round(v); }

}  // namespace

void gomory_cuts(const MipModel& model, const LpSolver& lp, const GomoryOptions& opt, std::vector<Cut>& out) {
  const LpModel& M = lp.model();
  const int n = M.num_cols(), m = M.num_rows();
  const LpBasis basis = lp.basis();
  const std::vector<double> x(lp.x().begin(), lp.x().end());
  const std::vector<double> act(lp.row_activity().begin(), lp.row_activity().end());
  auto status = [&](int v) { return v < n ? basis.cols[static_cast<std::size_t>(v)] : basis.rows[static_cast<std::size_t>(v - n)]; };
  auto lower = [&](int v) { return v < n ? M.col_lb(v) : M.row_lb(v - n); };
  auto upper = [&](int v) { return v < n ? M.col_ub(v) : M.row_ub(v - n); };

  // Basic integer columns at fractional values, the most fractional first.
  std::vector<std::pair<double, int>> rows;
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!model.integer[k] || basis.cols[k] != VarStatus::basic) continue;
    const double f = x[k] - std::floor(x[k]);
    if (f < opt.min_fraction || f > 1.0 - opt.min_fraction) continue;
    rows.push_back({std::abs(f - 0.5), j});
  }
  if (rows.empty()) return;
  std::sort(rows.begin(), rows.end());
  if (static_cast<int>(rows.size()) > opt.max_cuts) rows.resize(static_cast<std::size_t>(std::max(opt.max_cuts, 0)));

  // Rows whose slack is integer valued: integer coefficients on integer columns.
  std::vector<char> integral_row(static_cast<std::size_t>(m), 1);
  for (int i = 0; i < m; ++i)
    for (const Entry& e : M.row(i))
      if (!model.integer[static_cast<std::size_t>(e.index)] || !is_integer_value(e.value)) {
        integral_row[static_cast<std::size_t>(i)] = 0;
        break;
      }
  std::vector<double> col_lb(static_cast<std::size_t>(n)), col_ub(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) col_lb[static_cast<std::size_t>(j)] = M.col_lb(j), col_ub[static_cast<std::size_t>(j)] = M.col_ub(j);
  const CutLimits limits{opt.max_dynamism, opt.min_efficacy, opt.max_support >= 0 ? opt.max_support : std::max(100, n / 2)};

  std::vector<double> row;
  ColumnAccumulator coef(n);

  for (const auto& [dist, j] : rows) {
    (void)dist;
    if (!lp.tableau_row(j, row)) return;
    // beta from the row itself (x_j = -sum_v alpha_v z_v over the nonbasic values).
    double beta = 0.0;
    bool usable = true;
    for (int v = 0; v < n + m && usable; ++v) {
      const double a = row[static_cast<std::size_t>(v)];
      if (a == 0.0) continue;
      const VarStatus st = status(v);
      if (st == VarStatus::at_zero) usable = std::abs(a) <= 1e-12;  // a free nonbasic: no GMI on this row
      beta -= a * (v < n ? x[static_cast<std::size_t>(v)] : act[static_cast<std::size_t>(v - n)]);
    }
    const auto ju = static_cast<std::size_t>(j);
    if (!usable || std::abs(beta - x[ju]) > 1e-6 * std::max(1.0, std::abs(x[ju]))) continue;
    const double f0 = beta - std::floor(beta);
    if (f0 < opt.min_fraction || f0 > 1.0 - opt.min_fraction) continue;

    // The cut sum pi_v z_v >= rhs on columns and slacks, slacks substituted.
    coef.clear();
    double rhs = 1.0;
    for (int v = 0; v < n + m; ++v) {
      const double alpha = row[static_cast<std::size_t>(v)];
      if (alpha == 0.0) continue;
      const VarStatus st = status(v);
      if (st != VarStatus::at_lower && st != VarStatus::at_upper) continue;  // (at_zero: alpha ~ 0, checked above)
      const double l = lower(v), u = upper(v);
      if (l == u) continue;  // fixed: z'_v = 0 for good
      const bool at_lower = st == VarStatus::at_lower;
      const double bound = at_lower ? l : u;
      const double a = at_lower ? alpha : -alpha;
      const bool integral = is_integer_value(bound) &&
                            (v < n ? model.integer[static_cast<std::size_t>(v)] != 0 : integral_row[static_cast<std::size_t>(v - n)] != 0);
      double c;
      if (integral) {
        const double fv = a - std::floor(a);
        c = fv <= f0 ? fv / f0 : (1.0 - fv) / (1.0 - f0);
      } else {
        c = a >= 0.0 ? a / f0 : -a / (1.0 - f0);
      }
      if (c == 0.0) continue;
      // z'_v = z_v - l (lower) or u - z_v (upper).
      const double pi = at_lower ? c : -c;
      rhs += at_lower ? c * l : -c * u;
      if (v < n) {
        coef.add(v, pi);
      } else {
        for (const Entry& e : M.row(v - n)) coef.add(e.index, pi * e.value);
      }
    }

    Cut cut;
    if (finish_cut(col_lb, col_ub, x, coef, rhs, limits, cut) > 0.0) out.push_back(std::move(cut));
  }
}

}  // namespace exsched::mip::detail
