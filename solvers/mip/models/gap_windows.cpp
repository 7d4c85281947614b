// The effective windows of the gap model: the visits that fit the interval,
// with the earliest and latest start over every path of visits.
#include "exsched/mip/gap_model.hpp"

#include <algorithm>
#include <functional>
#include <vector>

#include "models/gap_model_detail.hpp"
#include "models/label_setting.hpp"

namespace exsched::mip {

using detail::kTimeEps;

void GapModel::compute_windows() {
  const Problem& p = *p_;
  const Robot& r = p.robots[0];
  // Visits that fit the interval, with their effective window [e, l]. e is
  // a lower bound on any start of the visit, l an upper bound: the earliest
  // arrival and the latest departure over every path of visits, by label
  // setting over the visits (O(n^2)). When travel obeys the triangle
  // inequality through visits this is the direct travel from the start (to
  // the end); a traversal shorter than the travel between its ends is a
  // shortcut, and bounds from direct travel alone would cut off feasible
  // schedules (and could call a feasible gap infeasible).
  // A visit without reward is only worth modelling as such a shortcut.
  auto shortcut = [&](const Visit& v) { return v.duration < p.t(v.from, v.to) - kTimeEps; };
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    if (!v.reward.is_constant() || v.reward.at(0.0) > 0.0 || shortcut(v)) cand.push_back(i);
  }
  const std::size_t c = cand.size();
  auto sep = [&](std::size_t a, std::size_t b) {  // visit a then visit b (indices into cand)
    return p.visits[cand[a]].duration + p.t(p.visits[cand[a]].to, p.visits[cand[b]].from);
  };
  std::vector<double> e(c), l(c);
  for (std::size_t a = 0; a < c; ++a) {
    const Visit& v = p.visits[cand[a]];
    e[a] = std::max(v.window_open, r.t_begin + p.t(r.start, v.from));
    l[a] = std::min(v.window_close, r.t_end - v.duration - p.t(v.to, r.end));
  }
  // Forward, earliest first; a visit that cannot start in its window is no
  // way through.
  detail::label_setting(e, std::less<double>(), [&](std::size_t u) {
    tick(c);
    if (e[u] > p.visits[cand[u]].window_close + kTimeEps) return;
    for (std::size_t b = 0; b < c; ++b)
      e[b] = std::min(e[b], std::max(p.visits[cand[b]].window_open, e[u] + sep(u, b)));
  });
  // Backward, latest first, through the visits some path can hold.
  detail::label_setting(l, std::greater<double>(), [&](std::size_t u) {
    tick(c);
    if (e[u] > l[u] + kTimeEps) return;
    for (std::size_t a = 0; a < c; ++a)
      l[a] = std::max(l[a], std::min(p.visits[cand[a]].window_close, l[u] - sep(a, u)));
  });
  // The end is reachable directly or through some visit.
  double arrive_end = r.t_begin + p.t(r.start, r.end);
  for (std::size_t a = 0; a < c; ++a)
    if (e[a] <= l[a] + kTimeEps)
      arrive_end = std::min(arrive_end, e[a] + p.visits[cand[a]].duration + p.t(p.visits[cand[a]].to, r.end));
  if (arrive_end > r.t_end + kTimeEps) infeasible_ = true;
  for (std::size_t a = 0; a < c; ++a) {
    const std::size_t i = cand[a];
    const Visit& v = p.visits[i];
    if (e[a] > l[a] + kTimeEps) continue;
    const double reward = v.reward.is_constant() ? v.reward.at(e[a]) : v.reward.max_on(e[a], std::max(e[a], l[a]));
    if (reward <= 0.0 && !shortcut(v)) continue;
    node_of_visit_[i] = static_cast<int>(nodes_.size());
    nodes_.push_back({visit_id(i), reward, e[a], std::max(e[a], l[a]), -1, -1, {}});
  }
}

}  // namespace exsched::mip
