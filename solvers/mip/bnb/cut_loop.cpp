// The separation rounds at a node (model separators, Gomory and c-MIR
// cuts) and the removal of inactive cut rows.
#include <algorithm>
#include <cmath>

#include "bnb/gomory.hpp"
#include "bnb/mir.hpp"
#include "bnb/search.hpp"

namespace exsched::mip::detail {

// Separation rounds at the current node. Returns false when the node is done.
bool Search::cut_loop(int rounds, double& obj, bool root) {
  int stalls = 0;
  for (int round = 0;; ++round) {
    const std::vector<double> x(lp_.x().begin(), lp_.x().end());
    const bool frac = is_fractional(model_, x, opt_.integrality_tol);
    const bool gomory = root && frac && opt_.gomory_cuts > 0;
    const bool mir = (root || opt_.mir_in_tree) && frac && opt_.mir_cuts > 0;
    if ((seps_.empty() && !gomory && !mir) || (frac && round >= rounds)) return true;
    cuts_.clear();
    sep_end_.clear();  // cuts_[sep_end_[t-1], sep_end_[t]) came from seps_[t]
    for (CutSeparator* s : seps_) {
      s->separate(x, cuts_);
      sep_end_.push_back(cuts_.size());
    }
    const std::size_t model_cuts = cuts_.size();
    if (gomory) {
      detail::GomoryOptions g;
      g.max_cuts = opt_.gomory_cuts;
      detail::gomory_cuts(model_, lp_, g, cuts_);
    }
    const std::size_t gomory_end = cuts_.size();
    if (mir) {
      detail::MirOptions o;
      o.max_cuts = opt_.mir_cuts;
      detail::mir_cuts(model_, lp_.model(), root_lb_, root_ub_, x, o, cuts_);
    }
    std::vector<LpSolver::Row> rows;
    sep_added_.assign(seps_.size(), 0);
    for (std::size_t k = 0; k < cuts_.size(); ++k) {
      const Cut& c = cuts_[k];
      if (c.violation(x) <= 1e-6) continue;
      rows.push_back({c.lb, c.ub, c.entries});
      if (k < model_cuts)
        ++sep_added_[static_cast<std::size_t>(std::upper_bound(sep_end_.begin(), sep_end_.end(), k) - sep_end_.begin())];
      if (k >= model_cuts && k < gomory_end) ++stats_->gomory_cuts;
      if (k >= gomory_end) ++stats_->mir_cuts;
    }
    for (std::size_t t = 0; t < seps_.size(); ++t)
      if (sep_added_[t] > 0) stats_->separator_cuts[seps_[t]->name()] += sep_added_[t];
    const int added = static_cast<int>(rows.size());
    if (added == 0) return true;
    // At the root, the cuts of earlier rounds that are no longer binding
    // (basic slack) leave before the new ones come: the root LP stays the
    // model's size plus the binding cuts (c-MIR rounds add many).
    if (root && round > 0) remove_inactive_rows(model_.lp.num_rows());
    lp_.add_rows(rows);
    stats_->cuts += added;
    const double before = obj;
    const std::int64_t iterations_before = stats_->lp_iterations;
    const bool solved = solve_lp(obj);
    stats_->cut_iterations += stats_->lp_iterations - iterations_before;
    if (!solved) return false;
    current_bound_ = std::max(current_bound_, obj);
    if (frac && obj - before <= 1e-6 * std::max(1.0, std::abs(obj))) {
      if (++stalls >= (root ? 3 : 1)) return true;
    } else {
      stalls = 0;
    }
  }
}

int Search::remove_inactive_rows(int first) {
  const LpBasis b = lp_.basis();
  std::vector<int> inactive;
  for (int i = first; i < lp_.num_rows(); ++i)
    if (b.rows[static_cast<std::size_t>(i)] == VarStatus::basic) inactive.push_back(i);
  if (!inactive.empty()) lp_.remove_rows(inactive);
  return static_cast<int>(inactive.size());
}

}  // namespace exsched::mip::detail
