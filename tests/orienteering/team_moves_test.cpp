// The moves between tours and of several visits (team_moves.hpp) on Team OPTW
// cases made with with_robots: over many random moves every tour stays valid
// (re-timed from scratch, and by the independent checker), the visit -> tour
// map and the mutex groups stay consistent, no visit is lost, travel drops and
// reward does not; and their O(1) screens miss nothing (an exhaustive scan at
// the local optimum finds no trade, 2-opt* or segment swap that saves travel).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "exsched/orienteering/insertion.hpp"
#include "exsched/orienteering/local_search.hpp"
#include "exsched/orienteering/shake.hpp"
#include "exsched/orienteering/team_moves.hpp"
#include "exsched/orienteering/timing.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "gap_fixtures.hpp"
#include "test_support.hpp"

namespace exsched::orienteering {
namespace {

// Team cases: random gaps (traversals, mutex pairs, different start and end,
// time-dependent rewards on odd seeds), optw-random with wide windows, and
// pr01 when the data is there; m = 2..4 robots each.
std::vector<Problem> team_cases() {
  std::vector<Problem> out;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    testing::GapShape shape;
    shape.visits = 40;
    shape.budget = 120;
    shape.piecewise = seed % 2 ? 0.4 : 0.0;
    shape.same_ends = seed % 3 == 0;
    out.push_back(with_robots(testing::random_gap(seed, shape), 2 + seed % 3));
  }
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    OptwRandomParams o;
    o.seed = seed;
    o.visits = 50;
    o.window_width = 300;
    o.budget = 250;
    out.push_back(with_robots(generate_optw_random(o), 2 + seed));
  }
  if (const auto data = testing::data_dir()) {
    const auto pr01 = *data / "optw" / "cordeau" / "pr01.txt";
    if (std::filesystem::exists(pr01))
      for (std::size_t m : {2u, 4u}) out.push_back(with_robots(read_problem(pr01.string()), m));
  }
  return out;
}

std::vector<int> placement(const Solution& s) {
  std::vector<int> where(s.data().size());
  for (std::size_t v = 0; v < where.size(); ++v) where[v] = s.tour_of(static_cast<Node>(v));
  return where;
}

// Every tour re-timed from scratch is feasible with the same travel; the
// visit -> tour map matches the tours; no mutex group is used twice; the
// checker accepts the schedule.
void expect_consistent(const Problem& p, const Solution& s, const std::string& where) {
  const GapData& d = s.data();
  std::vector<int> seen(d.size(), -1), groups(d.groups(), 0);
  for (std::size_t r = 0; r < s.tours(); ++r) {
    Tour fresh(d, r);
    fresh.assign(s.tour(r).visits());
    ASSERT_TRUE(fresh.feasible()) << where << ": tour " << r;
    EXPECT_NEAR(fresh.travel(), s.tour(r).travel(), 1e-6) << where;
    for (Node v : s.tour(r).visits()) {
      const auto i = static_cast<std::size_t>(v);
      ASSERT_EQ(seen[i], -1) << where << ": visit " << v << " twice";
      seen[i] = static_cast<int>(r);
      ASSERT_EQ(s.tour_of(v), static_cast<int>(r)) << where;
      if (d.group(v) >= 0) {
        ASSERT_LE(++groups[static_cast<std::size_t>(d.group(v))], 1) << where;
      }
    }
  }
  for (std::size_t v = 0; v < d.size(); ++v)
    if (seen[v] < 0) {
      ASSERT_EQ(s.tour_of(static_cast<Node>(v)), -1) << where;
    }
  const CheckReport rep = check(p, to_schedule(s));
  ASSERT_TRUE(rep.valid()) << where << ": " << rep.violations.front().message;
}

TEST(TeamMoves, KeepEveryTourValidOverManyRandomMoves) {
  double trades = 0, tails = 0, swaps = 0, moved_between = 0;
  std::size_t case_no = 0;
  for (const Problem& p : team_cases()) {
    ++case_no;
    const GapData d(p);
    Solution s(d);
    std::mt19937_64 rng(case_no);
    InsertOptions noisy;
    noisy.noise = 0.7;
    noisy.rng = &rng;
    insert_greedy(s, Deadline(1e9), noisy);
    for (int round = 0; round < 120; ++round) {
      const std::string where = p.name + " m=" + std::to_string(s.tours()) + " round " + std::to_string(round);
      // Perturb: a random run out of a random tour, a noisy refill.
      const auto r = std::uniform_int_distribution<std::size_t>(0, s.tours() - 1)(rng);
      if (s.tour(r).size() > 0)
        remove_wrapped(s, r, std::uniform_int_distribution<std::size_t>(0, s.tour(r).size() - 1)(rng),
                       std::uniform_int_distribution<std::size_t>(1, 4)(rng));
      insert_greedy(s, Deadline(1e9), noisy);
      // One random move.
      const auto r1 = std::uniform_int_distribution<std::size_t>(0, s.tours() - 1)(rng);
      const auto r2 = (r1 + std::uniform_int_distribution<std::size_t>(1, s.tours() - 1)(rng)) % s.tours();
      const auto len = std::uniform_int_distribution<std::size_t>(1, 3)(rng);
      const std::vector<int> before = placement(s);
      const double reward = value(s);
      const Time travel = s.travel();
      bool moved = false;
      switch (round % 3) {
        case 0: moved = trade(s, r1, r2, len); trades += moved; break;
        case 1: moved = two_opt_star(s, r1, r2); tails += moved; break;
        default: moved = segment_swap(s, r1, len); swaps += moved; break;
      }
      ASSERT_NO_FATAL_FAILURE(expect_consistent(p, s, where));
      if (!moved) continue;
      EXPECT_LT(s.travel(), travel - kTravelGain) << where;
      EXPECT_GE(value(s), reward - 1e-6) << where;
      const std::vector<int> after = placement(s);
      for (std::size_t v = 0; v < after.size(); ++v) {
        ASSERT_EQ(after[v] >= 0, before[v] >= 0) << where << ": visit " << v << " gained or lost";
        moved_between += after[v] != before[v];
      }
    }
  }
  // The test exercises every move, and visits really change tours.
  EXPECT_GT(trades, 10);
  EXPECT_GT(tails, 10);
  EXPECT_GT(swaps, 3);
  EXPECT_GT(moved_between, 20);
}

// All the trades of up to 3 + 3 visits and all tail exchanges of r1 and r2,
// and every swap of two segments (up to 3 each) within r1, as new sequences.
template <class F>
void for_each_team_move(const Solution& s, std::size_t r1, std::size_t r2, F&& f) {
  const auto& v1 = s.tour(r1).visits();
  const auto& v2 = s.tour(r2).visits();
  const auto cut = [](const std::vector<Node>& v, std::size_t a, std::size_t b) {
    return std::vector<Node>(v.begin() + static_cast<std::ptrdiff_t>(a), v.begin() + static_cast<std::ptrdiff_t>(b));
  };
  const auto join = [](std::vector<Node> x, const std::vector<Node>& y) {
    x.insert(x.end(), y.begin(), y.end());
    return x;
  };
  const std::size_t n1 = v1.size(), n2 = v2.size();
  for (std::size_t i = 0; i <= n1; ++i)
    for (std::size_t j = 0; j <= n2; ++j) {
      for (std::size_t a = 0; a <= 3 && i + a <= n1; ++a)
        for (std::size_t b = 0; b <= 3 && j + b <= n2; ++b)
          f(join(join(cut(v1, 0, i), cut(v2, j, j + b)), cut(v1, i + a, n1)),
            join(join(cut(v2, 0, j), cut(v1, i, i + a)), cut(v2, j + b, n2)));
      f(join(cut(v1, 0, i), cut(v2, j, n2)), join(cut(v2, 0, j), cut(v1, i, n1)));
    }
  for (std::size_t i = 0; i < n1; ++i)
    for (std::size_t a = 1; a <= 3 && i + a <= n1; ++a)
      for (std::size_t j = i + a; j < n1; ++j)
        for (std::size_t b = 1; b <= 3 && j + b <= n1; ++b)
          f(join(join(join(join(cut(v1, 0, i), cut(v1, j, j + b)), cut(v1, i + a, j)), cut(v1, i, i + a)),
                 cut(v1, j + b, n1)),
            v2);
}

TEST(TeamMoves, NoTimeSavingTeamMoveIsLeftAtTheLocalOptimum) {
  int pairs = 0;
  for (const Problem& p : team_cases()) {
    if (p.visits.size() > 48) continue;  // keep the exhaustive scan short
    const GapData d(p);
    Solution s(d);
    MoveCounts counts;
    local_search(s, Deadline(1e9), LocalSearchOptions{}, counts);
    ASSERT_NO_FATAL_FAILURE(expect_consistent(p, s, p.name));
    for (std::size_t r1 = 0; r1 < s.tours(); ++r1)
      for (std::size_t r2 = 0; r2 < s.tours(); ++r2) {
        if (r1 == r2) continue;
        ++pairs;
        const Tour& t1 = s.tour(r1);
        const Tour& t2 = s.tour(r2);
        const double before = t1.reward() + t2.reward();
        for_each_team_move(s, r1, r2, [&](const std::vector<Node>& a, const std::vector<Node>& b) {
          Tour x(d, r1), y(d, r2);
          x.assign(a);
          y.assign(b);
          if (!x.feasible() || !y.feasible() || x.reward() + y.reward() < before - 1e-9) return;
          EXPECT_GE(x.travel() + y.travel(), t1.travel() + t2.travel() - 1e-6)
              << p.name << ": a move between tours " << r1 << " and " << r2 << " saves travel";
        });
      }
  }
  EXPECT_GT(pairs, 10);
}

}  // namespace
}  // namespace exsched::orienteering
