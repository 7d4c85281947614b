// The O(1) bookkeeping of tour.hpp and segment.hpp against re-timing the
// changed tour from scratch, on random gaps with traversals, mutexes and
// time-dependent rewards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "exsched/orienteering/insertion.hpp"
#include "exsched/orienteering/segment.hpp"
#include "exsched/orienteering/shake.hpp"
#include "exsched/orienteering/solution.hpp"
#include "exsched/orienteering/timing.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "gap_fixtures.hpp"
#include "test_support.hpp"

namespace exsched::orienteering {
namespace {

// A feasible tour built by noisy greedy insertion.
Solution some_solution(const GapData& d, std::mt19937_64& rng) {
  Solution s(d);
  InsertOptions o;
  o.noise = 0.9;
  o.rng = &rng;
  insert_greedy(s, Deadline(1e9), o);
  return s;
}

// A random change of tour t: positions [a, b) and what replaces them (other
// visits of the tour reordered, or unscheduled visits).
struct Change {
  std::size_t a = 0, b = 0;
  std::vector<Node> middle;
};

Change random_change(const Solution& s, const Tour& t, std::mt19937_64& rng) {
  const GapData& d = s.data();
  Change c;
  std::uniform_int_distribution<std::size_t> pos(0, t.size());
  c.a = pos(rng);
  c.b = pos(rng);
  if (c.a > c.b) std::swap(c.a, c.b);
  c.middle.assign(t.visits().begin() + static_cast<std::ptrdiff_t>(c.a),
                  t.visits().begin() + static_cast<std::ptrdiff_t>(c.b));
  std::shuffle(c.middle.begin(), c.middle.end(), rng);
  if (!c.middle.empty() && rng() % 2) c.middle.pop_back();
  for (Node v = 0; v < static_cast<Node>(d.size()) && c.middle.size() < 4; ++v)
    if (!s.scheduled(v) && rng() % 8 == 0) c.middle.insert(c.middle.begin() + static_cast<std::ptrdiff_t>(rng() % (c.middle.size() + 1)), v);
  return c;
}

Tour retimed(const GapData& d, const Tour& t, const Change& c) {
  std::vector<Node> seq(t.visits());
  seq.erase(seq.begin() + static_cast<std::ptrdiff_t>(c.a), seq.begin() + static_cast<std::ptrdiff_t>(c.b));
  seq.insert(seq.begin() + static_cast<std::ptrdiff_t>(c.a), c.middle.begin(), c.middle.end());
  Tour u(d, t.robot());
  u.assign(seq);
  return u;
}

class TourBookkeeping : public ::testing::TestWithParam<double> {};

TEST_P(TourBookkeeping, EvaluateAndFitsAgreeWithRetimingFromScratch) {
  int feasible = 0, infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    testing::GapShape shape;
    shape.piecewise = GetParam();
    const Problem p = testing::random_gap(seed, shape);
    const GapData d(p);
    std::mt19937_64 rng(seed);
    const Solution s = some_solution(d, rng);
    const Tour& t = s.tour(0);
    ASSERT_TRUE(t.feasible());
    for (int trial = 0; trial < 200; ++trial) {
      const Change c = random_change(s, t, rng);
      const Tour u = retimed(d, t, c);
      const SpliceEval e = t.evaluate(c.a, c.b, c.middle);
      Segment seg;
      for (Node v : c.middle) seg = seg.then(d, Segment::of(d, v));
      Time shift = 0.0;
      const bool fits = t.fits(c.a, c.b, seg, &shift);
      ASSERT_EQ(e.feasible, u.feasible()) << "seed " << seed << " trial " << trial;
      ASSERT_EQ(fits, u.feasible()) << "seed " << seed << " trial " << trial;
      if (!u.feasible()) {
        ++infeasible;
        continue;
      }
      ++feasible;
      EXPECT_NEAR(e.reward_delta, u.reward() - t.reward(), 1e-9);
      EXPECT_NEAR(e.travel_delta, u.travel() - t.travel(), 1e-9);
      const std::size_t b_new = c.a + c.middle.size();
      EXPECT_NEAR(e.shift, u.arrive(b_new) - t.arrive(c.b), 1e-9);
      EXPECT_NEAR(shift, e.shift, 1e-9);
    }
    // The O(1) insertion test of the paper against the general one.
    for (Node v = 0; v < static_cast<Node>(d.size()); ++v) {
      for (std::size_t pos = 0; pos <= t.size(); ++pos) {
        Time start = 0.0, shift = 0.0;
        const bool fits = t.insertion_fits(pos, v, start, shift);
        const SpliceEval e = t.evaluate_insert(pos, v);
        ASSERT_EQ(fits, e.feasible);
        if (!fits) continue;
        EXPECT_NEAR(shift, e.shift, 1e-9);
        EXPECT_NEAR(start, e.first_start, 1e-9);
      }
    }
  }
  // Both outcomes must have been exercised for the comparison to mean anything.
  EXPECT_GT(feasible, 500);
  EXPECT_GT(infeasible, 500);
}

INSTANTIATE_TEST_SUITE_P(Rewards, TourBookkeeping, ::testing::Values(0.0, 0.7),
                         [](const auto& param_info) { return param_info.param == 0.0 ? "constant" : "time_dependent"; });

TEST(Segment, JoiningInAnyGroupingGivesTheSameRun) {
  const Problem p = testing::random_gap(7);
  const GapData d(p);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Node> seq;
    for (int k = 0; k < 5; ++k) seq.push_back(static_cast<Node>(rng() % d.size()));
    Segment left, right;
    for (Node v : seq) left = left.then(d, Segment::of(d, v));
    for (auto it = seq.rbegin(); it != seq.rend(); ++it) right = Segment::of(d, *it).then(d, right);
    ASSERT_EQ(left.ok, right.ok);
    if (!left.ok) continue;
    // (-inf and +inf when no visit of the run has a window.)
    if (std::isfinite(left.A) || std::isfinite(right.A)) {
      EXPECT_NEAR(left.A, right.A, 1e-9);
    }
    EXPECT_NEAR(left.B, right.B, 1e-9);
    if (std::isfinite(left.L) || std::isfinite(right.L)) {
      EXPECT_NEAR(left.L, right.L, 1e-9);
    }
  }
}

TEST(Shake, RemovesConsecutiveVisitsAndWrapsAround) {
  testing::GapShape shape;
  shape.budget = 1000;
  const Problem p = testing::random_gap(11, shape);
  const GapData d(p);
  Solution s(d);
  std::vector<Node> seq;
  for (Node v = 0; v < 5; ++v) seq.push_back(v);
  s.assign(0, seq);
  // 1-based position 4, four visits: positions 4, 5, then 1, 2 of the tour.
  EXPECT_EQ(shake(s, 4, 4), 4u);
  EXPECT_EQ(s.tour(0).visits(), std::vector<Node>{2});
  for (Node v : {0, 1, 3, 4}) EXPECT_FALSE(s.scheduled(v));
  EXPECT_TRUE(s.scheduled(2));
  EXPECT_EQ(shake(s, 1, 10), 1u);
  EXPECT_TRUE(s.tour(0).empty());
}

TEST(Insertion, ZeroShiftCountsAsTheDurationWithTheFloor) {
  // paper-figure3: T13 runs from L1 to L3 in 12 minutes, on the robot's
  // direct path: Shift 0, so without the floor its ratio is 3^2 / kMinShift.
  const Problem p = read_problem(testing::source_path("problems/examples/paper-figure3.json").string());
  const GapData d(p);
  const Solution s(d);
  Node t13 = -1;
  for (Node v : d.candidates())
    if (p.visits[static_cast<std::size_t>(v)].name == "T13") t13 = v;
  ASSERT_GE(t13, 0);
  const Insertion raw = best_insertion(s, t13, false);
  const Insertion floored = best_insertion(s, t13, true);
  ASSERT_TRUE(raw.found && floored.found);
  EXPECT_NEAR(raw.shift, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(raw.ratio, 9.0 / kMinShift);
  EXPECT_DOUBLE_EQ(floored.ratio, 9.0 / d.duration(t13));
  EXPECT_EQ(floored.pos, raw.pos);
}

TEST(Insertion, TheRatioBoundChangesNoChoice) {
  // insert_greedy with the duration floor tries candidates in order of their
  // bound reward^2 / duration and stops a pass at the first bound below the
  // best ratio; it must build the tour a plain greedy builds (all candidates,
  // every pass, highest floored ratio, ties to the smaller Shift). Constant
  // rewards. (skip_misfits is left off: these travel times, rounded down,
  // break the triangle inequality; office_test.cpp checks it.)
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    testing::GapShape shape;
    shape.visits = 40;
    shape.same_ends = seed % 2 == 0;
    const Problem p = testing::random_gap(seed, shape);
    const GapData d(p);
    Solution fast(d), plain(d);
    InsertOptions o;
    o.shift_at_least_duration = true;
    o.skip_misfits = false;
    insert_greedy(fast, Deadline(1e9), o);
    for (;;) {
      Insertion best;
      for (Node v : d.candidates()) {
        if (!plain.can_add(v)) continue;
        const Insertion c = best_insertion(plain, v, true);
        if (c.found && (!best.found || c.ratio > best.ratio || (c.ratio == best.ratio && c.shift < best.shift)))
          best = c;
      }
      if (!best.found) break;
      plain.insert(best.tour, best.pos, best.visit);
    }
    EXPECT_EQ(fast.tour(0).visits(), plain.tour(0).visits()) << "seed " << seed;
  }
}

// Whether robot 0 can do the run alone (as Chains requires).
bool alone(const GapData& d, const Segment& seg) {
  const RobotEnds& e = d.robot(0);
  const Time arrive = e.t_begin + d.travel(e.start, seg.first_site);
  return arrive <= seg.L + kEps &&
         std::max(arrive, seg.A) + seg.B + d.travel(seg.last_site, e.end) <= e.t_end + kEps;
}

TEST(Chains, RunsOfConsecutiveTraversalsInDistinctGroupsByBound) {
  std::size_t total = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    testing::GapShape shape;
    shape.visits = 40;
    shape.traversal = 0.8;
    shape.budget = 300;
    const Problem p = testing::random_gap(seed, shape);
    const GapData d(p);
    EXPECT_TRUE(Chains(d, 1).empty());
    const Chains ch(d, 4);
    total += ch.size();
    std::size_t pairs = 0;
    double last_bound = kInfTime;
    for (std::size_t c = 0; c < ch.size(); ++c) {
      const auto m = ch.chain(c);
      ASSERT_GE(m.size(), 2u);
      ASSERT_LE(m.size(), 4u);
      pairs += m.size() == 2 ? 1 : 0;
      Segment seg;
      double reward = 0.0;
      Time duration = 0.0;
      for (std::size_t i = 0; i < m.size(); ++i) {
        EXPECT_TRUE(d.usable(m[i]));
        EXPECT_NE(d.from(m[i]), d.to(m[i]));
        if (i > 0) {
          EXPECT_EQ(d.from(m[i]), d.to(m[i - 1]));
        }
        for (std::size_t j = 0; j < i; ++j) {
          EXPECT_NE(m[i], m[j]);
          if (d.group(m[i]) >= 0) {
            EXPECT_NE(d.group(m[i]), d.group(m[j]));
          }
        }
        seg = seg.then(d, Segment::of(d, m[i]));
        reward += d.best_reward(m[i]);
        duration += d.duration(m[i]);
      }
      EXPECT_TRUE(seg.ok);
      EXPECT_TRUE(alone(d, seg));
      EXPECT_DOUBLE_EQ(ch.segment(c).B, seg.B);
      EXPECT_DOUBLE_EQ(ch.segment(c).L, seg.L);
      EXPECT_DOUBLE_EQ(ch.best_reward(c), reward);
      EXPECT_DOUBLE_EQ(ch.duration(c), duration);
      const double bound = insertion_ratio(reward, duration);
      EXPECT_LE(bound, last_bound);  // highest bound first
      last_bound = bound;
    }
    // Every possible pair is there.
    std::size_t expected = 0;
    for (Node a : d.candidates())
      for (Node b : d.candidates()) {
        if (a == b || d.from(a) == d.to(a) || d.from(b) == d.to(b) || d.to(a) != d.from(b)) continue;
        if (d.group(a) >= 0 && d.group(a) == d.group(b)) continue;
        const Segment seg = Segment::of(d, a).then(d, Segment::of(d, b));
        if (seg.ok && alone(d, seg)) ++expected;
      }
    EXPECT_EQ(pairs, expected) << "seed " << seed;
  }
  EXPECT_GT(total, 50u) << "too few chains: the test does not exercise them";
}

TEST(Insertion, AChainGoesInWhereNoSingleVisitCan) {
  const Problem p = testing::chain_gap();
  const GapData d(p);
  InsertOptions o;
  o.shift_at_least_duration = true;
  o.skip_misfits = true;
  Solution single(d);
  insert_greedy(single, Deadline(1e9), o);
  EXPECT_DOUBLE_EQ(single.reward(), 11.0);  // D, then H1
  const Chains ch(d, 4);
  o.chains = &ch;
  Solution chained(d);
  EXPECT_EQ(insert_greedy(chained, Deadline(1e9), o), 3u);
  EXPECT_DOUBLE_EQ(chained.reward(), 12.0);
  std::vector<std::string> names;
  for (Node v : chained.tour(0).visits()) names.push_back(p.visits[static_cast<std::size_t>(v)].name);
  EXPECT_EQ(names, (std::vector<std::string>{"H1", "H2", "H3"}));  // ties go to the smaller Shift, then the first
  EXPECT_TRUE(check(p, to_schedule(chained)).valid());
  // Without the floor (the paper's ratio) the chain wins too.
  o.shift_at_least_duration = false;
  Solution raw(d);
  insert_greedy(raw, Deadline(1e9), o);
  EXPECT_DOUBLE_EQ(raw.reward(), 12.0);
}

TEST(Insertion, ChainsKeepToursFeasibleWithWindowsAndTimeDependentRewards) {
  // Random gaps full of traversals, windows, rounded-down travel and
  // piecewise rewards: whatever the step inserts (chains included) is a tour
  // the checker accepts, and its bookkeeping matches re-timing from scratch.
  std::size_t chain_inserts = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    testing::GapShape shape;
    shape.visits = 40;
    shape.traversal = 0.8;
    shape.budget = 300;
    shape.piecewise = seed % 2 ? 0.5 : 0.0;
    const Problem p = testing::random_gap(seed, shape);
    const GapData d(p);
    const Chains ch(d, 4);
    std::mt19937_64 rng(seed);
    for (bool floor : {false, true}) {
      Solution s(d), plain(d);
      InsertOptions o;
      o.shift_at_least_duration = floor;
      o.rng = &rng;
      insert_greedy(plain, Deadline(1e9), o);
      o.chains = &ch;
      const std::size_t n = insert_greedy(s, Deadline(1e9), o);
      EXPECT_EQ(n, s.visit_count());
      ASSERT_TRUE(s.feasible());
      Tour again(d, 0);
      again.assign(s.tour(0).visits());
      EXPECT_TRUE(again.feasible());
      EXPECT_NEAR(again.reward(), s.reward(), 1e-9);
      const CheckReport rep = check(p, to_schedule(s));
      ASSERT_TRUE(rep.valid()) << "seed " << seed << ": " << rep.violations.front().message;
      if (s.tour(0).visits() != plain.tour(0).visits()) ++chain_inserts;
    }
  }
  EXPECT_GT(chain_inserts, 5u) << "the chains never changed a tour: the test does not exercise them";
}

TEST(Solution, AtMostOneVisitOfAMutexGroup) {
  testing::GapShape shape;
  shape.mutex = 1.0;  // every visit in a pair or run with the previous one
  const Problem p = testing::random_gap(5, shape);
  const GapData d(p);
  Solution s(d);
  Node a = -1, b = -1;
  for (Node v = 1; v < static_cast<Node>(d.size()); ++v)
    if (d.group(v) >= 0 && d.group(v) == d.group(v - 1) && d.usable(v) && d.usable(v - 1)) a = v - 1, b = v;
  ASSERT_GE(a, 0) << "fixture has no usable mutex pair";
  EXPECT_TRUE(s.can_add(a));
  s.assign(0, {a});
  EXPECT_FALSE(s.can_add(b));
  EXPECT_TRUE(s.can_add(b, a));  // when a is the one leaving
  std::mt19937_64 rng(1);
  Solution g(d);
  insert_greedy(g, Deadline(1e9));
  EXPECT_TRUE(check(p, to_schedule(g)).valid());
}

TEST(Timing, RetimedSchedulesAreValidAndEarnAtLeastTheEarliestStarts) {
  int better = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    testing::GapShape shape;
    shape.piecewise = 1.0;
    const Problem p = testing::random_gap(seed, shape);
    const GapData d(p);
    std::mt19937_64 rng(seed);
    const Solution s = some_solution(d, rng);
    const Schedule sched = to_schedule(s);
    const CheckReport rep = check(p, sched);
    ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
    EXPECT_GE(rep.objective[0], s.reward() - 1e-9);
    EXPECT_NEAR(rep.objective[0], value(s), 1e-9);
    if (rep.objective[0] > s.reward() + 1e-6) ++better;
  }
  EXPECT_GT(better, 0) << "re-timing never helped: the test does not exercise it";
}

}  // namespace
}  // namespace exsched::orienteering
