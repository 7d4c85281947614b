// The pulse search (pulse.hpp, docs/dp.md). A pulse is a partial elementary
// route: the visits so far and their starts. At a visit it propagates to
// every successor whose resource (visit or mutex group) is unused and whose
// effective latest start it can make, unless
//  - bound: the reward so far plus an upper bound on what the successor and
//    everything after it collect (completion bound, bounding table, the
//    caps of the unused resources) cannot beat the incumbent;
//  - rollback: with the route ending x, a, b and the successor c, the order
//    x, b, a, c is feasible and starts c strictly earlier. Same visits, same
//    reward, so every completion of this pulse is one of that pulse's
//    (waiting is allowed, rewards are constant). Among the optimal routes
//    the least one in (starts from the last visit backwards, lexicographic)
//    is never cut this way, so the search stays exact.
// None of it assumes the triangle inequality: steps are the instance's
// separations (duration plus travel), shortcut traversals included.
//
// The bounding table: time steps tau_0 < ... < tau_{K-1} over the effective
// windows; entry (w, k) is the best reward of an elementary route from w
// started at max(tau_k, open_w) to the end, found by the pulse itself (from
// the latest step back, so that later entries bound the deeper pulses). A
// route from w started at s >= tau_k collects no more (a later start never
// helps). An entry whose pulse runs out of pulses is bounded by the best
// route found and the potentials of the first successors left open.
// Entries the bounding phase had no time for are unknown; the completion
// bound stands in. Between the steps, probes: the search from the start with
// a budget of pulses; one that finishes ends the solve.
#include "pulse.hpp"

#include <algorithm>
#include <vector>

namespace exsched::dp {

namespace {

class Pulse {
 public:
  Pulse(const Instance& in, const CompletionBound& cb, Incumbent& inc, double gap, const PulseLimits& lim)
      : in_(in), cb_(cb), inc_(inc), gap_(gap), lim_(lim), used_(static_cast<std::size_t>(in.resources), 0) {
    const auto n = static_cast<std::size_t>(in.n);
    succ_.resize(n);
    for (std::size_t v = 0; v < n; ++v) {  // nearest successor first (ties: index), deterministic
      succ_[v] = in.succ[v];
      std::stable_sort(succ_[v].begin(), succ_[v].end(), [&](int a, int b) {
        return in.s(static_cast<int>(v), a) < in.s(static_cast<int>(v), b);
      });
    }
    for (int w = 0; w < in.n; ++w) root_.push_back(w);
    std::stable_sort(root_.begin(), root_.end(), [&](int a, int b) {
      return in.first_arrival[static_cast<std::size_t>(a)] < in.first_arrival[static_cast<std::size_t>(b)];
    });
  }

  PulseResult run() {
    if (lim_.bound_steps > 0 && in_.n > 0) bounding();
    res_.bounding_time_s = lim_.clock->elapsed_s();
    // Unless a probe finished the search (or ran into the limit and set the bound).
    if (!solved_ && res_.end == PassEnd::done) root_search(-1);
    return res_;
  }

 private:
  // The search from the start; with budget >= 0 a probe that gives up after that many pulses (false; the
  // incumbents it found are kept). True: the search is finished (the incumbent is optimal).
  bool root_search(long long budget) {
    threshold_ = prune_threshold(inc_, gap_);
    sub_ = false;
    main_cut_ = false;
    budget_ = budget;
    main_start_ = pulses_;
    // Root: the potentials of the first visits, kept for the bound on a cut.
    std::vector<double> pot(root_.size(), kNone);
    for (std::size_t q = 0; q < root_.size(); ++q) {
      const int w = root_[q];
      const double s =
          std::max(in_.first_arrival[static_cast<std::size_t>(w)], in_.open[static_cast<std::size_t>(w)]);
      if (s <= in_.l[static_cast<std::size_t>(w)] + kEps) pot[q] = potential(w, s, 0.0, 0.0, kNone);
    }
    std::size_t q = 0;
    for (; q < root_.size() && stop_ == PassEnd::done && !main_cut_; ++q) {
      if (pot[q] == kNone) continue;
      if (pot[q] <= threshold_) {
        ++res_.pruned_bound;
        continue;
      }
      const int w = root_[q];
      enter(w,
            std::max(in_.first_arrival[static_cast<std::size_t>(w)], in_.open[static_cast<std::size_t>(w)]),
            0.0, 0.0);
    }
    if (stop_ != PassEnd::done) {  // open: the root pulse that was cut (q - 1) and those after it
      res_.end = stop_;
      double b = threshold_;
      for (std::size_t k = q == 0 ? 0 : q - 1; k < root_.size(); ++k) b = std::max(b, pot[k]);
      res_.bound = b;
    }
    return stop_ == PassEnd::done && !main_cut_;
  }

  std::size_t cell(int w, int k) const {
    return static_cast<std::size_t>(w) * static_cast<std::size_t>(steps_) + static_cast<std::size_t>(k);
  }

  // The bounding table's entry for w started at s: the latest known step at or before s (nullptr: none).
  const double* entry(int w, double s) const {
    if (steps_ == 0) return nullptr;
    int k = std::min(static_cast<int>((s - tau0_) / delta_), steps_ - 1);
    for (; k >= 0; --k) {
      if (tau0_ + k * delta_ > s) continue;                // (rounding)
      if (known_[cell(w, k)]) return &table_[cell(w, k)];  // an earlier entry bounds too
    }
    return nullptr;
  }

  // An upper bound on the reward of a route that has collected r (caps of its resources: capused) and
  // starts w at s next; kNone: the end is out of reach. The cheap bounds first: a value at or below
  // `thr` is returned as soon as one shows it.
  double potential(int w, double s, double r, double capused, double thr) const {
    const auto uw = static_cast<std::size_t>(w);
    double ub = r + in_.reward[uw] +
                (in_.cap_total - capused - in_.res_cap[static_cast<std::size_t>(in_.resource[uw])]);
    if (ub <= thr) return ub;
    if (const double* t = entry(w, s)) {
      if (*t == kNone) return kNone;
      ub = std::min(ub, r + *t);
      if (ub <= thr) return ub;
    }
    const double g = cb_.at(w, s);
    if (g == kNone) return kNone;
    return std::min(ub, r + g);
  }

  // The route so far is path_; w would follow at start s: would x, b, a, w start w strictly earlier?
  bool rolled_back(int w, double s) const {
    const std::size_t d = path_.size();
    const std::size_t first = sub_ ? 1 : 0;  // a bounding pulse's first visit is fixed
    if (d < first + 2) return false;
    const int a = path_[d - 2], b = path_[d - 1];
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    double arrive_b = d >= 3 ? start_[d - 3] + in_.s(path_[d - 3], b) : in_.first_arrival[ub];
    const double sb = std::max(arrive_b, in_.open[ub]);
    if (sb > in_.l[ub] + kEps) return false;
    const double sa = std::max(sb + in_.s(b, a), in_.open[ua]);
    if (sa > in_.l[ua] + kEps) return false;
    const double sw = std::max(sa + in_.s(a, w), in_.open[static_cast<std::size_t>(w)]);
    return sw < s - 1e-9 * std::max(1.0, std::abs(s));
  }

  void tick() {
    if (lim_.node_limit >= 0 && *lim_.nodes >= lim_.node_limit) {
      stop_ = PassEnd::node_limit;
      return;
    }
    ++*lim_.nodes;
    if ((++pulses_ & 1023) == 0) {
      if (lim_.clock->expired()) stop_ = PassEnd::time_limit;
      if (sub_ && lim_.clock->elapsed_s() > bounding_until_) sub_cut_ = true;
    }
    if (sub_ && pulses_ - entry_start_ > lim_.entry_pulses) entry_cut_ = true;
    if (!sub_ && budget_ >= 0 && pulses_ - main_start_ > budget_) main_cut_ = true;
  }

  // The pulse arrives at w and starts it at s (feasible, resource unused, potential above the threshold).
  void enter(int w, double s, double r, double capused) {
    tick();
    if (stop_ != PassEnd::done || sub_cut_ || entry_cut_ || main_cut_) return;
    const auto uw = static_cast<std::size_t>(w);
    const int res = in_.resource[uw];
    const double rw = r + in_.reward[uw], cw = capused + in_.res_cap[static_cast<std::size_t>(res)];
    path_.push_back(w);
    start_.push_back(s);
    used_[static_cast<std::size_t>(res)] = 1;
    if (s + in_.to_end[uw] <= in_.t_end + kEps) complete(rw);
    // A bounding pulse's first visit whose entry runs out of pulses: the successors left open are only
    // bounded (their potentials, the entry's upper bound), not entered.
    const bool sub_root = sub_ && path_.size() == 1;
    for (int c : succ_[uw]) {
      if (stop_ != PassEnd::done || sub_cut_ || main_cut_ || (entry_cut_ && !sub_root)) break;
      const auto uc = static_cast<std::size_t>(c);
      if (used_[static_cast<std::size_t>(in_.resource[uc])]) continue;
      const double sc = std::max(s + in_.s(w, c), in_.open[uc]);
      if (sc > in_.l[uc] + kEps) {
        ++res_.pruned_window;
        continue;
      }
      const double pc = potential(c, sc, rw, cw, threshold_);
      if (pc == kNone) {
        ++res_.pruned_window;
        continue;
      }
      if (entry_cut_) {  // (sub_root)
        cut_bound_ = std::max(cut_bound_, pc);
        continue;
      }
      if (pc <= threshold_) {
        ++res_.pruned_bound;
        continue;
      }
      if (rolled_back(c, sc)) {
        ++res_.pruned_rollback;
        continue;
      }
      enter(c, sc, rw, cw);
      if (sub_root && entry_cut_) cut_bound_ = std::max(cut_bound_, pc);  // c's subtree was not finished
    }
    used_[static_cast<std::size_t>(res)] = 0;
    path_.pop_back();
    start_.pop_back();
  }

  void complete(double value) {
    if (value <= threshold_) return;
    if (sub_) {
      sub_best_ = value;
      threshold_ = value;  // the bounding pulse wants the best value, nothing within a gap of it
      return;
    }
    Route sched;
    for (std::size_t q = 0; q < path_.size(); ++q)
      sched.visits.push_back(
          {visit_id(static_cast<std::size_t>(in_.visit[static_cast<std::size_t>(path_[q])])), start_[q]});
    inc_.has = true;
    inc_.value = value;
    inc_.schedule.routes = {std::move(sched)};
    threshold_ = prune_threshold(inc_, gap_);
  }

  // The bounding phase: entries from the latest step back, while its share of the time lasts.
  void bounding() {
    double lo = in_.l[0], hi = in_.e[0];
    for (int w = 0; w < in_.n; ++w) {
      lo = std::min(lo, in_.e[static_cast<std::size_t>(w)]);
      hi = std::max(hi, in_.l[static_cast<std::size_t>(w)]);
    }
    if (!(hi > lo)) return;
    steps_ = lim_.bound_steps;
    tau0_ = lo;
    delta_ = (hi - lo) / steps_;
    table_.assign(static_cast<std::size_t>(in_.n) * static_cast<std::size_t>(steps_), kNone);
    lower_.assign(table_.size(), kNone);
    known_.assign(table_.size(), 0);
    const double now = lim_.clock->elapsed_s();
    bounding_until_ = now + lim_.bound_share * std::max(0.0, lim_.clock->remaining_s());
    sub_ = true;
    long long probe_at = 0;  // bounding pulses after which the next probe runs
    for (int k = steps_ - 1; k >= 0 && !sub_cut_ && stop_ == PassEnd::done; --k) {
      bounding_step(k);
      // A probe: the search from the start with the table so far, for a share of the bounding pulses so
      // far; the next one after twice as many (its pulses are at most ratio times the bounding's).
      const long long spent = pulses_ - res_.probe_pulses;
      if (k == 0 || lim_.probe_ratio <= 0.0 || spent < probe_at || sub_cut_ || stop_ != PassEnd::done)
        continue;
      const long long from = pulses_;
      ++res_.probes;
      const bool done = root_search(static_cast<long long>(lim_.probe_ratio * static_cast<double>(spent)));
      res_.probe_pulses += pulses_ - from;
      sub_ = true;
      main_cut_ = false;
      budget_ = -1;
      if (done || stop_ != PassEnd::done) {
        solved_ = done;
        break;
      }
      probe_at = 2 * spent;
    }
    res_.bounding_pulses = pulses_ - res_.probe_pulses;
    sub_ = false;
    sub_cut_ = false;
  }

  // The entries of step k, every visit.
  void bounding_step(int k) {
    for (int w = 0; w < in_.n && !sub_cut_ && stop_ == PassEnd::done; ++w) {
      const auto uw = static_cast<std::size_t>(w);
      const double s = std::max(tau0_ + k * delta_, in_.open[uw]);
      if (k + 1 < steps_ && known_[cell(w, k + 1)] && in_.open[uw] >= tau0_ + (k + 1) * delta_) {
        // w opens after the next step too: the same start, the same entry (no pulse).
        table_[cell(w, k)] = table_[cell(w, k + 1)];
        lower_[cell(w, k)] = lower_[cell(w, k + 1)];
        known_[cell(w, k)] = 1;
        ++res_.table_entries;
        continue;
      }
      double best = kNone;
      if (s <= in_.l[uw] + kEps && cb_.at(w, s) != kNone) {
        // A route from w started at tau_{k+1} fits when w starts earlier (waiting): the entry is at
        // least the best route the next one found, and the pulse only looks for better (exact as long
        // as it finishes).
        sub_best_ = k + 1 < steps_ && known_[cell(w, k + 1)] ? lower_[cell(w, k + 1)] : kNone;
        threshold_ = sub_best_;
        entry_start_ = pulses_;
        entry_cut_ = false;
        cut_bound_ = kNone;
        enter(w, s, 0.0, 0.0);
        best = sub_best_;
      }
      if (sub_cut_ || stop_ != PassEnd::done) break;
      // Too many pulses for this entry: the best route found and the potentials of the first successors
      // left open bound it.
      table_[cell(w, k)] = entry_cut_ ? std::max(best, cut_bound_) : best;
      lower_[cell(w, k)] = best;
      entry_cut_ = false;
      known_[cell(w, k)] = 1;
      ++res_.table_entries;
    }
  }

  const Instance& in_;
  const CompletionBound& cb_;
  Incumbent& inc_;
  double gap_;
  PulseLimits lim_;
  std::vector<std::vector<int>> succ_;
  std::vector<int> root_;
  std::vector<char> used_;
  std::vector<int> path_;
  std::vector<double> start_;
  double threshold_ = kNone;
  PassEnd stop_ = PassEnd::done;
  long long pulses_ = 0;
  // The bounding table and phase.
  int steps_ = 0;
  double tau0_ = 0.0, delta_ = 1.0;
  std::vector<double> table_, lower_;  // per entry: an upper bound (used), the best route found (a seed)
  std::vector<char> known_;
  bool sub_ = false, sub_cut_ = false, entry_cut_ = false;
  long long entry_start_ = 0;
  double sub_best_ = kNone, bounding_until_ = 0.0, cut_bound_ = kNone;
  // Probes of the search from the start between the steps.
  bool main_cut_ = false, solved_ = false;
  long long budget_ = -1, main_start_ = 0;
  PulseResult res_;
};

}  // namespace

PulseResult pulse_search(const Instance& in, const CompletionBound& cb, Incumbent& inc, double relative_gap,
                         const PulseLimits& lim) {
  return Pulse(in, cb, inc, relative_gap, lim).run();
}

}  // namespace exsched::dp
