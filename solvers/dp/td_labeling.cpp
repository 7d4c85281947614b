// One forward labeling pass of the DSSR loop for time-dependent rewards
// (docs/dp.md, "Time-dependent rewards"). A label is a partial route whose
// value is a function F of time: F(t), the best reward of the route with its
// last visit started at or before t (waiting allowed anywhere), so F never
// decreases; it is -infinity before the route's earliest start. Extending by
// visit w shifts F by the step (duration + travel), adds w's reward r_w(s)
// and takes the prefix maximum over the window (pwl::extend): waiting for a
// later, better start is part of the function. Label A dominates B at the
// same visit when A's function is nowhere below B's (so A starts no later)
// and A remembers a subset of B's resources: every extension of B started
// at s is one of A started at s, worth at least as much. Labels are settled
// by earliest start (ties: larger value, then creation order).
#include <algorithm>
#include <cstdint>
#include <queue>
#include <vector>

#include "labeling.hpp"
#include "pwl.hpp"

namespace exsched::dp {

namespace {

struct TLabel {
  double t0;         // earliest start of the last visit
  double top;        // F's largest value
  double capused;    // sum of res_cap over the resources in its set
  double potential;  // the largest value plus completion, when created
  int visit, parent, seen;
  std::size_t off;   // F's points in pool_
  int npts;
};

struct QueueItem {
  double t, r;
  int id;
  bool operator<(const QueueItem& o) const {
    if (t != o.t) return t > o.t;
    if (r != o.r) return r < o.r;
    return id > o.id;
  }
};

class TdPass {
 public:
  TdPass(const Instance& in, const CompletionBound& cb, const Memory& mem, Incumbent& inc, double gap,
         const PassLimits& lim)
      : in_(in), cb_(cb), mem_(mem), inc_(inc), gap_(gap), lim_(lim), words_(mem.words), bits_(mem.words),
        settled_(static_cast<std::size_t>(in.n)), best_top_(static_cast<std::size_t>(in.n)) {}

  PassResult run() {
    threshold_ = prune_threshold(inc_, gap_);
    if (in_.direct) res_.best_relaxed = 0.0;
    std::vector<std::uint64_t> none(words_, 0);
    for (int w = 0; w < in_.n; ++w)
      if (!extend(-1, 0.0, none.data(), w)) return res_;
    // The clock is read every 4,096 units of work: a pop and the settled
    // labels its dominance test may scan (pruned and dominated pops count
    // too), and in extend() every 256 extensions (a pop on a large instance
    // extends thousands of labels, each tested against the settled ones).
    std::size_t work = 0, next_check = 4096;
    while (!heap_.empty()) {
      if (work >= next_check) {
        next_check = work + 4096;
        if (lim_.clock->expired()) return stop(PassEnd::time_limit);
      }
      ++work;
      const int id = heap_.top().id;
      heap_.pop();
      const TLabel x = labels_[static_cast<std::size_t>(id)];
      if (x.potential <= threshold_) {
        ++res_.pruned;
        continue;
      }
      auto& at = settled_[static_cast<std::size_t>(x.visit)];
      work += at.size() - std::min(at.size(), static_cast<std::size_t>(x.seen));
      if (dominated(pts(x), x.npts, bits(id), x.visit, static_cast<std::size_t>(x.seen))) {
        ++res_.dominated;
        continue;
      }
      at.push_back(id);
      auto& best = best_top_[static_cast<std::size_t>(x.visit)];
      best.push_back(best.empty() ? x.top : std::max(best.back(), x.top));
      if (lim_.node_limit >= 0 && *lim_.nodes >= lim_.node_limit) return stop(PassEnd::node_limit);
      ++*lim_.nodes;
      complete(id);
      parent_bits_.assign(bits(id), bits(id) + words_);
      for (int w : in_.succ[static_cast<std::size_t>(x.visit)])
        if (!extend(id, x.capused, parent_bits_.data(), w)) return res_;
    }
    res_.end = PassEnd::done;
    return res_;
  }

 private:
  const std::uint64_t* bits(int id) const { return bits_.at(static_cast<std::size_t>(id)); }
  const pwl::Pt* pts(const TLabel& x) const { return pool_.data() + x.off; }

  PassResult& stop(PassEnd e) {
    res_.end = e;
    return res_;
  }

  // (best_top_: the largest top among the first k+1 settled labels; below x's, none of them dominates.)
  bool dominated(const pwl::Pt* f, int nf, const std::uint64_t* xb, int visit, std::size_t from) const {
    const std::vector<int>& at = settled_[static_cast<std::size_t>(visit)];
    const std::vector<double>& best = best_top_[static_cast<std::size_t>(visit)];
    for (std::size_t k = at.size(); k-- > from;) {
      if (best[k] < f[nf - 1].v - 1e-9) break;
      const TLabel& a = labels_[static_cast<std::size_t>(at[k])];
      if (a.t0 > f[0].t || a.top < f[nf - 1].v) continue;
      const std::uint64_t* ab = bits(at[k]);
      const bool subset = subset_of(ab, xb, words_);
      if (subset && pwl::dominates(pts(a), a.npts, f, nf)) return true;
    }
    return false;
  }

  // Largest value of F plus the completion bound at the matching start:
  // F grows with the start, the reward still collectable falls.
  double potential(const pwl::Pt* f, int nf, int w, double capleft) const {
    const auto uw = static_cast<std::size_t>(w);
    const double top = f[nf - 1].v;
    const auto* front = cb_.front(w);
    if (!front) return top + capleft;
    // L descending, R ascending: of the entries with L >= l_w only the last counts (F(l_w) is its top).
    auto it = std::partition_point(front->begin(), front->end(), [&](const auto& e) { return e.first >= in_.l[uw]; });
    if (it != front->begin()) --it;
    double best = kNone;
    for (; it != front->end() && it->first >= f[0].t - kEps; ++it)
      best = std::max(best, pwl::value_at(f, nf, std::min(it->first, in_.l[uw])) +
                                std::min(it->second - in_.reward[uw], capleft));
    return best;
  }

  // Extends label `parent` (or the start, -1) to w. False when the budget ran out.
  bool extend(int parent, double capused, const std::uint64_t* pb, int w) {
    if ((++extensions_ & 255) == 0 && lim_.clock->expired()) {
      res_.end = PassEnd::time_limit;
      return false;
    }
    const auto uw = static_cast<std::size_t>(w);
    const int res = in_.resource[uw];
    if ((pb[static_cast<std::size_t>(res) / 64] >> (res % 64)) & 1u) return true;
    const Visit& v = in_.p->visits[static_cast<std::size_t>(in_.visit[uw])];
    const std::size_t off = pool_.size();
    int n = 0;
    if (parent < 0) {
      n = pwl::extend(nullptr, 0, in_.first_arrival[uw], 0.0, in_.open[uw], in_.l[uw], v.reward, pool_);
    } else {
      const TLabel& x = labels_[static_cast<std::size_t>(parent)];
      // (pool_ may move while appending: extend from a copy)
      parent_pts_.assign(pts(x), pts(x) + x.npts);
      n = pwl::extend(parent_pts_.data(), x.npts, 0.0, in_.s(x.visit, w), in_.open[uw], in_.l[uw], v.reward, pool_);
    }
    auto drop = [&] { pool_.resize(off); };
    if (n == 0) return true;
    const pwl::Pt* f = pool_.data() + off;
    const double capleft = in_.cap_total - capused - in_.res_cap[static_cast<std::size_t>(res)];
    const double pot = potential(f, n, w, capleft);
    if (pot == kNone) return drop(), true;  // no way to the end from here
    if (pot <= threshold_) {
      ++res_.pruned;
      return drop(), true;
    }
    std::vector<std::uint64_t>& nb = scratch_;
    const double cap = remembered_set(in_, mem_, pb, w, nb);  // what w remembers of the parent's, and w itself
    if (dominated(f, n, nb.data(), w, 0)) {
      ++res_.dominated;
      return drop(), true;
    }
    // The budget: labels plus the points of their functions.
    if (static_cast<long long>(labels_.size() + pool_.size()) >= lim_.label_limit) {
      drop();
      res_.end = PassEnd::label_limit;
      return false;
    }
    const TLabel x{f[0].t, f[n - 1].v, cap, pot, w, parent, static_cast<int>(settled_[uw].size()), off, n};
    const int id = static_cast<int>(labels_.size());
    labels_.push_back(x);
    bits_.push(nb.data());
    heap_.push({x.t0, x.top, id});
    ++res_.created;
    res_.peak = static_cast<long long>(labels_.size());
    return true;
  }

  bool is_elementary(int id) {
    return elementary_(in_, id, [&](int k) { return labels_[static_cast<std::size_t>(k)].visit; },
                       [&](int k) { return labels_[static_cast<std::size_t>(k)].parent; });
  }

  // Label `id` ends its route: its last visit started by the latest start that still reaches the end.
  void complete(int id) {
    const TLabel& x = labels_[static_cast<std::size_t>(id)];
    const auto uw = static_cast<std::size_t>(x.visit);
    const double latest = std::min(in_.l[uw], in_.t_end - in_.to_end[uw]);
    if (x.t0 > latest + kEps) return;
    const double value = pwl::value_at(pts(x), x.npts, std::max(latest, x.t0));
    if (value <= res_.best_relaxed && value <= threshold_) return;
    const bool elementary = is_elementary(id);
    std::vector<int> route;
    std::vector<double> start;
    double t = std::max(latest, x.t0);
    for (int k = id; k >= 0;) {  // the starts, last visit first
      const TLabel& y = labels_[static_cast<std::size_t>(k)];
      const double s = pwl::first_reach(pts(y), y.npts, pwl::value_at(pts(y), y.npts, t));
      route.push_back(y.visit);
      start.push_back(s);
      if (y.parent >= 0) t = s - in_.s(labels_[static_cast<std::size_t>(y.parent)].visit, y.visit);
      k = y.parent;
    }
    std::reverse(route.begin(), route.end());
    std::reverse(start.begin(), start.end());
    if (value > res_.best_relaxed || (elementary && value >= res_.best_relaxed)) {
      res_.best_relaxed = value;
      res_.best_route = route;
    }
    if (elementary && value > threshold_) {
      Route sched;
      for (std::size_t q = 0; q < route.size(); ++q)
        sched.visits.push_back({visit_id(static_cast<std::size_t>(in_.visit[static_cast<std::size_t>(route[q])])), start[q]});
      inc_.has = true;
      inc_.value = value;
      inc_.schedule.routes = {std::move(sched)};
      threshold_ = prune_threshold(inc_, gap_);
    }
  }

  const Instance& in_;
  const CompletionBound& cb_;
  const Memory& mem_;
  Incumbent& inc_;
  double gap_;
  PassLimits lim_;
  std::size_t words_;
  double threshold_ = kNone;
  Chunked<TLabel> labels_;
  std::vector<pwl::Pt> pool_, parent_pts_;
  Chunked<std::uint64_t> bits_;  // words_ per label
  std::vector<std::vector<int>> settled_;
  std::vector<std::vector<double>> best_top_;  // per visit: prefix maxima of the settled labels' tops
  std::priority_queue<QueueItem> heap_ = reserved_heap<QueueItem>(lim_.label_limit, in_.n);
  std::vector<std::uint64_t> parent_bits_, scratch_;
  ElementaryCheck elementary_;
  PassResult res_;
  std::size_t extensions_ = 0;  // extend() calls, for its looks at the clock
};

}  // namespace

PassResult td_label_pass(const Instance& in, const CompletionBound& cb, const Memory& mem, Incumbent& inc,
                         double relative_gap, const PassLimits& lim) {
  return TdPass(in, cb, mem, inc, relative_gap, lim).run();
}

}  // namespace exsched::dp
