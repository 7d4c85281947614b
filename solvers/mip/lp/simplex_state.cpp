#include "lp/simplex_state.hpp"

#include <algorithm>
#include <cmath>

namespace exsched::mip::detail {

namespace {
// Dense repair of a singular basis is done up to this many rows; above, the
// solver falls back to the all-slack basis.
constexpr int kMaxDenseRepairRows = 3000;

VarStatus status_at_bound(double lb, double ub) {
  if (std::isfinite(lb)) return VarStatus::at_lower;
  if (std::isfinite(ub)) return VarStatus::at_upper;
  return VarStatus::at_zero;
}
}  // namespace

SimplexState::SimplexState(const LpModel& mdl, const LpOptions& options)
    : model(mdl), opt(options), rng(options.seed) {
  rebuild_after_rows_changed();
  slack_basis();
}

void SimplexState::rebuild_after_rows_changed() {
  n = model.num_cols();
  m = model.num_rows();
  model.column_copy(col_start, col_entries);
  const auto N = static_cast<std::size_t>(n + m);
  lb.resize(N);
  ub.resize(N);
  cost.assign(N, 0.0);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    lb[k] = model.col_lb(j);
    ub[k] = model.col_ub(j);
    cost[k] = model.cost(j);
  }
  for (int i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(n + i);
    lb[k] = model.row_lb(i);
    ub[k] = model.row_ub(i);
  }
  work_lb = lb;
  work_ub = ub;
  work_cost = cost;
  perturbed = false;
  active_rows_dirty = true;
}

void SimplexState::build_active_rows() {
  active_row_start.assign(static_cast<std::size_t>(m) + 1, 0);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (lb[k] == ub[k]) continue;
    for (int e = col_start[k]; e < col_start[k + 1]; ++e)
      ++active_row_start[static_cast<std::size_t>(col_entries[static_cast<std::size_t>(e)].index) + 1];
  }
  for (int i = 0; i < m; ++i)
    active_row_start[static_cast<std::size_t>(i) + 1] += active_row_start[static_cast<std::size_t>(i)];
  active_row_entries.resize(static_cast<std::size_t>(active_row_start.back()));
  std::vector<int> fill(active_row_start.begin(), active_row_start.end() - 1);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (lb[k] == ub[k]) continue;
    for (int e = col_start[k]; e < col_start[k + 1]; ++e) {
      const Entry& en = col_entries[static_cast<std::size_t>(e)];
      active_row_entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(en.index)]++)] = {j, en.value};
    }
  }
  active_rows_dirty = false;
}

void SimplexState::slack_basis() {
  const auto N = static_cast<std::size_t>(total());
  status.assign(N, VarStatus::at_lower);
  pos.assign(N, -1);
  head.assign(static_cast<std::size_t>(m), 0);
  x.assign(N, 0.0);
  d.assign(N, 0.0);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    // Nearest bound to zero: a natural, usually dual-feasible start for
    // nonnegative costs on nonnegative variables.
    if (std::isfinite(lb[k]) && std::isfinite(ub[k]))
      status[k] = std::abs(lb[k]) <= std::abs(ub[k]) ? VarStatus::at_lower : VarStatus::at_upper;
    else
      status[k] = status_at_bound(lb[k], ub[k]);
    place_nonbasic(j);
  }
  for (int i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(n + i);
    status[k] = VarStatus::basic;
    head[static_cast<std::size_t>(i)] = n + i;
    pos[k] = i;
  }
  dse.assign(static_cast<std::size_t>(m), 1.0);
  need_refactor = true;
}

bool SimplexState::is_boxed(int j) const {
  const auto k = static_cast<std::size_t>(j);
  return std::isfinite(work_lb[k]) && std::isfinite(work_ub[k]);
}

void SimplexState::add_column(int j, double scale, std::vector<double>& v) const {
  if (j >= n) {
    v[static_cast<std::size_t>(j - n)] -= scale;
    return;
  }
  const auto k = static_cast<std::size_t>(j);
  for (int e = col_start[k]; e < col_start[k + 1]; ++e) {
    const Entry& en = col_entries[static_cast<std::size_t>(e)];
    v[static_cast<std::size_t>(en.index)] += scale * en.value;
  }
}

double SimplexState::dot_column(int j, const std::vector<double>& v) const {
  if (j >= n) return -v[static_cast<std::size_t>(j - n)];
  const auto k = static_cast<std::size_t>(j);
  double s = 0.0;
  for (int e = col_start[k]; e < col_start[k + 1]; ++e) {
    const Entry& en = col_entries[static_cast<std::size_t>(e)];
    s += en.value * v[static_cast<std::size_t>(en.index)];
  }
  return s;
}

SparseColumn SimplexState::column(int j) const {
  if (j >= n) return {{j - n, -1.0}};
  const auto k = static_cast<std::size_t>(j);
  return SparseColumn(col_entries.begin() + col_start[k], col_entries.begin() + col_start[k + 1]);
}

void SimplexState::place_nonbasic(int j) {
  const auto k = static_cast<std::size_t>(j);
  VarStatus& s = status[k];
  const double l = work_lb[k], u = work_ub[k];
  if (s == VarStatus::basic) return;
  if (s == VarStatus::at_lower && !std::isfinite(l)) s = status_at_bound(l, u);
  if (s == VarStatus::at_upper && !std::isfinite(u)) s = status_at_bound(l, u);
  if (s == VarStatus::at_zero && (std::isfinite(l) || std::isfinite(u))) s = status_at_bound(l, u);
  x[k] = s == VarStatus::at_lower ? l : s == VarStatus::at_upper ? u : 0.0;
}

bool SimplexState::refactor() {
  ++factorizations;
  std::vector<SparseColumn> cols(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) cols[static_cast<std::size_t>(i)] = column(head[static_cast<std::size_t>(i)]);
  if (factor.factor(m, cols, opt.factor, opt.dense_limit)) {
    need_refactor = false;
    return true;
  }
  return install_basis(status);
}

bool SimplexState::install_basis(std::vector<VarStatus> wanted, const std::vector<float>* weights) {
  status = std::move(wanted);
  status.resize(static_cast<std::size_t>(total()), VarStatus::basic);
  std::vector<int> cand;
  for (int j = 0; j < total(); ++j)
    if (status[static_cast<std::size_t>(j)] == VarStatus::basic) cand.push_back(j);
  std::vector<SparseColumn> cols;
  for (int j : cand) cols.push_back(column(j));
  std::vector<int> new_head;
  if (static_cast<int>(cand.size()) == m) {
    ++factorizations;
    if (factor.factor(m, cols, opt.factor, opt.dense_limit)) new_head = cand;
  }
  if (new_head.empty() && m > 0) {
    // Wrong size or singular: keep an independent subset of the wanted basic
    // variables and complete it with slacks (the displaced variables become
    // nonbasic at a bound); above the dense repair size, the slack basis.
    std::vector<int> kept, slack_rows;
    if (select_independent(m, cols, kMaxDenseRepairRows, kept, slack_rows)) {
      for (int p : kept) new_head.push_back(cand[static_cast<std::size_t>(p)]);
      for (int r : slack_rows) new_head.push_back(n + r);
    } else {
      for (int i = 0; i < m; ++i) new_head.push_back(n + i);
    }
  }
  pos.assign(static_cast<std::size_t>(total()), -1);
  head = new_head;
  for (int j = 0; j < total(); ++j)
    if (status[static_cast<std::size_t>(j)] == VarStatus::basic) {
      // A displaced variable goes to the bound nearest its old value.
      const auto k = static_cast<std::size_t>(j);
      status[k] = nearest_bound_status(x[k], work_lb[k], work_ub[k]);
    }
  for (int i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(head[static_cast<std::size_t>(i)]);
    pos[k] = i;
    status[k] = VarStatus::basic;
  }
  for (int j = 0; j < total(); ++j)
    if (pos[static_cast<std::size_t>(j)] < 0) place_nonbasic(j);
  dse.assign(static_cast<std::size_t>(m), 1.0);
  const bool unrepaired = static_cast<int>(cand.size()) == m && new_head == cand;
  // head = cand in increasing variable order: the i-th weight is position i's.
  weights_pending_from = -1;
  if (unrepaired && weights && weights->size() <= dse.size())
    for (std::size_t i = 0; i < weights->size(); ++i) dse[i] = std::max(static_cast<double>((*weights)[i]), kMinEdgeWeight);
  if (!unrepaired) {
    ++repairs;
    ++factorizations;
    cols.clear();
    for (int i = 0; i < m; ++i) cols.push_back(column(head[static_cast<std::size_t>(i)]));
    if (!factor.factor(m, cols, opt.factor, opt.dense_limit)) return false;
  }
  need_refactor = false;
  // Rows added after the weights were stored hold the last positions (their
  // slacks have the highest indices).
  if (unrepaired && weights && weights->size() < dse.size()) exact_weights_from(static_cast<int>(weights->size()));
  return true;
}

void SimplexState::exact_weights_from(int from) {
  if (!opt.exact_new_row_weights || need_refactor || opt.devex_pricing) return;
  std::vector<double> rho(static_cast<std::size_t>(m));
  for (int i = std::max(from, 0); i < m; ++i) {
    // One BTRAN per row: on a large basis this is seconds, so it watches the
    // deadline; rows left when it passes get the weight 1 (the solve then
    // stops at its first time check).
    if ((i - from) % 64 == 63 && time_is_up()) {
      for (int k = i; k < m; ++k) dse[static_cast<std::size_t>(k)] = 1.0;
      return;
    }
    std::fill(rho.begin(), rho.end(), 0.0);
    rho[static_cast<std::size_t>(i)] = 1.0;
    factor.btran(rho);
    double w = 0.0;
    for (double v : rho) w += v * v;
    dse[static_cast<std::size_t>(i)] = std::max(w, kMinEdgeWeight);
  }
}

std::vector<float> SimplexState::basic_weights(const std::vector<char>* dropped) const {
  std::vector<float> w;
  w.reserve(static_cast<std::size_t>(m));
  for (int j = 0; j < total(); ++j) {
    const int p = pos[static_cast<std::size_t>(j)];
    if (p < 0 || (dropped && j >= n && (*dropped)[static_cast<std::size_t>(j - n)])) continue;
    w.push_back(static_cast<float>(dse[static_cast<std::size_t>(p)]));
  }
  return w;
}

void SimplexState::compute_primal() {
  std::vector<double> rhs(static_cast<std::size_t>(m), 0.0);
  for (int j = 0; j < total(); ++j)
    if (pos[static_cast<std::size_t>(j)] < 0 && x[static_cast<std::size_t>(j)] != 0.0)
      add_column(j, -x[static_cast<std::size_t>(j)], rhs);
  factor.ftran(rhs);
  for (int i = 0; i < m; ++i) x[static_cast<std::size_t>(head[static_cast<std::size_t>(i)])] = rhs[static_cast<std::size_t>(i)];
}

void SimplexState::compute_dual() {
  std::vector<double> y(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) y[static_cast<std::size_t>(i)] = work_cost[static_cast<std::size_t>(head[static_cast<std::size_t>(i)])];
  factor.btran(y);
  for (int j = 0; j < total(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    d[k] = pos[k] >= 0 ? 0.0 : work_cost[k] - dot_column(j, y);
  }
}

double SimplexState::max_primal_infeasibility() const {
  double v = 0.0;
  for (int i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(head[static_cast<std::size_t>(i)]);
    v = std::max({v, work_lb[k] - x[k], x[k] - work_ub[k]});
  }
  return v;
}

int SimplexState::repair_dual(bool shift) {
  int bad = 0;
  bool flipped = false;
  for (int j = 0; j < total(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (pos[k] >= 0 || is_fixed(j)) continue;
    const double dj = d[k];
    const VarStatus s = status[k];
    const bool wrong = (s == VarStatus::at_lower && dj < -opt.dual_tol) ||
                       (s == VarStatus::at_upper && dj > opt.dual_tol) ||
                       (s == VarStatus::at_zero && std::abs(dj) > opt.dual_tol);
    if (!wrong) continue;
    if (is_boxed(j)) {
      status[k] = s == VarStatus::at_lower ? VarStatus::at_upper : VarStatus::at_lower;
      place_nonbasic(j);
      flipped = true;
    } else if (shift) {
      work_cost[k] -= dj;
      d[k] = 0.0;
      perturbed = true;
    } else {
      ++bad;
    }
  }
  if (flipped) compute_primal();
  return bad;
}

void SimplexState::pivot_row(const std::vector<double>& rho, std::vector<double>& row, std::vector<int>& touched,
                             std::vector<char>& mark) const {
  for (int i = 0; i < m; ++i) {
    const double r = rho[static_cast<std::size_t>(i)];
    if (r == 0.0) continue;
    const auto slack = static_cast<std::size_t>(n + i);
    row[slack] = -r;
    mark[slack] = 1;
    touched.push_back(n + i);
    const auto iu = static_cast<std::size_t>(i);
    for (int t = active_row_start[iu]; t < active_row_start[iu + 1]; ++t) {
      const Entry& e = active_row_entries[static_cast<std::size_t>(t)];
      const auto j = static_cast<std::size_t>(e.index);
      if (!mark[j]) {
        mark[j] = 1;
        touched.push_back(e.index);
      }
      row[j] += r * e.value;
    }
  }
}

void SimplexState::clear_row(std::vector<double>& row, std::vector<int>& touched, std::vector<char>& mark) {
  for (int j : touched) {
    row[static_cast<std::size_t>(j)] = 0.0;
    mark[static_cast<std::size_t>(j)] = 0;
  }
  touched.clear();
}

void SimplexState::pivot(int r, int q, const std::vector<double>& alpha, VarStatus leaving_status) {
  const int p = head[static_cast<std::size_t>(r)];
  head[static_cast<std::size_t>(r)] = q;
  pos[static_cast<std::size_t>(q)] = r;
  status[static_cast<std::size_t>(q)] = VarStatus::basic;
  d[static_cast<std::size_t>(q)] = 0.0;
  pos[static_cast<std::size_t>(p)] = -1;
  status[static_cast<std::size_t>(p)] = leaving_status;
  if (!factor.update(r, alpha) || factor.num_updates() >= opt.refactor_interval ||
      factor.eta_nonzeros() > 20 * static_cast<std::size_t>(std::max(m, 50)))
    need_refactor = true;
}

double SimplexState::lagrangian_bound() {
  if (!fixed_sums_valid) {
    fixed_cost = 0.0;
    fixed_rhs.assign(static_cast<std::size_t>(m), 0.0);
    for (int j = 0; j < n; ++j)
      if (is_fixed(j)) {
        const auto k = static_cast<std::size_t>(j);
        fixed_cost += cost[k] * lb[k];
        if (lb[k] != 0.0) add_column(j, lb[k], fixed_rhs);
      }
    fixed_sums_valid = true;
  }
  double b = model.offset() + fixed_cost;
  // Slacks: the true reduced cost of slack i is y_i = d_i - work_cost_i (basic: d_i = 0).
  for (int i = 0; i < m; ++i) {
    const auto k = static_cast<std::size_t>(n + i);
    const double y = (pos[k] >= 0 ? 0.0 : d[k]) - work_cost[k];
    b -= y * fixed_rhs[static_cast<std::size_t>(i)];
    if (y == 0.0) continue;
    const double bound = y > 0.0 ? lb[k] : ub[k];
    if (!std::isfinite(bound)) return -kInf;
    b += y * bound;
  }
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (is_fixed(j)) continue;
    const double shift = work_cost[k] - cost[k];
    const double dj = pos[k] >= 0 ? -shift : d[k] - shift;
    if (dj == 0.0) continue;
    const double bound = dj > 0.0 ? lb[k] : ub[k];
    if (!std::isfinite(bound)) return -kInf;
    b += dj * bound;
  }
  return b;
}

double SimplexState::true_objective() const {
  double s = model.offset();
  for (int j = 0; j < n; ++j) s += cost[static_cast<std::size_t>(j)] * x[static_cast<std::size_t>(j)];
  return s;
}

}  // namespace exsched::mip::detail
