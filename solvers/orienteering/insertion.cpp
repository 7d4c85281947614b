#include "exsched/orienteering/insertion.hpp"

#include <algorithm>

namespace exsched::orienteering {

Insertion best_insertion(const Solution& s, Node v, bool shift_at_least_duration) {
  const GapData& d = s.data();
  const bool exact = !d.constant_rewards();  // later visits' rewards move too
  Insertion best;
  best.visit = v;
  for (std::size_t r = 0; r < s.tours(); ++r) {
    const Tour& t = s.tour(r);
    for (std::size_t pos = 0; pos <= t.size(); ++pos) {
      // Departures only get later along a tour: once the robot leaves after
      // the window closes, no later position can work either.
      if (t.depart_before(pos) > d.close(v) + kEps) break;
      Time start = 0.0, shift = 0.0;
      if (!t.insertion_fits(pos, v, start, shift)) continue;
      const double gain = exact ? t.evaluate_insert(pos, v).reward_delta : d.reward(v, start);
      if (!(gain > kEps)) continue;
      const double ratio = insertion_ratio(gain, shift_at_least_duration ? std::max(shift, d.duration(v)) : shift);
      const bool tie_wins = shift_at_least_duration && ratio == best.ratio && shift < best.shift;
      if (!best.found || ratio > best.ratio || tie_wins) {
        best.found = true;
        best.tour = r;
        best.pos = pos;
        best.gain = gain;
        best.shift = shift;
        best.ratio = ratio;
      }
    }
  }
  return best;
}

std::size_t insert_greedy(Solution& s, const Deadline& deadline, const InsertOptions& opt) {
  const GapData& d = s.data();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // With the duration floor and constant rewards, no insertion of v has a
  // ratio above reward(v)^2 / duration(v) (noise only lowers it): trying the
  // candidates in that order, a pass can stop at the first whose bound is
  // below the best ratio found. Same choice as trying them all.
  const bool bounded = opt.shift_at_least_duration && d.constant_rewards();
  std::vector<Node> order;
  std::vector<double> bound;
  if (bounded) {
    order = d.candidates();
    bound.resize(d.size(), 0.0);
    for (Node v : order)
      bound[static_cast<std::size_t>(v)] = insertion_ratio(d.best_reward(v), d.duration(v));
    std::stable_sort(order.begin(), order.end(), [&](Node a, Node b) {
      return bound[static_cast<std::size_t>(a)] > bound[static_cast<std::size_t>(b)];
    });
  }
  // With skip_misfits, a visit that fits nowhere stays out for the rest of
  // this step (see InsertOptions).
  std::vector<Node> candidates = bounded ? std::move(order) : d.candidates();
  std::size_t inserted = 0;
  while (!deadline.expired()) {
    Insertion best;
    double best_score = 0.0;
    std::size_t ties = 0;  // equal ratios seen besides `best` (random tie-breaking)
    std::size_t kept = 0, i = 0;
    for (; i < candidates.size(); ++i) {
      const Node v = candidates[i];
      if (bounded && best.found && bound[static_cast<std::size_t>(v)] < best_score) break;
      if (!s.can_add(v) || (opt.tabu && (*opt.tabu)[static_cast<std::size_t>(v)])) {
        if (!opt.skip_misfits) candidates[kept++] = v;
        continue;
      }
      const Insertion c = best_insertion(s, v, opt.shift_at_least_duration);
      if (!opt.skip_misfits || c.found) candidates[kept++] = v;
      if (!c.found) continue;
      double score = c.ratio;
      if (opt.noise > 0.0 && opt.rng) score *= 1.0 - opt.noise * unit(*opt.rng);
      bool wins = !best.found || score > best_score;
      if (wins) {
        ties = 0;
      } else if (opt.shift_at_least_duration && score == best_score) {
        if (opt.rng) {
          ++ties;  // uniform over the equal ones: the k-th replaces `best` with probability 1/k
          wins = std::uniform_int_distribution<std::size_t>(0, ties)(*opt.rng) == 0;
        } else {
          wins = c.shift < best.shift;
        }
      }
      if (wins) {
        best = c;
        best_score = score;
      }
    }
    for (; i < candidates.size(); ++i) candidates[kept++] = candidates[i];
    candidates.resize(kept);
    if (!best.found) break;
    s.insert(best.tour, best.pos, best.visit);
    ++inserted;
  }
  return inserted;
}

}  // namespace exsched::orienteering
