// The LP driver: chooses the phases. From the current basis,
//  1. make the reduced costs sign-correct by flipping boxed variables;
//     if some cannot be fixed that way, run the dual phase 1 (the dual
//     simplex on the auxiliary problem with boxed bounds, Koberstein ch. 4.4);
//  2. perturb the costs slightly and run the dual simplex (phase 2);
//  3. restore the true costs; when that leaves dual infeasibilities, the
//     primal simplex finishes from the primal feasible basis.
// An LP whose start cannot be made dual feasible goes to the primal simplex
// (phase 1, then 2), which also tells infeasible from unbounded.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "exsched/mip/lp_solver.hpp"
#include "lp/simplex_runs.hpp"
#include "lp/simplex_state.hpp"

namespace exsched::mip {

using detail::RunResult;
using detail::SimplexState;

const char* to_string(LpStatus s) {
  switch (s) {
    case LpStatus::optimal: return "optimal";
    case LpStatus::infeasible: return "infeasible";
    case LpStatus::unbounded: return "unbounded";
    case LpStatus::iteration_limit: return "iteration_limit";
    case LpStatus::time_limit: return "time_limit";
    case LpStatus::numerical_error: return "numerical_error";
    case LpStatus::cutoff: return "cutoff";
  }
  return "?";
}

namespace {

// Relative size of the random cost perturbation (HiGHS uses the same order).
constexpr double kPerturbation = 5e-7;
// Rounds of dual -> primal -> dual before the driver gives up on a basis that
// keeps losing feasibility to round-off.
constexpr int kMaxRounds = 6;
// The final check of a solve refactorises first when this many updates are
// in the eta file (below, the updated factors are accurate enough).
constexpr int kVerifyRefactorUpdates = 30;
// Rows added to the LP are bordered onto its factorisation (no fresh LU)
// while there are at most this many, or half the LP's rows.
constexpr int kMaxBorderRows = 16;

LpStatus from_run(RunResult r) {
  switch (r) {
    case RunResult::infeasible: return LpStatus::infeasible;
    case RunResult::unbounded: return LpStatus::unbounded;
    case RunResult::iteration_limit: return LpStatus::iteration_limit;
    case RunResult::time_limit: return LpStatus::time_limit;
    case RunResult::cutoff: return LpStatus::cutoff;
    default: return LpStatus::numerical_error;
  }
}

void perturb_costs(SimplexState& s) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int j = 0; j < s.n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (s.is_fixed(j)) continue;
    const double mag = kPerturbation * (1.0 + std::abs(s.cost[k])) * (1.0 + u(s.rng));
    double dir = 0.0;
    const bool has_lb = std::isfinite(s.work_lb[k]), has_ub = std::isfinite(s.work_ub[k]);
    switch (s.status[k]) {
      case VarStatus::at_lower: dir = 1.0; break;
      case VarStatus::at_upper: dir = -1.0; break;
      case VarStatus::basic: dir = has_lb ? 1.0 : has_ub ? -1.0 : 0.0; break;
      case VarStatus::at_zero: dir = 0.0; break;
    }
    s.work_cost[k] = s.cost[k] + dir * mag;
  }
  s.perturbed = true;
}

// The dual phase 1: boxes every variable (free -> [-1,1], lower only ->
// [0,1], upper only -> [-1,0], boxed -> [0,0]) so that any basis is dual
// feasible after flips, runs the dual simplex, and restores the bounds.
// Returns the run result; `feasible` tells whether the basis reached is dual
// feasible for the true bounds.
RunResult dual_phase1(SimplexState& s, bool& feasible) {
  for (int j = 0; j < s.total(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    const bool has_lb = std::isfinite(s.lb[k]), has_ub = std::isfinite(s.ub[k]);
    s.work_lb[k] = has_lb && has_ub ? 0.0 : has_lb ? 0.0 : -1.0;
    s.work_ub[k] = has_lb && has_ub ? 0.0 : has_ub ? 0.0 : 1.0;
    if (s.pos[k] < 0)
      s.status[k] = s.d[k] < 0.0 ? VarStatus::at_upper : VarStatus::at_lower;
  }
  for (int j = 0; j < s.total(); ++j)
    if (s.pos[static_cast<std::size_t>(j)] < 0) s.place_nonbasic(j);
  s.compute_primal();
  const RunResult r = detail::run_dual(s);
  s.work_lb = s.lb;
  s.work_ub = s.ub;
  for (int j = 0; j < s.total(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (s.pos[k] >= 0) continue;
    s.status[k] = s.d[k] < 0.0 ? VarStatus::at_upper : s.d[k] > 0.0 ? VarStatus::at_lower : VarStatus::at_zero;
    s.place_nonbasic(j);
  }
  s.compute_primal();
  feasible = r == RunResult::done && s.repair_dual(false) == 0;
  return r;
}

}  // namespace

struct LpSolver::Impl {
  SimplexState s;
  LpStatus status = LpStatus::numerical_error;
  std::vector<double> xcol, act, y, dcol;
  double objective = 0.0;
  std::int64_t last_iterations = 0;
  std::int64_t last_primal_iterations = 0;
  std::int64_t call_iteration_limit = -1;

  Impl(const LpModel& model, const LpOptions& opt) : s(model, opt) {}

  LpStatus run_phases();
  LpStatus primal_path();
  void publish();
};

// The LP is dual infeasible (the dual phase 1 ended above zero, i.e. the
// recession cone holds a direction of decreasing cost), so it is either
// primal infeasible or unbounded. The dual simplex on zero (slightly
// perturbed) costs decides primal feasibility: every basis is dual feasible
// for them, and the dual simplex does not stall on degenerate LPs the way a
// primal phase 1 does.
LpStatus LpSolver::Impl::primal_path() {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int j = 0; j < s.total(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    double c = 0.0;
    if (j < s.n && s.pos[k] < 0 && !s.is_fixed(j))
      c = (s.status[k] == VarStatus::at_upper ? -1.0 : s.status[k] == VarStatus::at_lower ? 1.0 : 0.0) *
          kPerturbation * (1.0 + u(s.rng));
    s.work_cost[k] = c;
  }
  s.perturbed = true;
  s.compute_dual();
  s.repair_dual(true);
  const RunResult r = detail::run_dual(s);
  s.work_cost = s.cost;
  s.perturbed = false;
  if (r == RunResult::done) return LpStatus::unbounded;
  return from_run(r);
}

LpStatus LpSolver::Impl::run_phases() {
  for (int round = 0; round < kMaxRounds; ++round) {
    s.work_cost = s.cost;
    s.perturbed = false;
    s.compute_dual();
    if (s.repair_dual(false) > 0) {
      bool dual_feasible = false;
      const RunResult r = dual_phase1(s, dual_feasible);
      if (r == RunResult::time_limit || r == RunResult::iteration_limit) return from_run(r);
      if (!dual_feasible) return primal_path();
    }
    if (s.opt.perturb && round == 0) {
      perturb_costs(s);
      s.compute_dual();
      s.repair_dual(true);
    }
    s.cutoff_active = std::isfinite(s.cutoff);
    RunResult r = detail::run_dual(s);
    s.cutoff_active = false;
    if (r != RunResult::done) {
      if (r == RunResult::infeasible) return LpStatus::infeasible;
      if (r == RunResult::numerical) {
        s.slack_basis();
        if (!s.refactor()) return LpStatus::numerical_error;
        s.compute_primal();
        continue;
      }
      return from_run(r);
    }
    // Primal feasible for the work costs: drop perturbation and shifts.
    s.work_cost = s.cost;
    s.perturbed = false;
    // The primal simplex removes any dual infeasibility this leaves (no flips
    // here: they would break the primal feasibility just reached).
    r = detail::run_primal(s, false);
    if (r == RunResult::unbounded) return LpStatus::unbounded;
    if (r == RunResult::numerical) continue;  // a repaired basis: the next round's dual simplex goes on from it
    if (r != RunResult::done) return from_run(r);
    // Verify (on a fresh factorisation when the eta file is long); round-off
    // may have left a small infeasibility, which the next round removes.
    if (s.factor.num_updates() >= kVerifyRefactorUpdates && !s.refactor()) return LpStatus::numerical_error;
    s.compute_primal();
    s.compute_dual();
    const bool primal_ok = s.max_primal_infeasibility() <= s.opt.primal_tol;
    bool dual_ok = true;
    for (int j = 0; j < s.total() && dual_ok; ++j) {
      const auto k = static_cast<std::size_t>(j);
      if (s.pos[k] >= 0 || s.is_fixed(j)) continue;
      const double dj = s.d[k];
      if ((s.status[k] == VarStatus::at_lower && dj < -s.opt.dual_tol) ||
          (s.status[k] == VarStatus::at_upper && dj > s.opt.dual_tol) ||
          (s.status[k] == VarStatus::at_zero && std::abs(dj) > s.opt.dual_tol))
        dual_ok = false;
    }
    if (primal_ok && dual_ok) return LpStatus::optimal;
  }
  return LpStatus::numerical_error;
}

void LpSolver::Impl::publish() {
  const auto n = static_cast<std::size_t>(s.n), m = static_cast<std::size_t>(s.m);
  xcol.assign(s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(n));
  act.assign(s.x.begin() + static_cast<std::ptrdiff_t>(n), s.x.end());
  dcol.assign(s.d.begin(), s.d.begin() + static_cast<std::ptrdiff_t>(n));
  y.assign(s.d.begin() + static_cast<std::ptrdiff_t>(n), s.d.end());
  // A slack's reduced cost is 0 - (-e_i)^T y = y_i; basic ones are 0.
  (void)m;
  objective = s.true_objective();
}

LpSolver::LpSolver(const LpModel& model, LpOptions options)
    : impl_(std::make_unique<Impl>(model, options)) {}
LpSolver::~LpSolver() = default;
LpSolver::LpSolver(LpSolver&&) noexcept = default;
LpSolver& LpSolver::operator=(LpSolver&&) noexcept = default;

const LpModel& LpSolver::model() const { return impl_->s.model; }
int LpSolver::num_cols() const { return impl_->s.n; }
int LpSolver::num_rows() const { return impl_->s.m; }

void LpSolver::set_col_bounds(int j, double lb, double ub) {
  auto& s = impl_->s;
  s.model.set_col_bounds(j, lb, ub);
  const auto k = static_cast<std::size_t>(j);
  if ((s.lb[k] == s.ub[k]) != (lb == ub)) s.active_rows_dirty = true;
  s.lb[k] = lb;
  s.ub[k] = ub;
}

void LpSolver::set_row_bounds(int i, double lb, double ub) {
  auto& s = impl_->s;
  s.model.set_row_bounds(i, lb, ub);
  s.lb[static_cast<std::size_t>(s.n + i)] = lb;
  s.ub[static_cast<std::size_t>(s.n + i)] = ub;
}

int LpSolver::add_row(double lb, double ub, std::span<const Entry> entries) {
  const Row r{lb, ub, entries};
  return add_rows(std::span<const Row>(&r, 1));
}

int LpSolver::add_rows(std::span<const Row> rows) {
  auto& s = impl_->s;
  const int first = s.model.num_rows();
  if (rows.empty()) return first;
  for (const Row& r : rows) s.model.add_row(r.lb, r.ub, r.entries);
  // A valid factorisation grows a border for the new rows (their slacks are
  // basic) instead of being computed again, while the border stays small
  // beside the LU.
  const int border = s.factor.num_border_rows() + static_cast<int>(rows.size());
  const bool extend = !s.need_refactor && s.factor.size() == first && border <= std::max(kMaxBorderRows, first / 2);
  if (extend) {
    std::vector<detail::SparseColumn> coeffs;
    for (int i = first; i < s.model.num_rows(); ++i) {
      detail::SparseColumn c;
      for (const Entry& e : s.model.row(i))
        if (const int p = s.pos[static_cast<std::size_t>(e.index)]; p >= 0) c.push_back({p, e.value});
      coeffs.push_back(std::move(c));
    }
    s.factor.add_border_rows(coeffs);
  }
  std::vector<VarStatus> st = s.status;
  std::vector<double> x = s.x;
  std::vector<int> head = s.head;
  std::vector<double> dse = s.dse;
  s.rebuild_after_rows_changed();
  // Columns keep their indices; slacks are appended after them, so the old
  // slack n+k stays n+k. The new slacks are basic in the new last positions.
  for (int i = first; i < s.m; ++i) {
    st.push_back(VarStatus::basic);
    x.push_back(0.0);
    head.push_back(s.n + i);
    dse.push_back(1.0);
  }
  s.status = std::move(st);
  s.x = std::move(x);
  s.head = std::move(head);
  s.dse = std::move(dse);
  s.pos.assign(static_cast<std::size_t>(s.total()), -1);
  for (int r = 0; r < s.m; ++r) s.pos[static_cast<std::size_t>(s.head[static_cast<std::size_t>(r)])] = r;
  s.d.assign(static_cast<std::size_t>(s.total()), 0.0);
  s.need_refactor = !extend;
  if (extend) s.exact_weights_from(first);
  else s.weights_pending_from = s.weights_pending_from < 0 ? first : std::min(s.weights_pending_from, first);
  return first;
}

void LpSolver::remove_rows(std::vector<int> rows) {
  auto& s = impl_->s;
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  if (rows.empty()) return;
  // Positions move: rows still waiting for exact weights get them below.
  const bool pending = s.weights_pending_from >= 0;
  s.weights_pending_from = -1;
  std::vector<char> drop(static_cast<std::size_t>(s.m), 0);
  for (int r : rows) {
    if (r < 0 || r >= s.m) throw std::invalid_argument("LpSolver::remove_rows: row index out of range");
    drop[static_cast<std::size_t>(r)] = 1;
  }
  // The slack of every dropped row is pivoted into the basis first. A basis B
  // that holds the slack of row i (column -e_i) gives, without row i and that
  // column, a square matrix with det = +-det B: the basis of the kept rows is
  // then square and nonsingular, and no repair (a dense rank search over all
  // the rows) is needed. The leaving variable is one with the largest |alpha|
  // in its position, a fixed one when its |alpha| is within a factor 100 (it
  // leaves at its only value, so x moves less).
  int pivots = 0;  // slacks pivoted in (these pivots do not update the edge weights)
  if (!s.need_refactor || s.refactor()) {
    std::vector<double> alpha(static_cast<std::size_t>(s.m));
    for (int r : rows) {
      const int q = s.n + r;
      if (s.pos[static_cast<std::size_t>(q)] >= 0) continue;
      if (s.need_refactor && !s.refactor()) break;
      std::fill(alpha.begin(), alpha.end(), 0.0);
      s.add_column(q, 1.0, alpha);
      s.factor.ftran(alpha);
      double best_any = 0.0, best_fixed = 0.0;
      int p_any = -1, p_fixed = -1;
      for (int p = 0; p < s.m; ++p) {
        const int v = s.head[static_cast<std::size_t>(p)];
        if (v >= s.n && drop[static_cast<std::size_t>(v - s.n)]) continue;
        const double a = std::abs(alpha[static_cast<std::size_t>(p)]);
        if (a > best_any) best_any = a, p_any = p;
        if (a > best_fixed && s.lb[static_cast<std::size_t>(v)] == s.ub[static_cast<std::size_t>(v)])
          best_fixed = a, p_fixed = p;
      }
      if (!(best_any > 1e-7)) continue;  // left to install_basis' repair
      const int p = best_fixed >= 0.01 * best_any ? p_fixed : p_any;
      const auto v = static_cast<std::size_t>(s.head[static_cast<std::size_t>(p)]);
      // The true bounds: fixings since the last solve are not in the work bounds yet.
      s.pivot(p, q, alpha, detail::nearest_bound_status(s.x[v], s.lb[v], s.ub[v]));
      ++pivots;
    }
  }
  LpModel kept;
  for (int j = 0; j < s.n; ++j)
    kept.add_col(s.model.cost(j), s.model.col_lb(j), s.model.col_ub(j), s.model.given_col_name(j));
  kept.set_offset(s.model.offset());
  // The weights of the basic variables that stay, in the new variable order
  // (columns keep their indices, kept slacks keep their order).
  const std::vector<float> weights = s.basic_weights(&drop);
  std::vector<VarStatus> st(s.status.begin(), s.status.begin() + s.n);
  std::vector<double> x(s.x.begin(), s.x.begin() + s.n);
  for (int i = 0; i < s.m; ++i) {
    if (drop[static_cast<std::size_t>(i)]) continue;
    kept.add_row(s.model.row_lb(i), s.model.row_ub(i), s.model.row(i), s.model.given_row_name(i));
    st.push_back(s.status[static_cast<std::size_t>(s.n + i)]);
    x.push_back(s.x[static_cast<std::size_t>(s.n + i)]);
  }
  s.model = std::move(kept);
  s.rebuild_after_rows_changed();
  s.x = std::move(x);
  s.d.assign(static_cast<std::size_t>(s.total()), 0.0);
  s.install_basis(std::move(st), &weights);
  // Removing rows whose slacks were basic leaves the other weights exact (the
  // rows of B^-1 of the kept positions do not change); the pivots above
  // changed them, and rows added since the last solve had none yet: then
  // all are computed again.
  if (pivots > 0 || pending) s.exact_weights_from(0);
}

LpBasis LpSolver::basis() const {
  const auto& s = impl_->s;
  LpBasis b;
  b.cols.assign(s.status.begin(), s.status.begin() + s.n);
  b.rows.assign(s.status.begin() + s.n, s.status.end());
  b.weights = s.basic_weights();
  return b;
}

void LpSolver::set_basis(const LpBasis& b) {
  auto& s = impl_->s;
  if (static_cast<int>(b.cols.size()) != s.n || static_cast<int>(b.rows.size()) > s.m)
    throw std::invalid_argument("LpSolver::set_basis: basis does not match the model");
  std::vector<VarStatus> st = b.cols;
  st.insert(st.end(), b.rows.begin(), b.rows.end());
  s.work_lb = s.lb;
  s.work_ub = s.ub;
  s.install_basis(std::move(st), b.weights.empty() ? nullptr : &b.weights);
}

void LpSolver::reset_basis() { impl_->s.slack_basis(); }

LpStatus LpSolver::solve(double time_limit_s) {
  auto& im = *impl_;
  auto& s = im.s;
  s.iterations = 0;
  s.primal_iterations = 0;
  s.fixed_sums_valid = false;
  s.iteration_cap = s.opt.iteration_limit;
  if (im.call_iteration_limit >= 0 &&
      (s.iteration_cap < 0 || im.call_iteration_limit < s.iteration_cap))
    s.iteration_cap = im.call_iteration_limit;
  const auto now = std::chrono::steady_clock::now();
  s.deadline = time_limit_s >= 1e9 ? std::chrono::steady_clock::time_point::max()
                                   : now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(std::max(time_limit_s, 0.0)));
  s.work_lb = s.lb;
  s.work_ub = s.ub;
  for (int j = 0; j < s.total(); ++j)
    if (s.pos[static_cast<std::size_t>(j)] < 0) s.place_nonbasic(j);
  if (s.need_refactor && !s.refactor()) {
    im.status = LpStatus::numerical_error;
  } else {
    if (s.weights_pending_from >= 0) s.exact_weights_from(s.weights_pending_from);
    s.weights_pending_from = -1;
    s.compute_primal();
    im.status = im.run_phases();
  }
  s.work_cost = s.cost;
  s.perturbed = false;
  if (!s.need_refactor) s.compute_dual();
  im.last_iterations = s.iterations;
  im.last_primal_iterations = s.primal_iterations;
  im.publish();
  if (im.status == LpStatus::cutoff) im.objective = s.cutoff_bound;
  return im.status;
}

bool LpSolver::tableau_row(int j, std::vector<double>& row) const {
  const auto& s = impl_->s;
  if (j < 0 || j >= s.n || s.need_refactor) return false;
  const int p = s.pos[static_cast<std::size_t>(j)];
  if (p < 0) return false;
  std::vector<double> rho(static_cast<std::size_t>(s.m), 0.0);
  rho[static_cast<std::size_t>(p)] = 1.0;
  s.factor.btran(rho);
  row.assign(static_cast<std::size_t>(s.total()), 0.0);
  for (int v = 0; v < s.total(); ++v)
    if (s.pos[static_cast<std::size_t>(v)] < 0) row[static_cast<std::size_t>(v)] = s.dot_column(v, rho);
  return true;
}

LpStatus LpSolver::status() const { return impl_->status; }
void LpSolver::set_iteration_limit(std::int64_t limit) { impl_->call_iteration_limit = limit; }
void LpSolver::set_objective_cutoff(double c) { impl_->s.cutoff = c; }
double LpSolver::objective() const { return impl_->objective; }
std::span<const double> LpSolver::x() const { return impl_->xcol; }
std::span<const double> LpSolver::row_activity() const { return impl_->act; }
std::span<const double> LpSolver::duals() const { return impl_->y; }
std::span<const double> LpSolver::reduced_costs() const { return impl_->dcol; }
std::int64_t LpSolver::last_iterations() const { return impl_->last_iterations; }
std::int64_t LpSolver::last_primal_iterations() const { return impl_->last_primal_iterations; }
std::int64_t LpSolver::total_iterations() const { return impl_->s.total_iterations; }
std::int64_t LpSolver::factorizations() const { return impl_->s.factorizations; }

}  // namespace exsched::mip
