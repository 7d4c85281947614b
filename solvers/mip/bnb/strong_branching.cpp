// Strong (reliability) branching: the branching column of a node, chosen
// after trial solves of its unreliable candidates.
#include <algorithm>
#include <climits>
#include <cmath>

#include "bnb/search.hpp"

namespace exsched::mip::detail {

// Reliability branching: the unreliable candidates (most fractional first,
// at most strong_branching_candidates) are tried both ways with a few dual
// iterations; their gains feed the pseudocosts, a side found infeasible
// fixes the column the other way below this node (added to `fixings`), and
// the product score over all candidates picks the column.
int Search::strong_branch(const std::vector<double>& x, double obj, std::vector<BoundChange>& fixings) {
  std::vector<std::pair<double, int>> unreliable;  // (distance from 1/2, column)
  int top = INT_MIN;
  std::vector<int> cand;
  for (int j = 0; j < model_.lp.num_cols(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!model_.integer[k]) continue;
    const double f = x[k] - std::floor(x[k]);
    if (f <= opt_.integrality_tol || f >= 1.0 - opt_.integrality_tol) continue;
    if (priority_[k] > top) {
      top = priority_[k];
      cand.clear();
      unreliable.clear();
    }
    if (priority_[k] < top) continue;
    cand.push_back(j);
    if (!pc_.reliable(j, opt_.reliability)) unreliable.push_back({std::abs(f - 0.5), j});
  }
  if (cand.empty()) return -1;
  std::sort(unreliable.begin(), unreliable.end());
  if (unreliable.size() > static_cast<std::size_t>(opt_.strong_branching_candidates))
    unreliable.resize(static_cast<std::size_t>(opt_.strong_branching_candidates));
  if (!unreliable.empty()) {
    const LpBasis saved = lp_.basis();
    lp_.set_iteration_limit(opt_.strong_branching_iterations);
    for (const auto& [dist, j] : unreliable) {
      const auto k = static_cast<std::size_t>(j);
      const double lb = lp_.model().col_lb(j), ub = lp_.model().col_ub(j);
      const double f = x[k] - std::floor(x[k]);
      bool infeasible[2] = {false, false};
      for (int up = 0; up < 2; ++up) {
        if (remaining() <= 0.0) break;
        if (up) lp_.set_col_bounds(j, std::ceil(x[k]), ub);
        else lp_.set_col_bounds(j, lb, std::floor(x[k]));
        const LpStatus st = lp_.solve(remaining());
        stats_->lp_iterations += lp_.last_iterations();
        stats_->strong_branching_iterations += lp_.last_iterations();
        stats_->primal_iterations += lp_.last_primal_iterations();
        if (st == LpStatus::cutoff) ++stats_->lp_cutoffs;
        if (st == LpStatus::infeasible || st == LpStatus::cutoff) infeasible[up] = true;  // no improving solution there
        else if (st == LpStatus::optimal || st == LpStatus::iteration_limit)
          pc_.observe(j, up == 1, f, lp_.objective() - obj);  // dual objective: a valid lower bound
        lp_.set_col_bounds(j, lb, ub);
      }
      if (infeasible[0] && infeasible[1]) {
        lp_.set_iteration_limit(-1);
        return kNodeInfeasible;
      }
      if (infeasible[0] != infeasible[1]) {
        const double v = infeasible[0] ? std::ceil(x[k]) : std::floor(x[k]);
        const BoundChange c = infeasible[0] ? BoundChange{j, v, ub} : BoundChange{j, lb, v};
        fixings.push_back(c);
      }
    }
    lp_.set_iteration_limit(-1);
    lp_.set_basis(saved);
  }
  int best = -1;
  double best_score = -1.0;
  for (int j : cand) {
    bool fixed = false;
    for (const BoundChange& c : fixings) fixed = fixed || c.col == j;
    if (fixed) continue;
    const double f = x[static_cast<std::size_t>(j)] - std::floor(x[static_cast<std::size_t>(j)]);
    const double score = std::max(1e-6, pc_.down(j) * f) * std::max(1e-6, pc_.up(j) * (1.0 - f));
    if (score > best_score) best_score = score, best = j;
  }
  return best;
}

}  // namespace exsched::mip::detail
