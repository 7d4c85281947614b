// dp with time-dependent (piecewise-linear) rewards is exact: on random gaps
// with integer data it equals an oracle that tries every visiting order and
// every whole-minute start (with integer travel, durations, windows and
// breakpoints some optimum starts every visit at a whole minute: for a fixed
// order and fixed linear pieces the starts form a system of difference
// constraints with integer bounds, whose vertices are integer), and it
// equals mip, cbc and glpk; waiting for a later, better start is found.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dp_support.hpp"
#include "test_support.hpp"

namespace exsched::dp {
namespace {

using mip::testing::brute_force_optimum;
using mip::testing::kExact;
using mip::testing::random_gap;
using mip::testing::shape_of;
using testing::expect_bounds_at_least;
using testing::expect_valid;
using testing::run_dp;

constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

// Integer breakpoints every 5..24 time units over [0, t_end], values 0..9;
// one visit in five keeps a constant reward.
void time_dependent_rewards(Problem& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (Visit& v : p.visits) {
    if (rng() % 5 == 0) continue;
    std::vector<Reward::Point> pts;
    for (double t = static_cast<double>(rng() % 10); t <= p.robots[0].t_end; t += 5.0 + static_cast<double>(rng() % 20))
      pts.push_back({t, static_cast<double>(rng() % 10)});
    v.reward = Reward::piecewise(pts);
  }
}

// Every order of visits (mutex groups respected), every whole-minute start:
// best[t] is the best reward of the order so far with its last visit started
// at t. Integer data only.
double whole_minute_optimum(const Problem& p) {
  const Robot& r = p.robots[0];
  const int h = static_cast<int>(r.t_end);
  const std::size_t n = p.visits.size();
  double best = r.t_begin + p.t(r.start, r.end) <= r.t_end ? 0.0 : -1.0;
  std::vector<char> used(n, 0);
  std::vector<int> groups;
  std::function<void(int, const std::vector<double>&)> dfs = [&](int last, const std::vector<double>& cur) {
    const Visit& lv = p.visits[static_cast<std::size_t>(last)];
    std::vector<double> pm(cur.size());  // prefix maximum of cur
    for (int t = 0; t <= h; ++t) {
      pm[static_cast<std::size_t>(t)] = std::max(t ? pm[static_cast<std::size_t>(t - 1)] : kMinusInf, cur[static_cast<std::size_t>(t)]);
      if (cur[static_cast<std::size_t>(t)] > kMinusInf && t + lv.duration + p.t(lv.to, r.end) <= r.t_end)
        best = std::max(best, cur[static_cast<std::size_t>(t)]);
    }
    for (std::size_t j = 0; j < n; ++j) {
      const Visit& v = p.visits[j];
      if (used[j] || (v.mutex >= 0 && std::find(groups.begin(), groups.end(), v.mutex) != groups.end())) continue;
      const int step = static_cast<int>(lv.duration + p.t(lv.to, v.from));
      std::vector<double> nxt(cur.size(), kMinusInf);
      bool any = false;
      for (int s = std::max(0, static_cast<int>(std::max(v.window_open, -1.0))); s <= h && s <= v.window_close; ++s)
        if (s - step >= 0 && pm[static_cast<std::size_t>(s - step)] > kMinusInf)
          nxt[static_cast<std::size_t>(s)] = pm[static_cast<std::size_t>(s - step)] + v.reward.at(s), any = true;
      if (!any) continue;
      used[j] = 1;
      groups.push_back(v.mutex);
      dfs(static_cast<int>(j), nxt);
      groups.pop_back();
      used[j] = 0;
    }
  };
  for (std::size_t j = 0; j < n; ++j) {  // first visits
    const Visit& v = p.visits[j];
    std::vector<double> cur(static_cast<std::size_t>(h) + 1, kMinusInf);
    bool any = false;
    for (int s = static_cast<int>(r.t_begin + p.t(r.start, v.from)); s <= h && s <= v.window_close; ++s)
      if (s >= v.window_open) cur[static_cast<std::size_t>(s)] = v.reward.at(s), any = true;
    if (!any) continue;
    used[j] = 1;
    groups.push_back(v.mutex);
    dfs(static_cast<int>(j), cur);
    groups.pop_back();
    used[j] = 0;
  }
  return best;
}

// (CBC only up to 5 visits: its time-dependent models of 6 and 7 visits took
// up to 1.3 s each in Release, too slow for the suite under the sanitizers.)
void expect_same_as_the_mip_backends(const Problem& p, double value) {
  for (const char* b : kExact) {
    if (std::string(b) == "cbc" && p.visits.size() > 5) continue;
    const Result m = mip::testing::run(b, p);
    ASSERT_EQ(m.status, Status::optimal) << b << ": " << m.message;
    EXPECT_NEAR(m.objective.at(0), value, 1e-6 * std::max(1.0, value)) << b;
  }
}

// 56 gaps of 3 to 6 visits over an integer travel matrix without the
// triangle inequality (zero-time steps, traversals, mutex pairs, windows) against the
// whole-minute oracle and the three MIP backends (those without cycles of
// zero-time steps, which the MIP refuses), and 44 Euclidean gaps of 3 to 6 visits (shortcut
// traversals on one in four) against the MIP backends. On some, waiting
// beats the earliest starts.
TEST(DpTimeDependent, EqualsTheOracleAndTheMipBackends) {
  int waited = 0, mutex = 0, with_mip = 0;
  for (int k = 0; k < 100; ++k) {
    Problem p;
    if (k < 56) {
      p = testing::matrix_gap(95'000 + static_cast<std::uint64_t>(k), 3 + k % 4);
    } else {
      auto g = shape_of(k);
      g.visits = 3 + k % 4;
      if (k % 4 == 3) g.traversals = true;
      p = random_gap(96'000 + static_cast<std::uint64_t>(k), g);
    }
    time_dependent_rewards(p, static_cast<std::uint64_t>(k));
    SCOPED_TRACE(p.name);
    for (const Visit& v : p.visits) mutex += v.mutex >= 0;
    const Result r = run_dp(p);
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    expect_valid(p, r);
    const double value = r.objective.at(0);
    EXPECT_NEAR(*r.bound, value, 1e-6 * std::max(1.0, value));
    if (k < 56) {
      const double oracle = whole_minute_optimum(p);
      EXPECT_NEAR(value, oracle, 1e-6);
      expect_bounds_at_least(r, oracle);
    }
    const double earliest = brute_force_optimum(p);  // every visit at its earliest start
    EXPECT_GE(value, earliest - 1e-6);
    waited += value > earliest + 1e-6;
    // (The MIP backends refuse cycles of zero-time steps: no route decodes.)
    if (r.stats.at("zero_cycle_visits") > 0 || k % exsched::testing::kSanitizerSample != 0) continue;
    expect_same_as_the_mip_backends(p, value);
    ++with_mip;
  }
  EXPECT_GE(with_mip, exsched::testing::kSanitizerBuild ? 10 : 70);  // a sample under the sanitizers
  EXPECT_GE(waited, 15) << "waiting for a later start must pay on some gaps";
  EXPECT_GE(mutex, 30);
}

// Every option value keeps the optimum with time-dependent rewards.
TEST(DpTimeDependent, EveryOptionKeepsTheOptimum) {
  const Params variants[] = {
      {{"completion-bound", "false"}, {"primal-start", "none"}},
      {{"dssr-add", "one"}},
      {{"dssr-memory", "cycle"}, {"ng-size", "2"}},
  };
  for (int k = 0; k < 30; ++k) {
    Problem p = testing::matrix_gap(97'000 + static_cast<std::uint64_t>(k), 3 + k % 5);
    time_dependent_rewards(p, 500 + static_cast<std::uint64_t>(k));
    SCOPED_TRACE(p.name);
    const double oracle = whole_minute_optimum(p);
    for (const Params& v : variants) {
      const Result r = run_dp(p, v);
      ASSERT_EQ(r.status, Status::optimal) << r.message;
      expect_valid(p, r);
      EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << v.begin()->first;
      expect_bounds_at_least(r, oracle);
    }
  }
}

// One visit whose reward peaks at 40, reachable from 10: dp waits for the peak.
TEST(DpTimeDependent, WaitsForThePeak) {
  Problem p = random_gap(7, shape_of(0));
  p.visits.resize(1);
  p.visits[0].window_open = -kInfTime;
  p.visits[0].window_close = kInfTime;
  p.visits[0].mutex = -1;
  p.visits[0].from = p.visits[0].to = p.robots[0].start;
  p.visits[0].duration = 1.0;
  p.visits[0].reward = Reward::piecewise({{0.0, 1.0}, {40.0, 9.0}, {60.0, 2.0}});
  p.robots[0].t_end = 200.0;
  ASSERT_LT(p.t(p.robots[0].start, p.visits[0].from), 40.0);
  const Result r = run_dp(p, {{"primal-start", "none"}});
  ASSERT_EQ(r.status, Status::optimal) << r.message;
  expect_valid(p, r);
  ASSERT_EQ(r.schedule.routes[0].visits.size(), 1u);
  EXPECT_NEAR(r.schedule.routes[0].visits[0].start, 40.0, 1e-6);
  EXPECT_NEAR(r.objective.at(0), 9.0, 1e-6);
}

}  // namespace
}  // namespace exsched::dp
