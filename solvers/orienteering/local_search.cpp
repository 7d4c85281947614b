#include "exsched/orienteering/local_search.hpp"

#include <algorithm>
#include <vector>

#include "exsched/orienteering/segment.hpp"
#include "exsched/orienteering/team_moves.hpp"

namespace exsched::orienteering {

namespace {

// Applies positions [a, b) := middle to tour r when it saves travel and keeps
// the reward. The moves screen candidates in O(1); this exact check of the
// one about to be applied (O(b - a)) also guarantees that the search cannot
// cycle.
bool apply_if_better(Solution& s, std::size_t r, std::size_t a, std::size_t b,
                     const std::vector<Node>& middle) {
  const SpliceEval e = s.tour(r).evaluate(a, b, middle);
  if (!e.feasible || e.reward_delta < 0.0 || !(e.travel_delta < -kTravelGain)) return false;
  s.splice(r, a, b, middle);
  return true;
}

std::vector<Node> run(const Tour& t, std::size_t a, std::size_t b) {
  return std::vector<Node>(t.visits().begin() + static_cast<std::ptrdiff_t>(a),
                           t.visits().begin() + static_cast<std::ptrdiff_t>(b));
}

}  // namespace

bool two_opt(Solution& s, std::size_t r) {
  const GapData& d = s.data();
  const Tour& t = s.tour(r);
  const std::size_t n = t.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Segment rev = Segment::of(d, t[i]);  // t[j], t[j-1], ..., t[i]
    Time inner_old = 0.0, inner_new = 0.0;
    const std::size_t before = t.site_before(i);
    for (std::size_t j = i + 1; j < n; ++j) {
      inner_old += d.travel(d.to(t[j - 1]), d.from(t[j]));
      inner_new += d.travel(d.to(t[j]), d.from(t[j - 1]));
      rev = Segment::of(d, t[j]).then(d, rev);
      if (!rev.ok) break;  // prepending more visits cannot repair it
      const std::size_t after = t.site_at(j + 1);
      const Time delta = d.travel(before, d.from(t[j])) + inner_new + d.travel(d.to(t[i]), after) -
                         d.travel(before, d.from(t[i])) - inner_old - d.travel(d.to(t[j]), after);
      if (!(delta < -kTravelGain) || !t.fits(i, j + 1, rev)) continue;
      std::vector<Node> middle = run(t, i, j + 1);
      std::vector<Node> reversed(middle.rbegin(), middle.rend());
      if (apply_if_better(s, r, i, j + 1, reversed)) return true;
    }
  }
  return false;
}

bool swap_pair(Solution& s, std::size_t r) {
  const GapData& d = s.data();
  const Tour& t = s.tour(r);
  const std::size_t n = t.size();
  for (std::size_t i = 0; i + 2 < n; ++i) {
    const Segment first = Segment::of(d, t[i]);
    const std::size_t before = t.site_before(i);
    Segment inner;  // t[i+1 .. j)
    for (std::size_t j = i + 2; j < n; ++j) {
      inner = inner.then(d, Segment::of(d, t[j - 1]));
      if (!inner.ok) break;
      const Segment mid = Segment::of(d, t[j]).then(d, inner).then(d, first);
      const std::size_t after = t.site_at(j + 1);
      const Time old_legs = d.travel(before, d.from(t[i])) + d.travel(d.to(t[i]), d.from(t[i + 1])) +
                            d.travel(d.to(t[j - 1]), d.from(t[j])) + d.travel(d.to(t[j]), after);
      const Time new_legs = d.travel(before, d.from(t[j])) + d.travel(d.to(t[j]), d.from(t[i + 1])) +
                            d.travel(d.to(t[j - 1]), d.from(t[i])) + d.travel(d.to(t[i]), after);
      if (!(new_legs - old_legs < -kTravelGain) || !t.fits(i, j + 1, mid)) continue;
      std::vector<Node> middle = run(t, i, j + 1);
      std::swap(middle.front(), middle.back());
      if (apply_if_better(s, r, i, j + 1, middle)) return true;
    }
  }
  return false;
}

bool relocate(Solution& s, std::size_t r, std::size_t max_chain) {
  const GapData& d = s.data();
  const Tour& t = s.tour(r);
  const std::size_t n = t.size();
  for (std::size_t c = 1; c <= max_chain && c < n; ++c) {
    for (std::size_t i = 0; i + c <= n; ++i) {
      Segment chain;
      for (std::size_t k = i; k < i + c; ++k) chain = chain.then(d, Segment::of(d, t[k]));
      const std::size_t head = d.from(t[i]), tail = d.to(t[i + c - 1]);
      // Later: positions [i, p) become t[i+c .. p) then the chain.
      Segment inner;
      for (std::size_t p = i + c + 1; p <= n; ++p) {
        inner = inner.then(d, Segment::of(d, t[p - 1]));
        if (!inner.ok) break;
        const std::size_t before = t.site_before(i), after = t.site_at(p);
        const Time old_legs = d.travel(before, head) + d.travel(tail, d.from(t[i + c])) +
                              d.travel(d.to(t[p - 1]), after);
        const Time new_legs = d.travel(before, d.from(t[i + c])) + d.travel(d.to(t[p - 1]), head) +
                              d.travel(tail, after);
        if (!(new_legs - old_legs < -kTravelGain) || !t.fits(i, p, inner.then(d, chain))) continue;
        std::vector<Node> middle = run(t, i + c, p);
        for (std::size_t k = i; k < i + c; ++k) middle.push_back(t[k]);
        if (apply_if_better(s, r, i, p, middle)) return true;
      }
      // Earlier: positions [p, i+c) become the chain then t[p .. i).
      inner = Segment();
      for (std::size_t p = i; p-- > 0;) {
        inner = Segment::of(d, t[p]).then(d, inner);
        if (!inner.ok) break;
        const std::size_t before = t.site_before(p), after = t.site_at(i + c);
        const Time old_legs = d.travel(before, d.from(t[p])) + d.travel(d.to(t[i - 1]), head) +
                              d.travel(tail, after);
        const Time new_legs = d.travel(before, head) + d.travel(tail, d.from(t[p])) +
                              d.travel(d.to(t[i - 1]), after);
        if (!(new_legs - old_legs < -kTravelGain) || !t.fits(p, i + c, chain.then(d, inner))) continue;
        std::vector<Node> middle = run(t, i, i + c);
        for (std::size_t k = p; k < i; ++k) middle.push_back(t[k]);
        if (apply_if_better(s, r, p, i + c, middle)) return true;
      }
    }
  }
  return false;
}

bool replace(Solution& s, const Deadline& deadline) {
  const GapData& d = s.data();
  const bool exact = !d.constant_rewards();
  // The unscheduled visits by best reward, highest first: the scan for one
  // removal stops at the first that cannot beat the best gain found.
  std::vector<Node> order;
  for (Node v : d.candidates())
    if (!s.scheduled(v)) order.push_back(v);
  std::stable_sort(order.begin(), order.end(), [&](Node a, Node b) { return d.best_reward(a) > d.best_reward(b); });
  Tour without(d, 0);
  for (std::size_t r = 0; r < s.tours(); ++r) {
    const Tour& t = s.tour(r);
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (deadline.expired()) return false;
      const Node u = t[k];
      without = t;
      without.erase(k, k + 1);
      if (!without.feasible()) continue;  // see shake.cpp: a removal can be infeasible
      const double removal = without.reward() - t.reward();
      double best_gain = kEps;
      Time best_shift = 0.0;
      Node best_v = -1;
      std::size_t best_pos = 0;
      // u's own mutex partner (unscheduled, so in `order`) may come in for it.
      for (Node v : order) {
        if (!(d.best_reward(v) + removal > best_gain)) break;
        if (!s.can_add(v, u)) continue;
        for (std::size_t pos = 0; pos <= without.size(); ++pos) {
          if (without.depart_before(pos) > d.close(v) + kEps) break;
          Time start = 0.0, shift = 0.0;
          if (!without.insertion_fits(pos, v, start, shift)) continue;
          const double gain =
              removal + (exact ? without.evaluate_insert(pos, v).reward_delta : d.reward(v, start));
          if (gain > best_gain + kEps || (best_v >= 0 && gain > best_gain - kEps && shift < best_shift)) {
            best_gain = gain;
            best_shift = shift;
            best_v = v;
            best_pos = pos;
          }
        }
      }
      if (best_v < 0) continue;
      s.erase(r, k, k + 1);
      s.insert(r, best_pos, best_v);
      return true;
    }
  }
  return false;
}

bool save_travel(Solution& s, const Deadline& deadline, const LocalSearchOptions& opt, MoveCounts& counts) {
  bool moved = false;
  for (bool again = true; again && !deadline.expired();) {
    again = false;
    for (std::size_t r = 0; r < s.tours() && !deadline.expired(); ++r) {
      if (s.settled(r)) continue;  // unchanged since it was at a local optimum
      for (;;) {
        if (two_opt(s, r)) {
          counts.two_opt += 1;
        } else if (swap_pair(s, r)) {
          counts.swap += 1;
        } else if (relocate(s, r, opt.max_chain)) {
          counts.relocate += 1;
        } else if (segment_swap(s, r, opt.segment_length)) {
          counts.segment_swap += 1;
        } else {
          break;
        }
        moved = true;
        if (deadline.expired()) break;
      }
      if (!deadline.expired()) s.settle(r);
    }
    if (!opt.between_tours) break;
    // Between tours, then back to the moves within each tour if any applied.
    for (std::size_t r1 = 0; r1 < s.tours(); ++r1) {
      for (std::size_t r2 = r1 + 1; r2 < s.tours() && !deadline.expired(); ++r2) {
        if (s.settled(r1, r2)) continue;
        for (;;) {
          if (trade(s, r1, r2, opt.segment_length)) {
            counts.trade += 1;
          } else if (two_opt_star(s, r1, r2)) {
            counts.two_opt_star += 1;
          } else {
            break;
          }
          moved = again = true;
          if (deadline.expired()) break;
        }
        if (!deadline.expired()) s.settle(r1, r2);
      }
    }
  }
  return moved;
}

void local_search(Solution& s, const Deadline& deadline, const LocalSearchOptions& opt,
                  MoveCounts& counts) {
  counts.insert += static_cast<double>(insert_greedy(s, deadline, opt.repair));
  while (!deadline.expired()) {
    if (save_travel(s, deadline, opt, counts)) {
      const std::size_t k = insert_greedy(s, deadline, opt.insert);
      counts.insert += static_cast<double>(k);
      if (k > 0) continue;
    }
    if (!opt.replace || deadline.expired() || !replace(s, deadline)) break;
    counts.replace += 1;
    counts.insert += static_cast<double>(insert_greedy(s, deadline, opt.insert));
  }
}

}  // namespace exsched::orienteering
