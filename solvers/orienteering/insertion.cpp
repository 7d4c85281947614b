#include "exsched/orienteering/insertion.hpp"

#include <algorithm>
#include <numeric>

namespace exsched::orienteering {

namespace {

// At most this many chains per solve (a guard against dense graphs of
// traversals; the 95 office gaps of results/orienteering have 96 on average,
// at most 288, at length 4).
constexpr std::size_t kMaxChains = 1u << 16;

// Whether some robot can do the run alone: reach its first visit in time and
// its own end site after the last.
bool alone_fits(const GapData& d, const Segment& seg) {
  for (std::size_t r = 0; r < d.robots(); ++r) {
    const RobotEnds& e = d.robot(r);
    const Time arrive = e.t_begin + d.travel(e.start, seg.first_site);
    if (arrive > seg.L + kEps) continue;
    if (std::max(arrive, seg.A) + seg.B + d.travel(seg.last_site, e.end) <= e.t_end + kEps) return true;
  }
  return false;
}

// Keeps position (r, pos) in `best` when its ratio is higher, or (with the
// duration floor) equal at a smaller Shift.
void keep_better(Insertion& best, std::size_t r, std::size_t pos, double gain, Time shift, double ratio, bool floor) {
  const bool tie_wins = floor && ratio == best.ratio && shift < best.shift;
  if (best.found && !(ratio > best.ratio) && !tie_wins) return;
  best.found = true;
  best.tour = r;
  best.pos = pos;
  best.gain = gain;
  best.shift = shift;
  best.ratio = ratio;
}

// The best place for chain `c` (as best_insertion for one visit).
Insertion best_chain_insertion(const Solution& s, const Chains& ch, std::size_t c, bool floor) {
  const GapData& d = s.data();
  const bool exact = !d.constant_rewards();
  const Segment& seg = ch.segment(c);
  const std::span<const Node> nodes = ch.chain(c);
  Insertion best;
  best.visit = nodes.front();
  best.chain = static_cast<int>(c);
  for (std::size_t r = 0; r < s.tours(); ++r) {
    const Tour& t = s.tour(r);
    for (std::size_t pos = 0; pos <= t.size(); ++pos) {
      // As for one visit: arrivals only get later along the tour.
      if (t.depart_before(pos) > seg.L + kEps) break;
      Time shift = 0.0;
      if (!t.fits(pos, pos, seg, &shift)) continue;
      double gain = ch.best_reward(c);
      if (exact) {
        const SpliceEval e = t.evaluate(pos, pos, nodes);
        if (!e.feasible) continue;
        gain = e.reward_delta;
      }
      if (!(gain > kEps)) continue;
      keep_better(best, r, pos, gain, shift, insertion_ratio(gain, floor ? std::max(shift, ch.duration(c)) : shift),
                  floor);
    }
  }
  return best;
}

}  // namespace

Chains::Chains(const GapData& d, std::size_t max_length) {
  if (max_length < 2) return;
  // Traversals by near end, so that the successors of a visit are one range.
  std::vector<Node> trav;
  for (Node v : d.candidates())
    if (d.from(v) != d.to(v)) trav.push_back(v);
  std::stable_sort(trav.begin(), trav.end(), [&](Node a, Node b) { return d.from(a) < d.from(b); });
  std::vector<Node> path;
  std::vector<Segment> run;  // run[i]: path[0..i] as one segment
  const auto extend = [&](auto&& self) -> void {
    if (seg_.size() >= kMaxChains) return;
    const Node last = path.back();
    if (path.size() >= 2 && alone_fits(d, run.back())) {
      nodes_.insert(nodes_.end(), path.begin(), path.end());
      begin_.push_back(static_cast<std::uint32_t>(nodes_.size()));
      seg_.push_back(run.back());
      double reward = 0.0;
      Time duration = 0.0;
      for (Node v : path) {
        reward += d.best_reward(v);
        duration += d.duration(v);
      }
      reward_.push_back(reward);
      duration_.push_back(duration);
    }
    if (path.size() >= max_length) return;
    const auto lo = std::lower_bound(trav.begin(), trav.end(), d.to(last),
                                     [&](Node a, std::size_t site) { return d.from(a) < site; });
    for (auto it = lo; it != trav.end() && d.from(*it) == d.to(last); ++it) {
      const Node w = *it;
      const bool clash = std::any_of(path.begin(), path.end(), [&](Node u) {
        return u == w || (d.group(u) >= 0 && d.group(u) == d.group(w));
      });
      if (clash) continue;
      const Segment joined = run.back().then(d, Segment::of(d, w));
      if (!joined.ok) continue;  // a longer run cannot meet the windows either
      path.push_back(w);
      run.push_back(joined);
      self(self);
      path.pop_back();
      run.pop_back();
    }
  };
  for (Node v : trav) {
    path.assign(1, v);
    run.assign(1, Segment::of(d, v));
    extend(extend);
  }
  // Highest bound first (stable: ties stay in the order of enumeration).
  std::vector<std::uint32_t> order(seg_.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<double> bound(seg_.size());
  for (std::size_t c = 0; c < seg_.size(); ++c) bound[c] = insertion_ratio(reward_[c], duration_[c]);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return bound[a] > bound[b]; });
  Chains sorted;
  for (std::uint32_t c : order) {
    const std::span<const Node> members = chain(c);
    sorted.nodes_.insert(sorted.nodes_.end(), members.begin(), members.end());
    sorted.begin_.push_back(static_cast<std::uint32_t>(sorted.nodes_.size()));
    sorted.seg_.push_back(seg_[c]);
    sorted.reward_.push_back(reward_[c]);
    sorted.duration_.push_back(duration_[c]);
  }
  *this = std::move(sorted);
}

std::vector<Node> bounded_order(const GapData& d) {
  std::vector<Node> order = d.candidates();
  std::vector<double> bound(d.size(), 0.0);
  for (Node v : order) bound[static_cast<std::size_t>(v)] = insertion_ratio(d.best_reward(v), d.duration(v));
  std::stable_sort(order.begin(), order.end(), [&](Node a, Node b) {
    return bound[static_cast<std::size_t>(a)] > bound[static_cast<std::size_t>(b)];
  });
  return order;
}

namespace {

// The best place for `v` in tour r alone (as best_insertion).
Insertion best_in_tour(const Solution& s, std::size_t r, Node v, bool shift_at_least_duration) {
  const GapData& d = s.data();
  const bool exact = !d.constant_rewards();  // later visits' rewards move too
  Insertion best;
  best.visit = v;
  const Tour& t = s.tour(r);
  for (std::size_t pos = 0; pos <= t.size(); ++pos) {
    // Departures only get later along a tour: once the robot leaves after
    // the window closes, no later position can work either.
    if (t.depart_before(pos) > d.close(v) + kEps) break;
    Time start = 0.0, shift = 0.0;
    if (!t.insertion_fits(pos, v, start, shift)) continue;
    const double gain = exact ? t.evaluate_insert(pos, v).reward_delta : d.reward(v, start);
    if (!(gain > kEps)) continue;
    keep_better(best, r, pos, gain, shift,
                insertion_ratio(gain, shift_at_least_duration ? std::max(shift, d.duration(v)) : shift),
                shift_at_least_duration);
  }
  return best;
}

// The tours' bests combined in tour order by the rule of keep_better: the
// same choice as one scan over every tour and position.
void combine(Insertion& best, const Insertion& c, bool floor) {
  if (c.found) keep_better(best, c.tour, c.pos, c.gain, c.shift, c.ratio, floor);
}

// Each visit's best place per tour, recomputed only for the tours that
// changed since (Tour::version): an insertion changes one tour, so with m
// robots a pass costs about 1/m of a full scan.
class InsertionCache {
 public:
  // m = 0: no cache (one tour changes with every insertion).
  InsertionCache(std::size_t m, std::size_t visits) : m_(m), best_(visits * m), version_(best_.size(), 0) {}
  Insertion best(const Solution& s, Node v, bool floor) {
    Insertion out;
    out.visit = v;
    for (std::size_t r = 0; r < m_; ++r) {
      const std::size_t k = static_cast<std::size_t>(v) * m_ + r;
      if (version_[k] != s.tour(r).version()) {
        best_[k] = best_in_tour(s, r, v, floor);
        version_[k] = s.tour(r).version();
      }
      combine(out, best_[k], floor);
    }
    return out;
  }

 private:
  std::size_t m_;
  std::vector<Insertion> best_;
  std::vector<std::uint64_t> version_;
};

}  // namespace

Insertion best_insertion(const Solution& s, Node v, bool shift_at_least_duration) {
  Insertion best;
  best.visit = v;
  for (std::size_t r = 0; r < s.tours(); ++r) combine(best, best_in_tour(s, r, v, shift_at_least_duration), shift_at_least_duration);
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
  // With skip_misfits, a visit that fits nowhere stays out for the rest of
  // this step (see InsertOptions).
  std::vector<Node> candidates = !bounded ? d.candidates() : opt.order ? *opt.order : bounded_order(d);
  // The chains, likewise: in order of their bound when bounded.
  const Chains* chains = opt.chains && !opt.chains->empty() ? opt.chains : nullptr;
  std::vector<std::uint32_t> live;
  if (chains) {
    live.resize(chains->size());
    std::iota(live.begin(), live.end(), 0u);
  }
  std::size_t inserted = 0;
  InsertionCache cache(s.tours() > 1 ? s.tours() : 0, d.size());
  // The deadline is also checked inside a pass, every kDeadlineStride
  // evaluations, so that a 1 ms limit holds to a few microseconds even when
  // one pass over every visit and chain is long; a pass cut short inserts
  // nothing.
  constexpr std::size_t kDeadlineStride = 8;
  std::size_t evaluations = 0;
  const auto out_of_time = [&] { return ++evaluations % kDeadlineStride == 0 && deadline.expired(); };
  while (!deadline.expired()) {
    Insertion best;
    double best_score = 0.0;
    std::size_t ties = 0;  // equal ratios seen besides `best` (random tie-breaking)
    // One candidate (a visit or a chain) against the best of this pass: its
    // ratio, with the noise if any; an equal score under the duration floor
    // wins at random (or by the smaller Shift without an rng).
    const auto compete = [&](const Insertion& c) {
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
    };
    std::size_t kept = 0, i = 0;
    for (; i < candidates.size(); ++i) {
      const Node v = candidates[i];
      if (bounded && best.found && insertion_ratio(d.best_reward(v), d.duration(v)) < best_score) break;
      if (!s.can_add(v) || (opt.tabu && (*opt.tabu)[static_cast<std::size_t>(v)])) {
        if (!opt.skip_misfits) candidates[kept++] = v;
        continue;
      }
      if (out_of_time()) return inserted;
      const Insertion c = s.tours() > 1 ? cache.best(s, v, opt.shift_at_least_duration)
                                        : best_insertion(s, v, opt.shift_at_least_duration);
      if (!opt.skip_misfits || c.found) candidates[kept++] = v;
      if (c.found) compete(c);
    }
    for (; i < candidates.size(); ++i) candidates[kept++] = candidates[i];
    candidates.resize(kept);
    if (chains) {
      // The same competition for the chains (a chain wins only with a
      // strictly better or a tied score, as a later single visit would).
      std::size_t live_kept = 0, j = 0;
      for (; j < live.size(); ++j) {
        const std::uint32_t c = live[j];
        if (bounded && best.found &&
            insertion_ratio(chains->best_reward(c), chains->duration(c)) < best_score)
          break;
        const std::span<const Node> members = chains->chain(c);
        const bool addable = std::all_of(members.begin(), members.end(), [&](Node v) {
          return s.can_add(v) && !(opt.tabu && (*opt.tabu)[static_cast<std::size_t>(v)]);
        });
        if (!addable) {
          if (!opt.skip_misfits) live[live_kept++] = c;
          continue;
        }
        if (out_of_time()) return inserted;
        const Insertion ci = best_chain_insertion(s, *chains, c, opt.shift_at_least_duration);
        if (!opt.skip_misfits || ci.found) live[live_kept++] = c;
        if (ci.found) compete(ci);
      }
      for (; j < live.size(); ++j) live[live_kept++] = live[j];
      live.resize(live_kept);
    }
    if (!best.found) break;
    if (best.chain >= 0) {
      const std::span<const Node> members = chains->chain(static_cast<std::size_t>(best.chain));
      s.splice(best.tour, best.pos, best.pos, members);
      inserted += members.size();
    } else {
      s.insert(best.tour, best.pos, best.visit);
      ++inserted;
    }
  }
  return inserted;
}

}  // namespace exsched::orienteering
