#pragma once
// The LP solver of the MIP stack: a bounded dual simplex with a primal simplex
// for the cases the dual cannot start or finish, warm-started from a basis
// after bound changes and added rows. docs/mip.md describes the algorithm.
//
// Contract:
//  - solve() never throws for a valid model; the outcome is an LpStatus.
//  - After `optimal`, x(), row_activity(), duals() and reduced_costs() hold a
//    basic solution that is primal feasible within primal_tol and dual
//    feasible within dual_tol for the *unperturbed* costs.
//  - After `infeasible` or `unbounded` the status is a proof up to the
//    tolerances (a dual resp. primal ray was found); values are not meaningful.
//  - The basis after any status is a valid starting point for the next solve.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "exsched/mip/lp_model.hpp"

namespace exsched::mip {

enum class LpStatus {
  optimal,
  infeasible,       // primal infeasible (dual unbounded or phase 1 stuck above zero)
  unbounded,        // primal feasible and a primal ray of decreasing cost exists
  iteration_limit,  // LpOptions::iteration_limit reached
  time_limit,       // the time limit of solve() expired
  numerical_error,  // the basis could not be kept nonsingular; rare, reported not hidden
  cutoff,           // the dual simplex proved the optimum above set_objective_cutoff(); objective()
                    // is that proof, a valid lower bound (the basis is a valid warm start)
};
const char* to_string(LpStatus s);

/// Status of one variable (column or row slack) in a basis.
enum class VarStatus : std::uint8_t {
  basic,
  at_lower,  // nonbasic at its lower bound (also: fixed)
  at_upper,  // nonbasic at its upper bound
  at_zero,   // nonbasic free variable, value 0
};

/// A basis: one status per column and per row (the row's slack). A basis with
/// fewer rows than the model is completed with basic slacks (rows added since).
/// `weights`, when not empty, are the dual steepest-edge weights of the basic
/// variables in increasing variable order (columns, then slacks): set_basis()
/// restores them when it installs the basis unchanged, so that a node's dual
/// simplex prices as well as its parent's did; the added rows' slacks get 1.
struct LpBasis {
  std::vector<VarStatus> cols;
  std::vector<VarStatus> rows;
  std::vector<float> weights;
};

enum class FactorKind {
  automatic,  // dense Eigen LU below LpOptions::dense_limit rows, KLU above
  dense,      // Eigen::PartialPivLU on the dense basis
  sparse,     // SuiteSparse KLU
};

/// Tolerances and limits. Defaults suit the scheduling models (coefficients
/// of order 1 to 1e4) and the random test LPs.
struct LpOptions {
  double primal_tol = 1e-7;       // a bound is violated when exceeded by more than this
  double dual_tol = 1e-7;         // a reduced cost of the wrong sign beyond this is infeasible
  double pivot_tol = 1e-7;        // smallest |pivot| the ratio tests accept
  double harris_primal_tol = 5e-9;  // Harris relaxation of the primal ratio test
  double harris_dual_tol = 5e-9;    // Harris relaxation of the dual ratio test
  int refactor_interval = 100;    // eta updates between two fresh LU factorisations
  int dense_limit = 16;           // FactorKind::automatic: dense LU below this many rows
  FactorKind factor = FactorKind::automatic;
  std::int64_t iteration_limit = -1;  // per solve() call; -1 none
  bool perturb = true;            // random cost perturbation against dual degeneracy
  bool devex_pricing = false;     // approximate (Devex-like) dual weights instead of steepest edge:
                                  // one FTRAN less per iteration, usually more iterations
  bool exact_new_row_weights = true;  // the steepest-edge weight of a row added to (or beyond a
                                      // stored) basis is computed, ||e_i' B^-1||^2 (one BTRAN per
                                      // row), instead of 1
  std::uint64_t seed = 1;         // of the perturbation (std::mt19937_64)
};

class LpSolver {
 public:
  explicit LpSolver(const LpModel& model, LpOptions options = {});
  ~LpSolver();
  LpSolver(LpSolver&&) noexcept;
  LpSolver& operator=(LpSolver&&) noexcept;
  LpSolver(const LpSolver&) = delete;
  LpSolver& operator=(const LpSolver&) = delete;

  /// The model as currently modified (bounds, added rows).
  const LpModel& model() const;
  int num_cols() const;
  int num_rows() const;

  /// Changes take effect at the next solve(); the basis is kept (warm start).
  void set_col_bounds(int j, double lb, double ub);
  void set_row_bounds(int i, double lb, double ub);
  /// Appends rows; their slacks enter the basis, so a dual feasible basis stays so.
  int add_row(double lb, double ub, std::span<const Entry> entries);
  /// One row for add_rows().
  struct Row {
    double lb, ub;
    std::span<const Entry> entries;
  };
  /// add_row() for several rows at once, with one update of the solver's copy
  /// of the matrix for all of them. Returns the index of the first.
  int add_rows(std::span<const Row> rows);
  /// Removes rows (indices in any order). The slack of a removed row that is
  /// nonbasic is first pivoted into the basis (the variable with the largest
  /// |alpha| leaves, a fixed one when nearly as large, at its nearest bound),
  /// so the basis of the kept rows is the old one less one variable per such
  /// row, square and nonsingular without any repair.
  void remove_rows(std::vector<int> rows);

  LpBasis basis() const;
  /// Installs a basis (sizes: num_cols, <= num_rows). Refactorised at the next
  /// solve; an invalid or singular basis is repaired with slacks.
  void set_basis(const LpBasis& b);
  /// Back to the all-slack basis.
  void reset_basis();

  /// Solves from the current basis. time_limit_s is wall clock for this call.
  LpStatus solve(double time_limit_s = kInf);
  /// Iterations allowed in each following solve() (-1: LpOptions::iteration_limit).
  void set_iteration_limit(std::int64_t limit);
  /// Following solve()s may stop with LpStatus::cutoff once the dual simplex
  /// proves the optimum to be above `c` (kInf: never). The proof is the
  /// Lagrangian bound sum_j min(d_j l_j, d_j u_j) of the current duals with
  /// the true costs (valid whatever the perturbation and shifts), checked
  /// every few iterations of the dual simplex after its phase 1.
  void set_objective_cutoff(double c);
  LpStatus status() const;

  /// Objective of the current basic solution (true costs, with the model offset).
  double objective() const;
  std::span<const double> x() const;             // column values
  std::span<const double> row_activity() const;  // A x
  std::span<const double> duals() const;         // y: reduced cost d = c - A^T y
  std::span<const double> reduced_costs() const;
  /// Row of the simplex tableau of basic column j: fills `row` (size
  /// num_cols + num_rows, indexed like the variables: columns, then row
  /// slacks r = A x) with alpha_v = e_p' B^-1 a_v for every nonbasic v and 0
  /// for the basic ones, so that x_j + sum_v alpha_v z_v = 0 in the form
  /// [A -I] (x, r) = 0. False (row untouched) when j is not basic or the
  /// factorisation is not current (call after a solve()).
  bool tableau_row(int j, std::vector<double>& row) const;
  /// Simplex iterations of the last solve() and in total.
  std::int64_t last_iterations() const;
  /// Of those, the primal simplex's (cleanup after the perturbation, unboundedness).
  std::int64_t last_primal_iterations() const;
  std::int64_t total_iterations() const;
  /// Fresh LU factorisations so far (diagnostics).
  std::int64_t factorizations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace exsched::mip
