#pragma once
// The state shared by the dual and the primal simplex: the model in the
// computational form  [A -I] (x, r) = 0  with bounds on x (columns) and on
// r = A x (rows), the basis, the values and reduced costs, the factorisation.
//
// Variables 0..n-1 are the columns, n..n+m-1 the row slacks r (their matrix
// column is -e_i, so the all-slack basis is -I). Every variable has bounds,
// possibly infinite; `work_lb`/`work_ub` are the bounds the current phase
// uses (the true ones except in the dual phase 1, which boxes them).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "exsched/mip/lp_model.hpp"
#include "exsched/mip/lp_solver.hpp"
#include "lp/basis_factor.hpp"

namespace exsched::mip::detail {

/// The status of a variable leaving the basis at value x: the bound of [lb, ub]
/// nearest x (at_lower when the upper bound is infinite; place_nonbasic()
/// corrects a status that names an infinite bound).
inline VarStatus nearest_bound_status(double x, double lb, double ub) {
  const bool upper = std::isfinite(ub) && (!std::isfinite(lb) || std::abs(x - ub) < std::abs(x - lb));
  return upper ? VarStatus::at_upper : VarStatus::at_lower;
}

/// Smallest dual steepest-edge weight kept (the true weights are >= 1 for
/// slack rows and stay well away from 0; this only guards round-off).
inline constexpr double kMinEdgeWeight = 1e-6;

/// How a simplex run (one phase) ended.
enum class RunResult { done, infeasible, unbounded, iteration_limit, time_limit, numerical, cutoff };

class SimplexState {
 public:
  SimplexState(const LpModel& model, const LpOptions& options);

  // --- dimensions and data -------------------------------------------------
  int n = 0;  // columns
  int m = 0;  // rows
  int total() const { return n + m; }
  LpModel model;
  LpOptions opt;
  std::vector<int> col_start;      // CSC copy of A
  std::vector<Entry> col_entries;
  // CSR copy of A without the columns whose true bounds fix them (lb == ub):
  // the pivot row needs no entry of a fixed column (it never enters the
  // basis; its reduced cost is recomputed when a solve ends). Rebuilt by
  // run_dual() when `active_rows_dirty` (rows or fixings changed).
  std::vector<int> active_row_start;
  std::vector<Entry> active_row_entries;
  bool active_rows_dirty = true;
  std::vector<double> lb, ub;      // true bounds, size n+m
  std::vector<double> work_lb, work_ub;
  std::vector<double> cost;        // true costs, size n+m (slacks 0)
  std::vector<double> work_cost;   // cost + perturbation + shifts

  // --- basis -----------------------------------------------------------------
  std::vector<VarStatus> status;  // size n+m
  std::vector<int> head;          // basis position -> variable
  std::vector<int> pos;           // variable -> basis position, -1 when nonbasic
  std::vector<double> x;          // values, size n+m
  std::vector<double> d;          // reduced costs for work_cost, 0 for basic
  std::vector<double> dse;        // dual steepest-edge weights per position
  BasisFactor factor;
  bool need_refactor = true;
  bool perturbed = false;

  // --- scratch of the dual simplex (kept between runs: no allocation per solve)
  struct DualScratch {
    std::vector<double> rho, alpha, tau, flipcol, row;  // row: size n+m, zero outside `touched`
    std::vector<char> mark;                            // size n+m, zero outside `touched`
    std::vector<int> flips, touched;
  } dual_scratch;

  // --- counters and limits ---------------------------------------------------
  std::int64_t iterations = 0;       // in the current solve() call
  std::int64_t primal_iterations = 0;  // of those, by the primal simplex
  std::int64_t total_iterations = 0;
  std::int64_t factorizations = 0;
  std::int64_t repairs = 0;          // install_basis calls that changed the wanted basis
  std::int64_t iteration_cap = -1;   // iterations allowed in this call, -1 none
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::mt19937_64 rng;

  // --- operations ------------------------------------------------------------
  bool is_fixed(int j) const { return work_lb[static_cast<std::size_t>(j)] == work_ub[static_cast<std::size_t>(j)]; }
  bool is_boxed(int j) const;
  /// v += scale * (column j of [A -I]).
  void add_column(int j, double scale, std::vector<double>& v) const;
  /// (column j of [A -I])^T v.
  double dot_column(int j, const std::vector<double>& v) const;
  SparseColumn column(int j) const;

  /// Sets x_j of a nonbasic variable from its status and work bounds, first
  /// correcting a status that names an infinite bound.
  void place_nonbasic(int j);
  /// Fresh LU of the basis in `head`; repairs a singular basis with slacks.
  /// Returns false only when no nonsingular basis could be made.
  bool refactor();
  /// Installs the basis given by `wanted` (one status per variable; missing
  /// entries are basic), factorises it and, when it has the wrong size or is
  /// singular, keeps an independent subset completed with slacks.
  /// `weights` (optional): dual steepest-edge weights of the wanted basic
  /// variables in increasing variable order (at most m); used when the basis
  /// is installed unrepaired, the rest (and a repaired basis) get 1.
  bool install_basis(std::vector<VarStatus> wanted, const std::vector<float>* weights = nullptr);
  /// The exact dual steepest-edge weights ||e_i' B^-1||^2 of positions
  /// [from, m) (one BTRAN each), when opt.exact_new_row_weights; needs a
  /// valid factorisation. Otherwise they stay as they are.
  void exact_weights_from(int from);
  /// Positions from here on hold rows whose weights are still to be computed
  /// (exact_weights_from after the next factorisation); -1: none.
  int weights_pending_from = -1;
  /// The weights of the basic variables in increasing variable order (the
  /// order install_basis() reads them in), leaving out the slacks of the rows
  /// flagged in `dropped` (size m) when given.
  std::vector<float> basic_weights(const std::vector<char>* dropped = nullptr) const;
  /// x_B = B^-1 (-N x_N).
  void compute_primal();
  /// d = work_cost - [A -I]^T y with y = B^-T work_cost_B.
  void compute_dual();
  /// Largest bound violation of a basic variable (work bounds).
  double max_primal_infeasibility() const;
  /// Makes the nonbasic reduced costs sign-correct: flips boxed variables to
  /// the other bound, and (when shift) shifts the costs of the others by the
  /// smallest amount. Returns the number of variables still dual infeasible.
  int repair_dual(bool shift);
  /// The CSR copy of the columns that are not fixed (see active_row_start).
  void build_active_rows();
  /// The pivot row alpha_r = rho^T [A -I] on the slacks and the columns that
  /// are not fixed, computed row-wise from the nonzeros of rho into `row`
  /// (size n+m, zero on entry); the indices it wrote are appended to
  /// `touched` (`mark` flags them, zero on entry). clear_row() restores the
  /// zeros. Needs a current build_active_rows().
  void pivot_row(const std::vector<double>& rho, std::vector<double>& row, std::vector<int>& touched,
                 std::vector<char>& mark) const;
  static void clear_row(std::vector<double>& row, std::vector<int>& touched, std::vector<char>& mark);
  /// Swaps variable q into basis position r (alpha = B^-1 a_q); the leaving
  /// variable gets `leaving_status`.
  void pivot(int r, int q, const std::vector<double>& alpha, VarStatus leaving_status);
  /// Checks limits every few iterations.
  bool time_is_up() const { return std::chrono::steady_clock::now() >= deadline; }
  bool iteration_cap_reached() const { return iteration_cap >= 0 && iterations >= iteration_cap; }
  /// The Lagrangian bound offset + sum_j min(d_j l_j, d_j u_j) over every
  /// variable, with d the reduced costs of the current duals y for the true
  /// costs: a valid lower bound on the LP (true costs, true bounds) for any
  /// y; -inf when an infinite bound meets a reduced cost of its sign. y is
  /// read off the slacks' reduced costs (slack i has column -e_i:
  /// d_i = work_cost_i + y_i); the columns fixed by their bounds, whose d the
  /// dual simplex does not update, contribute (cost_j - a_j' y) l_j from
  /// fixed_cost / fixed_rhs, computed once per solve.
  double lagrangian_bound();
  bool fixed_sums_valid = false;  // reset by every solve
  double fixed_cost = 0.0;        // sum over fixed columns of cost_j l_j
  std::vector<double> fixed_rhs;  // sum over fixed columns of a_j l_j
  double cutoff = kInf;        // run_dual returns cutoff once lagrangian_bound() > this
  bool cutoff_active = false;  // set by the driver around the dual simplex of phase 2
  double cutoff_bound = -kInf;  // the bound that stopped it

  /// Rebuilds the CSC copy and the per-variable arrays after rows changed.
  void rebuild_after_rows_changed();
  /// Installs the all-slack basis (columns at the bound nearest zero).
  void slack_basis();
  /// Objective with the true costs.
  double true_objective() const;
};

}  // namespace exsched::mip::detail
