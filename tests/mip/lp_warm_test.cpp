// Warm starts: after bound changes, added rows, removed rows and an installed
// basis, the re-solve agrees with a cold solve of the modified LP (and GLPK).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "exsched/mip/lp_solver.hpp"
#include "exsched/mip/reference.hpp"
#include "lp/simplex_runs.hpp"
#include "lp/simplex_state.hpp"
#include "random_lp.hpp"

namespace exsched::mip {
namespace {

using testing::LpFlavour;
using testing::random_lp;

using testing::close_rel;

// Solves `lp` cold in a fresh solver and with GLPK; the two must agree, and
// `warm` (already solved) must agree with them.
void expect_same_as_cold(const LpSolver& warm, LpStatus warm_status, const std::string& what) {
  const LpModel& lp = warm.model();
  LpSolver cold(lp);
  const LpStatus cs = cold.solve();
  const MipResult g = glpk_solve_lp(lp);
  SCOPED_TRACE(what);
  ASSERT_EQ(std::string(to_string(warm_status)), to_string(cs));
  if (cs == LpStatus::optimal) {
    ASSERT_EQ(g.status, MipStatus::optimal);
    EXPECT_TRUE(close_rel(warm.objective(), cold.objective())) << warm.objective() << " vs " << cold.objective();
    EXPECT_TRUE(close_rel(warm.objective(), g.objective)) << warm.objective() << " vs GLPK " << g.objective;
    std::vector<double> x(warm.x().begin(), warm.x().end());
    EXPECT_LE(lp.max_violation(x), 1e-6);
  } else if (cs == LpStatus::infeasible) {
    EXPECT_EQ(g.status, MipStatus::infeasible);
  }
}

// Branching-like bound changes on boxed LPs, as the branch-and-bound makes them.
TEST(LpWarm, BoundChangesAgreeWithColdSolves) {
  int warm_iters = 0, cold_iters = 0, checked = 0;
  for (int k = 0; k < 60; ++k) {
    std::mt19937_64 rng(300 + static_cast<std::uint64_t>(k));
    const int m = 5 + k % 40, n = 5 + (k * 7) % 60;
    const LpModel lp = random_lp(900 + static_cast<std::uint64_t>(k), m, n, 0.3,
                                 k % 2 ? LpFlavour::boxed : LpFlavour::degenerate);
    LpSolver s(lp);
    if (s.solve() != LpStatus::optimal) continue;
    for (int step = 0; step < 4; ++step) {
      const int j = std::uniform_int_distribution<int>(0, s.num_cols() - 1)(rng);
      const double lb = s.model().col_lb(j), ub = s.model().col_ub(j), v = s.x()[static_cast<std::size_t>(j)];
      if (!std::isfinite(lb) || !std::isfinite(ub) || lb == ub) continue;
      // Cut the current value off from one side, as a branch would.
      const double mid = std::clamp(v, lb, ub);
      if (rng() % 2) s.set_col_bounds(j, lb, std::max(lb, mid - 0.25 * (ub - lb)));
      else s.set_col_bounds(j, std::min(ub, mid + 0.25 * (ub - lb)), ub);
      const LpStatus st = s.solve();
      warm_iters += static_cast<int>(s.last_iterations());
      LpSolver cold(s.model());
      cold.solve();
      cold_iters += static_cast<int>(cold.last_iterations());
      expect_same_as_cold(s, st, std::string("bounds case ").append(std::to_string(k)) + std::string(" step ").append(std::to_string(step)));
      ++checked;
      if (st != LpStatus::optimal) break;
    }
  }
  EXPECT_GE(checked, 100);
  // The point of warm starts: far fewer iterations than starting over.
  EXPECT_LT(warm_iters, cold_iters);
}

// A random row over about one in `one_in` of the columns, coefficients in
// [-3, 3]; `act` gets its activity at the solver's current x.
std::vector<Entry> random_row(std::mt19937_64& rng, const LpSolver& s, unsigned one_in, double& act) {
  std::vector<Entry> row;
  act = 0.0;
  for (int j = 0; j < s.num_cols(); ++j)
    if (rng() % one_in == 0) {
      const double a = std::uniform_real_distribution<double>(-3, 3)(rng);
      row.push_back({j, a});
      act += a * s.x()[static_cast<std::size_t>(j)];
    }
  return row;
}

// Rows cutting off the current optimum, as cut separation adds them; then
// removing them again returns the original optimum.
TEST(LpWarm, AddedAndRemovedRowsAgreeWithColdSolves) {
  int checked = 0;
  for (int k = 0; k < 50; ++k) {
    std::mt19937_64 rng(700 + static_cast<std::uint64_t>(k));
    const LpModel lp = random_lp(1700 + static_cast<std::uint64_t>(k), 4 + k % 30, 6 + k % 45, 0.35,
                                 k % 3 ? LpFlavour::boxed : LpFlavour::general);
    LpSolver s(lp);
    if (s.solve() != LpStatus::optimal) continue;
    const double original = s.objective();
    const int rows0 = s.num_rows();
    for (int c = 0; c < 3; ++c) {
      double act = 0.0;
      const std::vector<Entry> row = random_row(rng, s, 3, act);
      if (row.empty()) continue;
      s.add_row(-kInf, act - 0.5, row);
      const LpStatus st = s.solve();
      expect_same_as_cold(s, st, std::string("rows case ").append(std::to_string(k)) + std::string(" cut ").append(std::to_string(c)));
      ++checked;
      if (st != LpStatus::optimal) break;
    }
    std::vector<int> added;
    for (int i = rows0; i < s.num_rows(); ++i) added.push_back(i);
    s.remove_rows(added);
    ASSERT_EQ(s.num_rows(), rows0);
    ASSERT_EQ(s.solve(), LpStatus::optimal);
    EXPECT_TRUE(close_rel(s.objective(), original));
  }
  EXPECT_GE(checked, 60);
}

// Removing rows that are active at the optimum (slacks nonbasic), as the
// branch-and-bound's root drops rows its bounds imply: each such slack is
// pivoted into the basis first, so exactly one basic variable per removed
// active row leaves the basis and the rest of the basis is kept; the
// re-solve agrees with a cold solve and GLPK.
TEST(LpWarm, RemovedActiveRowsKeepTheRestOfTheBasis) {
  int checked = 0;
  for (int k = 0; k < 40; ++k) {
    std::mt19937_64 rng(4100 + static_cast<std::uint64_t>(k));
    const LpModel lp = random_lp(4200 + static_cast<std::uint64_t>(k), 8 + k % 30, 10 + k % 40, 0.3,
                                 k % 2 ? LpFlavour::boxed : LpFlavour::degenerate);
    LpSolver s(lp);
    if (s.solve() != LpStatus::optimal) continue;
    const LpBasis before = s.basis();
    std::vector<int> drop;
    int active = 0;
    for (int i = 0; i < s.num_rows(); ++i) {
      const bool is_active = before.rows[static_cast<std::size_t>(i)] != VarStatus::basic;
      if (rng() % 3 == 0 || (is_active && rng() % 2 == 0)) {
        drop.push_back(i);
        active += is_active ? 1 : 0;
      }
    }
    if (active == 0 || static_cast<int>(drop.size()) == s.num_rows()) continue;
    s.remove_rows(drop);
    const LpBasis after = s.basis();
    int basic = 0, left = 0;
    for (std::size_t j = 0; j < after.cols.size(); ++j) {
      basic += after.cols[j] == VarStatus::basic ? 1 : 0;
      left += before.cols[j] == VarStatus::basic && after.cols[j] != VarStatus::basic ? 1 : 0;
    }
    for (VarStatus v : after.rows) basic += v == VarStatus::basic ? 1 : 0;
    EXPECT_EQ(basic, s.num_rows()) << "case " << k;
    EXPECT_LE(left, active) << "case " << k;
    // Unnamed rows stay unnamed: their default names follow the new indices.
    for (int i = 0; i < s.num_rows(); ++i) ASSERT_EQ(s.model().row_name(i), std::string("r").append(std::to_string(i)));
    const LpStatus st = s.solve();
    expect_same_as_cold(s, st, std::string("removed active rows, case ").append(std::to_string(k)));
    ++checked;
  }
  EXPECT_GE(checked, 25);
}

// An optimal basis installed into a fresh solver needs no iterations, and a
// basis of the wrong shape or a singular one is repaired, not trusted.
TEST(LpWarm, InstalledBasisIsReusedOrRepaired) {
  for (int k = 0; k < 30; ++k) {
    const LpModel lp = random_lp(2500 + static_cast<std::uint64_t>(k), 10 + k, 15 + k, 0.3, LpFlavour::boxed);
    LpSolver a(lp);
    ASSERT_EQ(a.solve(), LpStatus::optimal);
    LpOptions no_perturb;
    no_perturb.perturb = false;
    LpSolver b(lp, no_perturb);
    b.set_basis(a.basis());
    ASSERT_EQ(b.solve(), LpStatus::optimal);
    EXPECT_EQ(b.last_iterations(), 0);
    EXPECT_TRUE(close_rel(a.objective(), b.objective()));
    // Every column basic: too many; the solver keeps an independent subset.
    LpBasis all = a.basis();
    std::fill(all.cols.begin(), all.cols.end(), VarStatus::basic);
    LpSolver c(lp);
    c.set_basis(all);
    ASSERT_EQ(c.solve(), LpStatus::optimal);
    EXPECT_TRUE(close_rel(a.objective(), c.objective()));
  }
}

// The dual steepest-edge weight of basis position i is ||e_i^T B^-1||^2.
// Starting from the slack basis (where every weight is 1, exactly), both
// simplex loops keep them exact: the primal phases (which the cleanup after
// the perturbation runs) as well as the dual simplex after a bound change.
double worst_weight_error(detail::SimplexState& s) {
  double worst = 0.0;
  std::vector<double> rho(static_cast<std::size_t>(s.m));
  for (int i = 0; i < s.m; ++i) {
    std::fill(rho.begin(), rho.end(), 0.0);
    rho[static_cast<std::size_t>(i)] = 1.0;
    s.factor.btran(rho);
    double w = 0.0;
    for (double v : rho) w += v * v;
    worst = std::max(worst, std::abs(w - s.dse[static_cast<std::size_t>(i)]) / std::max(1.0, w));
  }
  return worst;
}

TEST(LpWarm, EdgeWeightsStayExactThroughBothSimplexLoops) {
  int primal_pivots = 0, dual_pivots = 0;  // iterations (a primal one may be a bound flip)
  for (int k = 0; k < 30; ++k) {
    const LpModel lp = random_lp(3100 + static_cast<std::uint64_t>(k), 12 + k, 18 + k, 0.3, LpFlavour::boxed);
    LpOptions opt;
    detail::SimplexState s(lp, opt);
    ASSERT_TRUE(s.refactor());
    s.compute_primal();
    ASSERT_EQ(detail::run_primal(s, true), detail::RunResult::done);
    ASSERT_EQ(detail::run_primal(s, false), detail::RunResult::done);
    primal_pivots += static_cast<int>(s.iterations);
    EXPECT_LE(worst_weight_error(s), 1e-8) << "after the primal simplex, LP " << k;
    // Push the basic column farthest from its bounds out of them: the dual
    // simplex (from the optimal, so dual feasible, basis) restores feasibility.
    int pick = -1;
    for (int j = 0; j < s.n; ++j)
      if (s.pos[static_cast<std::size_t>(j)] >= 0 && s.ub[static_cast<std::size_t>(j)] - s.lb[static_cast<std::size_t>(j)] > 0.5) pick = j;
    if (pick < 0) continue;
    const auto pk = static_cast<std::size_t>(pick);
    const double mid = 0.5 * (s.lb[pk] + s.ub[pk]);
    if (s.x[pk] > mid) s.ub[pk] = s.work_ub[pk] = mid; else s.lb[pk] = s.work_lb[pk] = mid;
    s.compute_dual();
    const auto before = s.iterations;
    const detail::RunResult r = detail::run_dual(s);
    ASSERT_TRUE(r == detail::RunResult::done || r == detail::RunResult::infeasible);
    dual_pivots += static_cast<int>(s.iterations - before);
    EXPECT_LE(worst_weight_error(s), 1e-8) << "after the dual simplex, LP " << k;
  }
  EXPECT_GE(primal_pivots, 100);
  EXPECT_GE(dual_pivots, 10);
}

// A stored basis carries its weights: installing it unchanged restores them.
TEST(LpWarm, InstalledBasisKeepsItsEdgeWeights) {
  for (int k = 0; k < 20; ++k) {
    const LpModel lp = random_lp(3300 + static_cast<std::uint64_t>(k), 10 + k, 15 + k, 0.3, LpFlavour::boxed);
    LpSolver a(lp);
    ASSERT_EQ(a.solve(), LpStatus::optimal);
    const LpBasis b = a.basis();
    ASSERT_EQ(static_cast<int>(b.weights.size()), lp.num_rows());
    int not_one = 0;
    for (float w : b.weights) not_one += w != 1.0f;
    LpSolver c(lp);
    c.set_basis(b);
    EXPECT_EQ(c.basis().weights, b.weights);
    ASSERT_EQ(c.solve(), LpStatus::optimal);
    EXPECT_TRUE(close_rel(a.objective(), c.objective()));
    if (k == 19) {
      EXPECT_GT(not_one, 0);  // the weights are not the slack basis' all-ones
    }
  }
}

// The exact weights ||e_i' B^-1||^2 of a basis, one per basic variable in
// increasing variable order (the order of LpBasis::weights), from a dense
// inverse of the basis matrix (structural columns of the model, unit
// columns for the basic slacks; a column's sign does not change the norms).
std::vector<double> dense_weights(const LpModel& lp, const LpBasis& b) {
  const int m = lp.num_rows(), n = lp.num_cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i)
    for (const Entry& e : lp.row(i)) A(i, e.index) = e.value;
  Eigen::MatrixXd B(m, m);
  int k = 0;
  for (int j = 0; j < n; ++j)
    if (b.cols[static_cast<std::size_t>(j)] == VarStatus::basic) B.col(k++) = A.col(j);
  for (int i = 0; i < m; ++i)
    if (static_cast<std::size_t>(i) >= b.rows.size() || b.rows[static_cast<std::size_t>(i)] == VarStatus::basic)
      B.col(k++) = Eigen::VectorXd::Unit(m, i);
  EXPECT_EQ(k, m);
  const Eigen::MatrixXd inv = B.fullPivLu().inverse();
  std::vector<double> w;
  for (int r = 0; r < m; ++r) w.push_back(inv.row(r).squaredNorm());
  return w;
}

double worst_relative_error(const std::vector<float>& got, const std::vector<double>& want) {
  EXPECT_EQ(got.size(), want.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(got.size(), want.size()); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(got[i]) - want[i]) / std::max(1.0, want[i]));
  return worst;
}

// Rows added to a solved LP (cuts through its optimum, several at once)
// get their exact steepest-edge weights, 1 + ||B^-T a_B||^2 for a new row a
// whose slack enters the basis, not 1: checked after the re-solve against
// a dense inverse, and for a stored basis of the smaller LP installed into
// the larger one (the rows beyond it). Both the bordered factorisation and
// a fresh one (more rows than the border takes) are covered; so is
// removing the rows again, binding ones included. With the option off the
// same check fails (the weights of the new rows stay 1).
TEST(LpWarm, AddedRowsGetExactEdgeWeights) {
  int checked = 0, removed_binding = 0;
  double worst_off = 0.0;
  for (int k = 0; k < 30; ++k) {
    for (const bool exact : {true, false}) {
      std::mt19937_64 rng(900 + static_cast<std::uint64_t>(k));
      const LpModel lp = random_lp(3500 + static_cast<std::uint64_t>(k), 10 + k, 15 + k, 0.3, LpFlavour::boxed);
      LpOptions opt;
      opt.exact_new_row_weights = exact;
      LpSolver s(lp, opt);
      if (s.solve() != LpStatus::optimal) continue;
      const LpBasis before = s.basis();
      // 3 rows (a border) or 20 (beyond kMaxBorderRows = 16: refactorised).
      const int count = k % 2 ? 3 : 20;
      std::vector<std::vector<Entry>> entries;
      std::vector<double> ubs;
      for (int c = 0; c < count; ++c) {
        double act = 0.0;
        std::vector<Entry> row = random_row(rng, s, 2, act);
        if (row.empty()) continue;
        entries.push_back(std::move(row));
        ubs.push_back(act + (c % 4 == 0 ? -0.5 : 5.0));  // a quarter of them cut the optimum off
      }
      std::vector<LpSolver::Row> rows;
      for (std::size_t c = 0; c < entries.size(); ++c) rows.push_back({-kInf, ubs[c], entries[c]});
      s.add_rows(rows);
      LpSolver installed(s.model(), opt);
      installed.set_basis(before);
      const double e_installed = worst_relative_error(installed.basis().weights, dense_weights(s.model(), installed.basis()));
      if (s.solve() != LpStatus::optimal) continue;
      const double e_solved = worst_relative_error(s.basis().weights, dense_weights(s.model(), s.basis()));
      // Removing the rows again, the binding ones too (their slacks are
      // pivoted in first, which the weights must follow).
      std::vector<int> added;
      int binding = 0;
      for (int i = lp.num_rows(); i < s.num_rows(); ++i) {
        added.push_back(i);
        binding += s.basis().rows[static_cast<std::size_t>(i)] != VarStatus::basic;
      }
      s.remove_rows(added);
      const double e_removed = worst_relative_error(s.basis().weights, dense_weights(s.model(), s.basis()));
      if (exact) {
        EXPECT_LE(e_installed, 1e-4) << "installed basis, LP " << k;
        EXPECT_LE(e_solved, 1e-4) << "after the re-solve, LP " << k;
        EXPECT_LE(e_removed, 1e-4) << "after removing " << binding << " binding rows, LP " << k;
        ++checked;
        removed_binding += binding > 0;
      } else {
        worst_off = std::max({worst_off, e_installed, e_solved});
      }
    }
  }
  EXPECT_GE(checked, 20);
  EXPECT_GE(removed_binding, 5);
  EXPECT_GT(worst_off, 0.1);  // the check sees the weights of 1
}

// The objective cutoff: a re-solve after a bound change stops with status
// cutoff when its optimum lies above the cutoff, and the bound it reports
// lies between the cutoff and the true optimum (a valid proof); with the
// cutoff above the optimum the solve ends optimal at the same value.
TEST(LpWarm, ObjectiveCutoffStopsWithAValidBound) {
  int cut = 0, solved = 0;
  for (int k = 0; k < 60; ++k) {
    const LpModel lp = random_lp(3700 + static_cast<std::uint64_t>(k), 12 + k % 30, 18 + k % 40, 0.3, LpFlavour::boxed);
    LpSolver a(lp);
    if (a.solve() != LpStatus::optimal) continue;
    // Push the basic column farthest inside its bounds to one end (as a branching would).
    int pick = -1;
    double far = 0.0;
    for (int j = 0; j < lp.num_cols(); ++j) {
      const double x = a.x()[static_cast<std::size_t>(j)], l = lp.col_lb(j), u = lp.col_ub(j);
      if (std::min(x - l, u - x) > far) far = std::min(x - l, u - x), pick = j;
    }
    if (pick < 0) continue;
    const double xp = a.x()[static_cast<std::size_t>(pick)];
    const double nl = xp - lp.col_lb(pick) < lp.col_ub(pick) - xp ? lp.col_ub(pick) : lp.col_lb(pick);
    LpModel child = lp;
    child.set_col_bounds(pick, nl, nl);
    LpSolver ref(child);
    if (ref.solve() != LpStatus::optimal) continue;
    const double z = ref.objective(), z0 = a.objective();
    if (!(z > z0 + 1e-3)) continue;
    for (const bool below : {true, false}) {
      LpSolver s(lp);
      ASSERT_EQ(s.solve(), LpStatus::optimal);
      s.set_col_bounds(pick, nl, nl);
      const double c = below ? z0 + 0.25 * (z - z0) : z + 1e-3 * (1.0 + std::abs(z));
      s.set_objective_cutoff(c);
      const LpStatus st = s.solve();
      if (below && st == LpStatus::cutoff) {
        EXPECT_GT(s.objective(), c) << "LP " << k;
        EXPECT_LE(s.objective(), z + 1e-7 * (1.0 + std::abs(z))) << "LP " << k << ": the bound exceeds the optimum";
        ++cut;
      } else {
        ASSERT_EQ(st, LpStatus::optimal) << "LP " << k << (below ? " (cutoff below)" : " (cutoff above)");
        EXPECT_TRUE(close_rel(s.objective(), z)) << "LP " << k;
        solved += !below;
      }
    }
  }
  EXPECT_GE(cut, 10);
  EXPECT_GE(solved, 10);
}

}  // namespace
}  // namespace exsched::mip
