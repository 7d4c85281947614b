// c-MIR cuts (bnb/mir.*): every cut they return is valid for every integer
// point of its model, checked exhaustively on small random mixed-integer sets
// shaped like the time-flow rows (continuous columns under variable upper
// bounds v <= u x, rows mixing them with integer columns), in a first round
// on the model's rows and in a second round that also aggregates the first
// round's cuts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "bnb/mir.hpp"
#include "exsched/mip/lp_solver.hpp"
#include "exsched/mip/mip_model.hpp"

namespace exsched::mip {
namespace {

MipModel random_mixed_set(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto pick = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  MipModel m;
  const int nb = pick(3, 6), nc = pick(2, 5);
  std::vector<int> ints, conts;
  for (int i = 0; i < nb; ++i) ints.push_back(m.add_col(-uni(1.0, 10.0), 0.0, 1.0, true));
  if (seed % 3 == 0) ints.push_back(m.add_col(-uni(1.0, 5.0), 0.0, 2.0, true));  // a general integer
  for (int j = 0; j < nc; ++j) conts.push_back(m.add_col(uni(-0.2, 0.2), 0.0, uni(5.0, 60.0), false));
  // Variable upper bounds v_j <= u x_k (most continuous columns have one).
  for (int v : conts)
    if (pick(0, 4) != 0) {
      const int k = ints[static_cast<std::size_t>(pick(0, nb - 1))];
      m.lp.add_row(-kInf, 0.0, {{v, 1.0}, {k, -std::floor(uni(3.0, m.lp.col_ub(v)))}});
    }
  // Arrival-like rows: sum in (v + a x) - sum out (v + e x) <= 0, and mixed
  // knapsack rows, some as equalities.
  const int rows = pick(2, 4);
  for (int r = 0; r < rows; ++r) {
    std::vector<Entry> row;
    for (int k : ints)
      if (pick(0, 2) != 0) row.push_back({k, pick(0, 1) ? std::round(uni(-20.0, 30.0)) : uni(-20.0, 30.0)});
    for (int v : conts)
      if (pick(0, 1)) row.push_back({v, pick(0, 1) ? 1.0 : -1.0});
    if (row.empty()) continue;
    const double rhs = std::round(uni(-5.0, 40.0));
    if (pick(0, 5) == 0) m.lp.add_row(rhs, rhs, row);
    else m.lp.add_row(-kInf, rhs, row);
  }
  // A budget on the integer columns keeps the LP optimum fractional.
  std::vector<Entry> budget;
  for (int k : ints) budget.push_back({k, std::round(uni(2.0, 9.0))});
  m.lp.add_row(-kInf, std::round(uni(6.0, 20.0)), budget);
  return m;
}

// Minimum of cut.entries . x over the model's points whose integer columns
// take `values` (kInf when there is none).
double min_over_fixing(const MipModel& m, const std::vector<int>& values, const Cut& cut) {
  LpModel lp = m.lp;
  for (int j = 0, q = 0; j < lp.num_cols(); ++j) {
    lp.set_cost(j, 0.0);
    if (m.integer[static_cast<std::size_t>(j)]) {
      const double v = values[static_cast<std::size_t>(q++)];
      lp.set_col_bounds(j, v, v);
    }
  }
  for (const Entry& e : cut.entries) lp.set_cost(e.index, lp.cost(e.index) + e.value);
  lp.set_offset(0.0);
  LpSolver s(lp);
  const LpStatus st = s.solve();
  if (st == LpStatus::infeasible) return kInf;
  EXPECT_EQ(st, LpStatus::optimal);
  return s.objective();
}

// Checks every cut against every integer point (the integer columns'
// values enumerated; the continuous ones minimised by an LP).
void expect_valid(const MipModel& m, const std::vector<Cut>& cuts) {
  std::vector<int> cols;
  for (int j = 0; j < m.lp.num_cols(); ++j)
    if (m.integer[static_cast<std::size_t>(j)]) cols.push_back(j);
  std::vector<int> values(cols.size(), 0);
  for (;;) {
    for (const Cut& c : cuts) {
      const double lo = min_over_fixing(m, values, c);
      EXPECT_GE(lo, c.lb - 1e-7 * std::max(1.0, std::abs(c.lb))) << "a c-MIR cut removes an integer point";
      if (std::isfinite(c.ub)) ADD_FAILURE() << "c-MIR cuts are written as lb <= a x";
    }
    std::size_t q = 0;
    while (q < cols.size() && values[q] == static_cast<int>(m.lp.col_ub(cols[q]))) values[q++] = 0;
    if (q == cols.size()) break;
    ++values[q];
  }
}

TEST(MirCuts, EveryCutKeepsEveryIntegerPoint) {
  int models_with_cuts = 0, cuts_total = 0, second_round = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const MipModel m = random_mixed_set(seed);
    LpSolver lp(m.lp);
    if (lp.solve() != LpStatus::optimal) continue;
    std::vector<double> x(lp.x().begin(), lp.x().end());
    detail::MirOptions o;
    o.min_efficacy = 1e-6;
    std::vector<Cut> cuts;
    std::vector<double> lb, ub;
    for (int j = 0; j < m.lp.num_cols(); ++j) lb.push_back(m.lp.col_lb(j)), ub.push_back(m.lp.col_ub(j));
    detail::mir_cuts(m, lp.model(), lb, ub, x, o, cuts);
    for (const Cut& c : cuts) EXPECT_GT(c.violation(x), 0.0) << "seed " << seed;
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_valid(m, cuts);
    if (cuts.empty()) continue;
    ++models_with_cuts;
    cuts_total += static_cast<int>(cuts.size());
    // Round 2 aggregates the round-1 cuts as rows too.
    std::vector<LpSolver::Row> rows;
    for (const Cut& c : cuts) rows.push_back({c.lb, c.ub, c.entries});
    lp.add_rows(rows);
    if (lp.solve() != LpStatus::optimal) continue;
    x.assign(lp.x().begin(), lp.x().end());
    std::vector<Cut> more;
    detail::mir_cuts(m, lp.model(), lb, ub, x, o, more);
    expect_valid(m, more);
    second_round += static_cast<int>(more.size());
  }
  // Not vacuous: most sets give cuts, and some second rounds do.
  EXPECT_GE(models_with_cuts, 40);
  EXPECT_GE(cuts_total, 80);
  EXPECT_GE(second_round, 10);
  std::printf("c-MIR: %d of 150 sets gave cuts, %d cuts, %d in second rounds\n", models_with_cuts, cuts_total,
              second_round);
}

// The variable bounds read from two-column rows.
TEST(MirCuts, VariableBoundsFromTwoColumnRows) {
  MipModel m;
  const int x = m.add_col(0.0, 0.0, 1.0, true), z = m.add_col(0.0, 0.0, 50.0, false);
  const int y = m.add_col(0.0, 0.0, 1.0, true);
  m.lp.add_row(-kInf, 0.0, {{z, 1.0}, {x, -40.0}});  // z <= 40 x
  m.lp.add_row(-kInf, -2.0, {{z, -2.0}, {y, 6.0}});  // z >= 3 y + 1
  m.lp.add_row(-kInf, 3.0, {{x, 1.0}, {y, 1.0}});    // two integers: no variable bound
  std::vector<char> rows;
  const auto vb = detail::variable_bounds(m, m.lp, &rows);
  ASSERT_EQ(vb[static_cast<std::size_t>(z)].size(), 2u);
  const detail::VarBound& up = vb[static_cast<std::size_t>(z)][0];
  EXPECT_TRUE(up.upper);
  EXPECT_EQ(up.col, x);
  EXPECT_DOUBLE_EQ(up.d, 40.0);
  EXPECT_DOUBLE_EQ(up.d0, 0.0);
  const detail::VarBound& lo = vb[static_cast<std::size_t>(z)][1];
  EXPECT_FALSE(lo.upper);
  EXPECT_EQ(lo.col, y);
  EXPECT_DOUBLE_EQ(lo.d, 3.0);
  EXPECT_DOUBLE_EQ(lo.d0, 1.0);
  EXPECT_EQ(rows, (std::vector<char>{1, 1, 0}));
}

}  // namespace
}  // namespace exsched::mip
