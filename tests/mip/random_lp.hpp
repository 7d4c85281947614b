#pragma once
// Seeded random LPs of mixed shape for the LP-layer tests. Rows are built
// around a random point x0 within the column bounds, so the LP is feasible
// unless the flavour adds a contradiction; free and one-sided columns make
// some of them unbounded.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "exsched/mip/lp_model.hpp"

namespace exsched::mip::testing {

/// |a - b| within `rel` of the larger magnitude (at least 1): how the LP tests
/// compare objectives and values between solvers.
inline bool close_rel(double a, double b, double rel = 1e-7) {
  return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)});
}

enum class LpFlavour {
  general,     // mixed bounds, real data
  degenerate,  // small integer data, many rows tight at x0: heavy degeneracy
  infeasible,  // general plus a row that contradicts two others
  unbounded,   // general plus a column with a ray of decreasing cost
  boxed,       // every column boxed: always bounded (the B&B's case)
};

inline LpModel random_lp(std::uint64_t seed, int m, int n, double density, LpFlavour flavour) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  const bool degen = flavour == LpFlavour::degenerate;
  LpModel lp;
  std::vector<double> x0(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    double lb = 0, ub = kInf;
    const double kind = flavour == LpFlavour::boxed ? 0.0 : u01(rng);
    if (kind < 0.45) { lb = degen ? 0 : uni(-5, 5); ub = lb + (degen ? integer(1, 4) : uni(0.5, 10)); }
    else if (kind < 0.65) { lb = degen ? 0 : uni(-5, 5); }
    else if (kind < 0.75) { lb = -kInf; ub = degen ? integer(0, 3) : uni(-5, 5); }
    else if (kind < 0.82) { lb = -kInf; ub = kInf; }
    else if (kind < 0.88) { lb = ub = degen ? integer(0, 2) : uni(-3, 3); }
    else { lb = degen ? 0 : uni(-2, 0); ub = lb + (degen ? 1 : uni(0.1, 2)); }
    const double c = degen ? integer(-5, 5) : uni(-10, 10);
    lp.add_col(c, lb, ub);
    // x0 inside the bounds; at a bound for degenerate LPs.
    double v;
    if (std::isfinite(lb) && std::isfinite(ub)) v = degen ? (u01(rng) < 0.5 ? lb : ub) : uni(lb, ub);
    else if (std::isfinite(lb)) v = degen ? lb : lb + uni(0, 5);
    else if (std::isfinite(ub)) v = degen ? ub : ub - uni(0, 5);
    else v = degen ? 0 : uni(-5, 5);
    x0[static_cast<std::size_t>(j)] = v;
  }
  std::vector<std::vector<Entry>> rows;
  for (int i = 0; i < m; ++i) {
    std::vector<Entry> row;
    for (int j = 0; j < n; ++j)
      if (u01(rng) < density) row.push_back({j, degen ? static_cast<double>(integer(-2, 2)) : uni(-5, 5)});
    if (row.empty()) row.push_back({integer(0, n - 1), degen ? 1.0 : uni(0.5, 3)});
    double a0 = 0;
    for (const Entry& e : row) a0 += e.value * x0[static_cast<std::size_t>(e.index)];
    double lb, ub;
    const double kind = u01(rng);
    if (degen) {
      if (kind < 0.4) lb = ub = a0;
      else if (kind < 0.7) { lb = a0; ub = kInf; }
      else if (kind < 0.9) { lb = -kInf; ub = a0; }
      else { lb = a0 - integer(0, 2); ub = a0 + integer(0, 2); }
    } else {
      if (kind < 0.15) lb = ub = a0;
      else if (kind < 0.45) { lb = -kInf; ub = a0 + uni(0, 5); }
      else if (kind < 0.75) { lb = a0 - uni(0, 5); ub = kInf; }
      else if (kind < 0.95) { lb = a0 - uni(0, 5); ub = a0 + uni(0, 5); }
      else { lb = -kInf; ub = kInf; }
    }
    lp.add_row(lb, ub, row);
    rows.push_back(row);
  }
  if (flavour == LpFlavour::infeasible && m > 0) {
    // Two rows with finite upper bounds and their sum bounded below by more
    // than the sum of those bounds: no x satisfies the three.
    std::vector<int> with_ub;
    for (int i = 0; i < m; ++i)
      if (std::isfinite(lp.row_ub(i))) with_ub.push_back(i);
    if (with_ub.empty()) {
      lp.add_row(-kInf, 1.0, rows[0]);
      with_ub.push_back(lp.num_rows() - 1);
      rows.push_back(rows[0]);
    }
    const int a = with_ub[static_cast<std::size_t>(integer(0, static_cast<int>(with_ub.size()) - 1))];
    const int b = with_ub[static_cast<std::size_t>(integer(0, static_cast<int>(with_ub.size()) - 1))];
    std::vector<Entry> sum = rows[static_cast<std::size_t>(a)];
    sum.insert(sum.end(), rows[static_cast<std::size_t>(b)].begin(), rows[static_cast<std::size_t>(b)].end());
    lp.add_row(lp.row_ub(a) + lp.row_ub(b) + uni(0.5, 3), kInf, sum);
  }
  if (flavour == LpFlavour::unbounded) {
    // A column of cost -1 that only pushes rows in the direction they may go.
    const int j = lp.add_col(-1.0, 0.0, kInf);
    std::vector<std::pair<int, double>> adds;
    for (int i = 0; i < m; ++i) {
      if (u01(rng) > 0.3) continue;
      if (!std::isfinite(lp.row_ub(i))) adds.push_back({i, uni(0.5, 2)});
      else if (!std::isfinite(lp.row_lb(i))) adds.push_back({i, -uni(0.5, 2)});
    }
    // Rebuild those rows with the new column (rows are immutable once added).
    LpModel out;
    for (int c = 0; c < lp.num_cols(); ++c) out.add_col(lp.cost(c), lp.col_lb(c), lp.col_ub(c));
    for (int i = 0; i < lp.num_rows(); ++i) {
      std::vector<Entry> row(lp.row(i).begin(), lp.row(i).end());
      for (auto [ri, v] : adds)
        if (ri == i) row.push_back({j, v});
      out.add_row(lp.row_lb(i), lp.row_ub(i), row);
    }
    return out;
  }
  return lp;
}

}  // namespace exsched::mip::testing
