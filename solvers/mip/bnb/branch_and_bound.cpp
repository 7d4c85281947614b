// The branch-and-bound: its entry point, and the Search's incumbents, node
// LPs and progress log. See branch_and_bound.hpp for the contract,
// docs/mip.md for the algorithm and bnb/search.hpp for where the rest of the
// search lives.
#include "exsched/mip/branch_and_bound.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "bnb/search.hpp"

namespace exsched::mip {

double Cut::violation(const std::vector<double>& x) const {
  double a = 0.0;
  for (const Entry& e : entries) a += e.value * x[static_cast<std::size_t>(e.index)];
  return std::max({0.0, lb - a, a - ub});
}

bool is_mip_feasible(const MipModel& model, const std::vector<double>& x, double tol, double int_tol) {
  if (static_cast<int>(x.size()) != model.lp.num_cols()) return false;
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return model.lp.max_violation(x) <= tol && max_integrality_violation(model, x) <= int_tol;
}

namespace detail {

double objective_step(const MipModel& m) {
  long long g = 0;
  for (int j = 0; j < m.lp.num_cols(); ++j) {
    const double c = m.lp.cost(j);
    if (c == 0.0) continue;
    if (!m.integer[static_cast<std::size_t>(j)] || c != std::round(c) || std::abs(c) > 1e15) return 0.0;
    g = std::gcd(g, static_cast<long long>(std::llround(std::abs(c))));
  }
  return static_cast<double>(g);
}

bool is_fractional(const MipModel& m, const std::vector<double>& x, double tol) {
  return max_integrality_violation(m, x) > tol;
}

bool Search::try_incumbent(std::vector<double> x) {
  // An integral LP solution is feasible within lp.primal_tol: never reject it for round-off.
  const double tol = std::max(opt_.feasibility_tol, 2.0 * opt_.lp.primal_tol);
  if (!is_mip_feasible(model_, x, tol, opt_.integrality_tol)) return false;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (model_.integer[j]) x[j] = std::round(x[j]);
  // Lazily enforced constraints: a separator must accept the point.
  for (CutSeparator* s : seps_) {
    cuts_.clear();
    s->separate(x, cuts_);
    for (const Cut& c : cuts_)
      if (c.violation(x) > tol) return false;
  }
  const double obj = model_.lp.objective(x);
  if (has_inc_ && obj >= inc_obj_ - 1e-9) return false;
  has_inc_ = true;
  inc_obj_ = obj;
  inc_x_ = std::move(x);
  update_cutoff();
  ++stats_->improvements;
  stats_->trajectory.emplace_back(elapsed(), obj);
  return true;
}

void Search::update_cutoff() {
  if (!opt_.lp_cutoff || !has_inc_) return;
  // prunable(b): b >= inc - gap - 1e-9, or (with a step) b > inc - step + 1e-6.
  double c = inc_obj_ - opt_.relative_gap * std::max(1.0, std::abs(inc_obj_)) - 1e-9;
  if (step_ > 0.0) c = std::min(c, inc_obj_ - step_ + 1e-6);
  lp_.set_objective_cutoff(c);
}

void Search::apply_bounds(const Node& node) {
  for (int j : applied_)
    lp_.set_col_bounds(j, root_lb_[static_cast<std::size_t>(j)], root_ub_[static_cast<std::size_t>(j)]);
  applied_.clear();
  for (const BoundChange& c : node.changes) {
    lp_.set_col_bounds(c.col, c.lb, c.ub);
    applied_.push_back(c.col);
  }
}

bool Search::solve_lp(double& obj) {
  if (remaining() <= 0.0) {
    stop_ = MipStatus::time_limit;
    return false;
  }
  LpStatus st = lp_.solve(remaining());
  stats_->lp_iterations += lp_.last_iterations();
  stats_->primal_iterations += lp_.last_primal_iterations();
  if (st == LpStatus::numerical_error || st == LpStatus::iteration_limit) {
    // Start this LP over from the slack basis before giving up on it.
    lp_.reset_basis();
    st = lp_.solve(remaining());
    stats_->lp_iterations += lp_.last_iterations();
    stats_->primal_iterations += lp_.last_primal_iterations();
  }
  if (st == LpStatus::cutoff) {
    obj = lp_.objective();  // the dual bound that stopped it
    ++stats_->lp_cutoffs;
    if (prunable(obj)) return false;
    // (Not expected: the cutoff is what prunable() accepts.) Solve it out.
    lp_.set_objective_cutoff(kInf);
    st = lp_.solve(remaining());
    stats_->lp_iterations += lp_.last_iterations();
    stats_->primal_iterations += lp_.last_primal_iterations();
    update_cutoff();
  }
  switch (st) {
    case LpStatus::optimal:
      obj = lp_.objective();
      return !prunable(obj);
    case LpStatus::infeasible:
    case LpStatus::cutoff:
      return false;
    case LpStatus::time_limit:
      stop_ = MipStatus::time_limit;
      return false;
    case LpStatus::unbounded:
      stop_ = MipStatus::unbounded;
      return false;
    default:
      stop_ = MipStatus::error;
      error_ = std::string("LP ") + to_string(st) + " in node " + std::to_string(stats_->nodes);
      return false;
  }
}

void Search::log_progress(bool force) {
  if (!opt_.progress) return;
  const double t = elapsed();
  if (!force && t - last_log_ < opt_.log_interval_s) return;
  last_log_ = t;
  double lb = current_bound_;
  if (!open_.empty()) lb = std::min(lb, open_.best().bound);
  char buf[256];
  const double gap = has_inc_ ? (inc_obj_ - lb) / std::max(1.0, std::abs(inc_obj_)) : kInf;
  std::snprintf(buf, sizeof buf, "bnb: nodes %lld open %zu bound %.6g incumbent %.6g gap %.3g%% elapsed %.1f s",
                static_cast<long long>(stats_->nodes), open_.size(), model_.objective_scale * lb,
                has_inc_ ? model_.objective_scale * inc_obj_ : kInf, 100.0 * gap, t);
  opt_.progress(buf);
}

}  // namespace detail

MipResult branch_and_bound(const MipModel& model, const BnbOptions& options,
                           const std::vector<CutSeparator*>& separators, PrimalHeuristic* heuristic,
                           const std::optional<std::vector<double>>& incumbent, BnbStats* stats) {
  BnbStats local;
  BnbStats& st = stats ? *stats : local;
  st = BnbStats{};
  const auto entered = detail::Clock::now();
  detail::Search search(model, options, separators, heuristic);
  search.start_clock(entered);
  return search.run(incumbent, st);
}

}  // namespace exsched::mip
