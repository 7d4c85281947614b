// Reduced-cost fixing: the nonbasic integer columns that cannot leave their
// bound without pushing the LP bound past the incumbent.
#include <algorithm>
#include <cmath>

#include "bnb/search.hpp"

namespace exsched::mip::detail {

std::vector<BoundChange> Search::reduced_cost_fixings(double obj) const {
  std::vector<BoundChange> out;
  if (!has_inc_ || !opt_.reduced_cost_fixing) return out;
  // Any improving solution has objective below this.
  double threshold = inc_obj_ - opt_.relative_gap * std::max(1.0, std::abs(inc_obj_));
  if (step_ > 0.0) threshold = std::min(threshold, inc_obj_ - step_ + 1e-6);
  const double slack = threshold - obj;
  if (!(slack > 0.0)) return out;
  const LpBasis b = lp_.basis();
  const auto d = lp_.reduced_costs();
  const LpModel& m = lp_.model();
  for (int j = 0; j < m.num_cols(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!model_.integer[k] || m.col_lb(j) == m.col_ub(j)) continue;
    const double range = m.col_ub(j) - m.col_lb(j);
    if (b.cols[k] == VarStatus::at_lower && d[k] * range > slack + 1e-9 && std::isfinite(range))
      out.push_back({j, m.col_lb(j), m.col_lb(j)});
    else if (b.cols[k] == VarStatus::at_upper && -d[k] * range > slack + 1e-9 && std::isfinite(range))
      out.push_back({j, m.col_ub(j), m.col_ub(j)});
  }
  return out;
}

}  // namespace exsched::mip::detail
