// window-split: the caller's problem with each wide window's visit as copies
// on consecutive sub-windows (see the GapModel constructor).
#include "exsched/mip/gap_model.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace exsched::mip {

namespace {
// window-split: at most this many copies of one visit (a tiny share would
// otherwise make the model quadratic in thousands of copies).
constexpr int kMaxCopies = 20;
}  // namespace

void GapModel::split_windows(const Problem& p, double share) {
  const Robot& r = p.robots[0];
  const double width_max = share * (r.t_end - r.t_begin);
  if (!(width_max > 0.0)) return;
  int next_group = 0;
  for (const Visit& v : p.visits) next_group = std::max(next_group, v.mutex + 1);
  auto split = std::make_unique<Problem>(p);
  split->visits.clear();
  copies_.assign(p.visits.size(), {});
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    // Clipped to the interval only: bounds from travel could cut off a
    // shortcut's starts (see the label setting in gap_windows.cpp).
    const double lo = std::max(v.window_open, r.t_begin), hi = std::min(v.window_close, r.t_end);
    const double pieces = v.reward.is_constant() && !v.required && hi > lo ? std::ceil((hi - lo) / width_max - 1e-9) : 1.0;
    const int n = static_cast<int>(std::min(pieces, static_cast<double>(kMaxCopies)));
    const int group = n > 1 && v.mutex < 0 ? next_group++ : v.mutex;
    if (n > 1) ++visits_split_;
    for (int q = 0; q < n; ++q) {
      Visit c = v;
      if (n > 1) {
        c.name.push_back('#');
        c.name.append(std::to_string(q));
        c.window_open = lo + (hi - lo) * q / n;
        c.window_close = q + 1 == n ? hi : lo + (hi - lo) * (q + 1) / n;
        c.mutex = group;
      }
      copies_[i].push_back(static_cast<int>(split->visits.size()));
      original_.push_back(visit_id(i));
      split->visits.push_back(std::move(c));
    }
  }
  if (visits_split_ == 0) {
    copies_.clear();
    original_.clear();
    return;
  }
  split_ = std::move(split);
  p_ = split_.get();
}

}  // namespace exsched::mip
