// Exact TSPTW by forward dynamic programming over (visited set, last visit).
#include "tsptw.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

namespace exsched::dp {

namespace {

constexpr double kTol = 1e-9;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

struct TsptwLabel {
  double t = 0.0;     // completion time of `last` (its end site reached, service done)
  double c = 0.0;     // travel so far
  double rest = 0.0;  // sum of the cheapest incoming steps of the unvisited visits
  int last = -1;      // -1: the robot's start
  int parent = -1;    // index in the chain of every label kept
};

class Search {
 public:
  Search(const Problem& p, double incumbent, const TsptwLimits& lim)
      : p_(p), n_(static_cast<int>(p.visits.size())), words_(static_cast<std::size_t>((n_ + 63) / 64)),
        ub_(incumbent), lim_(lim) {
    const Robot& r = p.robots[0];
    start_ = idx(r.start), end_ = idx(r.end), t_begin_ = r.t_begin, t_end_ = r.t_end;
    // The setup is O(sites^3 + n^2): it watches the clock too (the limit
    // counts from the call, and sites can number thousands).
    if (!shortest_paths()) return;
    min_in_.assign(static_cast<std::size_t>(n_), kInf);
    min_end_ = kInf;
    for (int j = 0; j < n_; ++j) {
      if ((j & 31) == 0 && expired()) return;
      double m = tt(start_, from(j));
      for (int i = 0; i < n_; ++i)
        if (i != j) m = std::min(m, tt(to(i), from(j)));
      min_in_[ux(j)] = m;
      min_end_ = std::min(min_end_, tt(to(j), end_));
    }
  }

  TsptwResult run() {
    TsptwResult res;
    if (interrupted_) {  // the setup ran out of time: no label yet, travel >= 0 is the bound
      res.status = Status::time_limit;
      res.message = "the time limit ran out in the setup (shortest paths between the sites)";
      return finish(res);
    }
    TsptwLabel root;
    root.t = t_begin_;
    for (double m : min_in_) root.rest += m;
    chain_.push_back(root);
    std::vector<int> cur = {0};
    std::vector<std::uint64_t> cur_sets(words_, 0);
    double bound = 0.0;
    for (int layer = 0; layer < n_; ++layer) {
      // Every complete route passes through a label of this layer or one it
      // dominates (earlier and cheaper): the cheapest completion is a bound.
      double layer_bound = kInf;
      for (int li : cur) layer_bound = std::min(layer_bound, chain_[ux(li)].c + chain_[ux(li)].rest + min_end_);
      bound = std::max(bound, std::min(layer_bound, ub_));
      next_.clear(), next_sets_.clear(), buckets_.clear();
      for (std::size_t k = 0; k < cur.size(); ++k) {
        const std::uint64_t* set = &cur_sets[k * words_];
        if (const auto stop = expand(cur[k], set, layer + 1 == n_)) {
          res.status = *stop;
          res.bound = bound;
          res.layers = layer;
          res.message = stop == Status::node_limit && lim_.node_limit < 0
                            ? "label budget reached (label-limit " + std::to_string(static_cast<long long>(lim_.label_limit)) + ")"
                            : "";
          return finish(res);
        }
      }
      // Keep the labels no later one dominated; their sets go with them.
      cur.clear(), cur_sets.clear();
      for (std::size_t k = 0; k < next_.size(); ++k) {
        if (dead_[ux(next_[k])]) continue;
        cur.push_back(next_[k]);
        cur_sets.insert(cur_sets.end(), next_sets_.begin() + static_cast<std::ptrdiff_t>(k * words_),
                        next_sets_.begin() + static_cast<std::ptrdiff_t>((k + 1) * words_));
      }
      res.layers = layer + 1;
      if (cur.empty()) break;
    }
    // Complete routes: the step to the end.
    int best = -1;
    double best_c = ub_;
    if (n_ == 0) {
      best = 0;
      best_c = tt(start_, end_);
    } else {
      for (int li : cur) {
        const TsptwLabel& L = chain_[ux(li)];
        const double step = tt(to_site(L.last), end_);
        if (L.t + step > t_end_ + kTol) continue;
        if (L.c + step < best_c - kTol) best = li, best_c = L.c + step;
      }
    }
    if (best >= 0) {
      res.found_better = true;
      res.travel = best_c;
      for (int li = best; li > 0; li = chain_[ux(li)].parent) res.order.push_back(chain_[ux(li)].last);
      std::reverse(res.order.begin(), res.order.end());
    }
    res.status = best >= 0 || std::isfinite(ub_) ? Status::optimal : Status::infeasible;
    res.bound = best >= 0 ? best_c : ub_;
    return finish(res);
  }

 private:
  static std::size_t ux(int i) { return static_cast<std::size_t>(i); }
  std::size_t from(int v) const { return idx(p_.visits[ux(v)].from); }
  std::size_t to(int v) const { return idx(p_.visits[ux(v)].to); }
  double tt(std::size_t a, std::size_t b) const { return p_.t(site_id(a), site_id(b)); }
  double sp(std::size_t a, std::size_t b) const { return sp_[a * sites_ + b]; }
  std::size_t to_site(int v) const { return v < 0 ? start_ : to(v); }

  // Shortest travel between sites (Floyd-Warshall): a lower bound on the
  // travel of any way from one site to another through visits.
  // False when the clock ran out (checked once per pivot site, O(sites^2) apart).
  bool shortest_paths() {
    sites_ = p_.sites.size();
    sp_.assign(sites_ * sites_, 0.0);
    for (std::size_t a = 0; a < sites_; ++a)
      for (std::size_t b = 0; b < sites_; ++b) sp_[a * sites_ + b] = tt(a, b);
    for (std::size_t k = 0; k < sites_; ++k) {
      if (expired()) return false;
      for (std::size_t a = 0; a < sites_; ++a) {
        const double ak = sp_[a * sites_ + k];
        for (std::size_t b = 0; b < sites_; ++b) sp_[a * sites_ + b] = std::min(sp_[a * sites_ + b], ak + sp_[k * sites_ + b]);
      }
    }
    return true;
  }

  bool expired() {
    if (lim_.clock && lim_.clock->expired()) interrupted_ = true;
    return interrupted_;
  }

  static bool has(const std::uint64_t* set, int j) { return (set[ux(j) / 64] >> (ux(j) % 64)) & 1U; }

  // Extends label `li` (visited set `set`) by every unvisited visit.
  std::optional<Status> expand(int li, const std::uint64_t* set, bool last_layer) {
    const TsptwLabel L = chain_[ux(li)];
    const std::size_t at = to_site(L.last);
    for (int j = 0; j < n_; ++j) {
      if (has(set, j)) continue;
      if ((++extensions_ & 1023) == 0 && lim_.clock && lim_.clock->expired()) return Status::time_limit;
      if (lim_.node_limit >= 0 && extensions_ > lim_.node_limit) return Status::node_limit;
      const Visit& v = p_.visits[ux(j)];
      const double step = tt(at, from(j));
      const double s = std::max(L.t + step, v.window_open);
      if (s > v.window_close + kTol) continue;
      TsptwLabel x;
      x.t = s + v.duration;
      x.c = L.c + step;
      x.rest = L.rest - min_in_[ux(j)];
      x.last = j;
      x.parent = li;
      const double to_end = last_layer ? tt(to(j), end_) : min_end_;
      if (x.c + std::max(0.0, x.rest) + to_end >= ub_ - kTol) {
        ++pruned_;
        continue;
      }
      if (!reachable(x, set, j, last_layer)) {
        ++eliminated_;
        continue;
      }
      insert(x, set, j);
      if (static_cast<double>(chain_.size()) > lim_.label_limit) return Status::node_limit;
    }
    return std::nullopt;
  }

  // Every unvisited visit can still start by its close, and the end can
  // still be reached by t_end.
  bool reachable(const TsptwLabel& x, const std::uint64_t* set, int j, bool last_layer) const {
    const std::size_t here = to(j);
    if (x.t + (last_layer ? tt(here, end_) : sp(here, end_)) > t_end_ + kTol) return false;
    for (int k = 0; k < n_; ++k)
      if (k != j && !has(set, k) && x.t + sp(here, from(k)) > p_.visits[ux(k)].window_close + kTol) return false;
    return true;
  }

  void insert(const TsptwLabel& x, const std::uint64_t* set, int j) {
    scratch_.assign(set, set + words_);
    scratch_[ux(j) / 64] |= std::uint64_t{1} << (ux(j) % 64);
    std::uint64_t h = mix(static_cast<std::uint64_t>(j));
    for (std::uint64_t w : scratch_) h = mix(h ^ w);
    std::vector<int>& bucket = buckets_[h];
    for (int k : bucket) {
      const int li = next_[ux(k)];
      if (dead_[ux(li)]) continue;
      const TsptwLabel& y = chain_[ux(li)];
      if (y.last != j || !std::equal(scratch_.begin(), scratch_.end(), next_sets_.begin() + static_cast<std::ptrdiff_t>(ux(k) * words_)))
        continue;
      if (y.t <= x.t + kTol && y.c <= x.c + kTol) {
        ++dominated_;
        return;
      }
      if (x.t <= y.t + kTol && x.c <= y.c + kTol) dead_[ux(li)] = 1, ++dominated_;
    }
    bucket.push_back(static_cast<int>(next_.size()));
    next_.push_back(static_cast<int>(chain_.size()));
    next_sets_.insert(next_sets_.end(), scratch_.begin(), scratch_.end());
    chain_.push_back(x);
    dead_.push_back(0);
    ++created_;
    peak_ = std::max(peak_, static_cast<long long>(chain_.size()));
  }

  TsptwResult& finish(TsptwResult& r) const {
    r.created = created_, r.dominated = dominated_, r.eliminated = eliminated_, r.pruned = pruned_;
    r.extensions = extensions_, r.peak = peak_;
    return r;
  }

  const Problem& p_;
  int n_;
  std::size_t words_;
  double ub_;
  TsptwLimits lim_;
  std::size_t start_ = 0, end_ = 0;
  double t_begin_ = 0.0, t_end_ = 0.0;
  std::size_t sites_ = 0;
  std::vector<double> sp_, min_in_;
  double min_end_ = 0.0;
  std::vector<TsptwLabel> chain_;
  std::vector<char> dead_ = {0};
  std::vector<int> next_;
  std::vector<std::uint64_t> next_sets_, scratch_;
  std::unordered_map<std::uint64_t, std::vector<int>> buckets_;
  long long created_ = 0, dominated_ = 0, eliminated_ = 0, pruned_ = 0, extensions_ = 0, peak_ = 1;
  bool interrupted_ = false;  // the setup stopped at the deadline
};

}  // namespace

std::string tsptw_unsupported(const Problem& p) {
  if (p.robots.size() != 1) return "one robot only (the problem has " + std::to_string(p.robots.size()) + ")";
  if (p.objectives.empty() || p.objectives.front().kind != ObjectiveKind::travel_time)
    return "the first objective must be travel_time";
  for (const Visit& v : p.visits) {
    if (!v.required) return "visit '" + v.name + "' is optional: every visit must be required";
    if (v.mutex >= 0) return "visit '" + v.name + "' is in a mutex group";
  }
  if (!std::isfinite(p.robots[0].t_begin) || !std::isfinite(p.robots[0].t_end))
    return "the robot's interval must be finite";
  return "";
}

TsptwResult tsptw_solve(const Problem& p, double incumbent, const TsptwLimits& limits) {
  return Search(p, incumbent, limits).run();
}

}  // namespace exsched::dp
