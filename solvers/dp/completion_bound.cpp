// The completion bound of the labeling: a backward pass over the relaxation
// without elementarity. A backward label (w, L, R) says: a route that starts
// w at any time <= L can still reach the end in time collecting R (w's
// reward included). Its predecessor v gets L_v = min(latest start of v,
// L - sep(v, w)): waiting is allowed, so starting v earlier never hurts.
// Labels are settled in decreasing L; per visit a settled label is kept only
// when its R beats every label settled before (those have a larger L), so
// the settled labels of a visit form its front, L descending, R ascending.
// R is clamped at cap_total (no elementary route collects more), which also
// ends cycles of zero-time steps. No triangle inequality is used anywhere.
#include <algorithm>
#include <iterator>
#include <queue>
#include <vector>

#include "labeling.hpp"

namespace exsched::dp {

namespace {

struct Back {
  double L, R;
  int w;
  long long id;
  bool operator<(const Back& o) const {  // priority_queue: top = largest L, then largest R, then first
    if (L != o.L) return L < o.L;
    if (R != o.R) return R < o.R;
    return id > o.id;
  }
};

}  // namespace

CompletionBound window_bound(const Instance& in) {
  CompletionBound cb;
  cb.in_ = &in;
  cb.complete_ = false;
  return cb;
}

CompletionBound backward_bound(const Instance& in, const Deadline& clock, long long label_limit,
                               long long label_budget) {
  CompletionBound cb;
  cb.in_ = &in;
  const auto n = static_cast<std::size_t>(in.n);
  cb.front_.assign(n, {});
  std::vector<double> best(n, kNone);  // largest settled R per visit
  std::priority_queue<Back> heap = reserved_heap<Back>(label_limit, in.n);
  long long next = 0;
  for (std::size_t w = 0; w < n; ++w) {
    const double L = std::min(in.l[w], in.t_end - in.to_end[w]);
    if (L >= in.e[w] - kEps) heap.push({L, std::min(in.reward[w], in.cap_total), static_cast<int>(w), next++});
  }
  long long pops = 0;
  while (!heap.empty()) {
    // Every pop counts (also those a settled label makes redundant).
    if ((++pops & 255) == 0 && clock.expired()) return window_bound(in);
    const Back b = heap.top();
    heap.pop();
    const auto w = static_cast<std::size_t>(b.w);
    if (b.R <= best[w]) continue;  // a settled label has L >= b.L and R >= b.R
    best[w] = b.R;
    cb.front_[w].emplace_back(b.L, b.R);
    for (int v : in.pred[w]) {
      const auto uv = static_cast<std::size_t>(v);
      const double L = std::min(in.l[uv], b.L - in.s(v, b.w));
      if (L < in.e[uv] - kEps) continue;
      const double R = std::min(b.R + in.reward[uv], in.cap_total);
      if (R <= best[uv]) continue;
      if (static_cast<long long>(heap.size()) >= label_limit || (label_budget >= 0 && next >= label_budget))
        return window_bound(in);
      heap.push({L, R, v, next++});
    }
  }
  cb.labels_ = next;
  cb.complete_ = true;
  return cb;
}

double CompletionBound::at(int w, double s) const {
  const auto uw = static_cast<std::size_t>(w);
  if (!complete_) return s <= in_->l[uw] + kEps ? in_->cap_total : kNone;
  // The first entry (largest R) among those with L >= s: the front's R grows as L falls.
  const auto& f = front_[uw];
  auto it = std::partition_point(f.begin(), f.end(), [&](const std::pair<double, double>& x) { return x.first >= s - kEps; });
  if (it == f.begin()) return kNone;
  return std::prev(it)->second;
}

}  // namespace exsched::dp
