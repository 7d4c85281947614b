// One forward labeling pass of the DSSR loop (docs/dp.md). A label is a
// partial route: its last visit, the time the robot is free at that visit's
// far end (start + duration), the reward so far, the critical resources it
// has used (a bitset) and the sum of their caps. Labels are settled in time
// order (label setting; ties: larger reward first, then creation order, so
// that a pass is deterministic). Label A dominates B at the same visit when
// A is free no later, has collected no less and has used a subset of B's
// critical resources: every extension of B is then an extension of A
// (waiting is allowed and rewards are constant), worth as much. That needs
// no triangle inequality.
#include <algorithm>
#include <cstdint>
#include <queue>
#include <vector>

#include "labeling.hpp"

namespace exsched::dp {

namespace {

struct Label {
  double t;          // free at the last visit's far end
  double start;      // start of the last visit
  double r;          // reward so far
  double capused;    // sum of res_cap over the resources in its set
  double potential;  // r plus the completion bound when created
  int visit;
  int parent;        // label index, -1: from the start
  int seen;          // labels of `visit` settled when this one was created
};

struct Item {
  double t, r;
  int id;
  bool operator<(const Item& o) const {  // top: smallest t, then largest r, then first created
    if (t != o.t) return t > o.t;
    if (r != o.r) return r < o.r;
    return id > o.id;
  }
};

class Pass {
 public:
  Pass(const Instance& in, const CompletionBound& cb, const Memory& mem, Incumbent& inc, double gap,
       const PassLimits& lim)
      : in_(in), cb_(cb), mem_(mem), inc_(inc), gap_(gap), lim_(lim),
        words_(mem.words), bits_(mem.words), settled_(static_cast<std::size_t>(in.n)), best_r_(static_cast<std::size_t>(in.n)) {}

  PassResult run() {
    threshold_ = prune_threshold(inc_, gap_);
    if (in_.direct) res_.best_relaxed = 0.0;  // the empty route
    std::vector<std::uint64_t> none(words_, 0);
    for (int w = 0; w < in_.n; ++w)
      if (!extend(-1, in_.first_arrival[static_cast<std::size_t>(w)], 0.0, 0.0, none.data(), w)) return res_;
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
      const Label x = labels_[static_cast<std::size_t>(id)];
      if (x.potential <= threshold_) {
        ++res_.pruned;
        continue;
      }
      auto& at = settled_[static_cast<std::size_t>(x.visit)];
      work += at.size() - std::min(at.size(), static_cast<std::size_t>(x.seen));
      if (dominated(x, bits(id), x.visit, static_cast<std::size_t>(x.seen))) {
        ++res_.dominated;
        continue;
      }
      at.push_back(id);
      auto& best = best_r_[static_cast<std::size_t>(x.visit)];
      best.push_back(best.empty() ? x.r : std::max(best.back(), x.r));
      if (lim_.node_limit >= 0 && *lim_.nodes >= lim_.node_limit) return stop(PassEnd::node_limit);
      ++*lim_.nodes;
      const auto v = static_cast<std::size_t>(x.visit);
      if (x.t + in_.to_end[v] - in_.duration[v] <= in_.t_end + kEps) complete(id);
      parent_bits_.assign(bits(id), bits(id) + words_);  // (a copy: extend appends to bits_)
      for (int w : in_.succ[v])
        if (!extend(id, x.t + in_.s(x.visit, w) - in_.duration[v], x.r, x.capused, parent_bits_.data(), w))
          return res_;
    }
    res_.end = PassEnd::done;
    return res_;
  }

 private:
  const std::uint64_t* bits(int id) const { return bits_.at(static_cast<std::size_t>(id)); }

  PassResult& stop(PassEnd e) {
    res_.end = e;
    return res_;
  }

  // A settled label of the same visit (from index `from` on) that dominates x.
  // (best_r_: the largest reward among the first k+1 settled labels; below x's, none of them dominates.)
  bool dominated(const Label& x, const std::uint64_t* xb, int visit, std::size_t from) const {
    const std::vector<int>& at = settled_[static_cast<std::size_t>(visit)];
    const std::vector<double>& best = best_r_[static_cast<std::size_t>(visit)];
    for (std::size_t k = at.size(); k-- > from;) {
      if (best[k] < x.r) break;
      const Label& a = labels_[static_cast<std::size_t>(at[k])];
      if (a.t > x.t || a.r < x.r) continue;
      const std::uint64_t* ab = bits(at[k]);
      const bool subset = subset_of(ab, xb, words_);
      if (subset) return true;
    }
    return false;
  }

  // Extends a partial route (label `parent`, or the start) whose robot
  // arrives at w's near end at `arrive`. False when the label budget ran out.
  bool extend(int parent, double arrive, double r, double capused, const std::uint64_t* pb, int w) {
    if ((++extensions_ & 255) == 0 && lim_.clock->expired()) {
      res_.end = PassEnd::time_limit;
      return false;
    }
    const auto uw = static_cast<std::size_t>(w);
    const int res = in_.resource[uw];
    if ((pb[static_cast<std::size_t>(res) / 64] >> (res % 64)) & 1u) return true;  // remembered: no repeat
    const double start = std::max(arrive, in_.open[uw]);
    if (start > in_.l[uw] + kEps) return true;
    const double g = cb_.at(w, start);
    if (g == kNone) return true;  // no way to the end from here
    const double rest = std::min(g - in_.reward[uw], in_.cap_total - capused - in_.res_cap[static_cast<std::size_t>(res)]);
    const double potential = r + in_.reward[uw] + rest;
    if (potential <= threshold_) {
      ++res_.pruned;
      return true;
    }
    // The new set: what w remembers of the parent's, and w's own resource.
    std::vector<std::uint64_t>& nb = scratch_;
    const double cap = remembered_set(in_, mem_, pb, w, nb);  // what w remembers of the parent's, and w itself
    const Label x{start + in_.duration[uw], start, r + in_.reward[uw], cap, potential, w, parent,
                  static_cast<int>(settled_[uw].size())};
    if (dominated(x, nb.data(), w, 0)) {
      ++res_.dominated;
      return true;
    }
    if (static_cast<long long>(labels_.size()) >= lim_.label_limit) {
      res_.end = PassEnd::label_limit;
      return false;
    }
    const int id = static_cast<int>(labels_.size());
    labels_.push_back(x);
    bits_.push(nb.data());
    heap_.push({x.t, x.r, id});
    ++res_.created;
    res_.peak = static_cast<long long>(labels_.size());
    return true;
  }

  std::vector<int> route_of(int id) const {
    std::vector<int> route;
    for (int k = id; k >= 0; k = labels_[static_cast<std::size_t>(k)].parent)
      route.push_back(labels_[static_cast<std::size_t>(k)].visit);
    std::reverse(route.begin(), route.end());
    return route;
  }

  // No resource twice on the route of label `id`.
  bool is_elementary(int id) {
    return elementary_(in_, id, [&](int k) { return labels_[static_cast<std::size_t>(k)].visit; },
                       [&](int k) { return labels_[static_cast<std::size_t>(k)].parent; });
  }

  // Label `id` can go straight to the end: a route of the relaxation.
  void complete(int id) {
    const Label& x = labels_[static_cast<std::size_t>(id)];
    if (x.r <= res_.best_relaxed && x.r <= threshold_) return;
    const bool elementary = is_elementary(id);
    if (x.r > res_.best_relaxed || (elementary && x.r >= res_.best_relaxed)) {
      res_.best_relaxed = x.r;
      res_.best_route = route_of(id);
    }
    if (elementary && x.r > threshold_) {
      Route sched;
      for (int k = id; k >= 0; k = labels_[static_cast<std::size_t>(k)].parent) {
        const Label& y = labels_[static_cast<std::size_t>(k)];
        sched.visits.push_back({visit_id(static_cast<std::size_t>(in_.visit[static_cast<std::size_t>(y.visit)])), y.start});
      }
      std::reverse(sched.visits.begin(), sched.visits.end());
      inc_.has = true;
      inc_.value = x.r;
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
  Chunked<Label> labels_;
  Chunked<std::uint64_t> bits_;  // words_ per label
  std::vector<std::vector<int>> settled_;  // per visit: settled labels, in time order
  std::vector<std::vector<double>> best_r_;  // per visit: prefix maxima of the settled labels' rewards
  std::priority_queue<Item> heap_ = reserved_heap<Item>(lim_.label_limit, in_.n);
  std::vector<std::uint64_t> parent_bits_, scratch_;
  ElementaryCheck elementary_;
  PassResult res_;
  std::size_t extensions_ = 0;  // extend() calls, for its looks at the clock
};

}  // namespace

PassResult label_pass(const Instance& in, const CompletionBound& cb, const Memory& mem, Incumbent& inc,
                      double relative_gap, const PassLimits& lim) {
  return Pass(in, cb, mem, inc, relative_gap, lim).run();
}

}  // namespace exsched::dp
