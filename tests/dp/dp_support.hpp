#pragma once
// What the dp tests share: a run of dp with options, the check that every
// bound it reports (Result::bound and the per-pass bound_iter_k) is at least
// the optimum, and random gaps over a travel matrix without the triangle
// inequality (zero-duration visits, zero rewards).
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "../mip/gap_backends_support.hpp"
#include "exsched/problem/generators.hpp"

namespace exsched::dp::testing {

using mip::testing::expect_valid;

inline Result run_dp(const Problem& p, const Params& params = {}, double time_limit = 60.0, std::uint64_t seed = 1,
                     std::int64_t node_limit = -1) {
  SolveOptions o;
  o.time_limit_s = time_limit;
  o.seed = seed;
  o.node_limit = node_limit;
  o.params = params;
  return make_gap_solver("dp")->solve(p, o);
}

// Every bound dp reports is >= `optimum`.
inline void expect_bounds_at_least(const Result& r, double optimum) {
  ASSERT_TRUE(r.bound.has_value()) << to_string(r.status) << " " << r.message;
  EXPECT_EQ(r.bound_objective, 0);
  EXPECT_GE(*r.bound, optimum - 1e-6);
  for (const auto& [k, v] : r.stats)
    if (k.rfind("bound_iter_", 0) == 0) {
      EXPECT_GE(v, optimum - 1e-6) << k;
    }
  EXPECT_GE(r.stats.at("initial_bound"), optimum - 1e-6);
}

// An OPTW-like instance that dp proves in well under a second, but not in a
// few hundred labels.
inline Problem medium() {
  OptwRandomParams o;
  o.visits = 30;
  o.seed = 4;
  o.window_width = 120.0;
  o.budget = 300.0;
  return generate_optw_random(o);
}

// 150 visits, wide windows: no exact search ends in half a second.
inline Problem large_optw() {
  OptwRandomParams big;
  big.visits = 150;
  big.window_width = 400.0;
  big.budget = 600.0;
  big.service = 2.0;
  return generate_optw_random(big);
}

// A gap over an asymmetric random matrix (no triangle inequality), point
// visits and traversals, durations 0..4 (some zero-time cycles), rewards
// 0..8, windows on half the visits, mutex pairs.
inline Problem matrix_gap(std::uint64_t seed, int visits) {
  std::mt19937_64 rng(seed);
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  Problem p;
  p.name = std::string("matrix").append(std::to_string(seed));
  const int n_sites = visits + 2;
  for (int s = 0; s < n_sites; ++s) p.sites.push_back({std::string("s").append(std::to_string(s)), 0.0, 0.0});
  TravelMatrix m(static_cast<std::size_t>(n_sites));
  for (int a = 0; a < n_sites; ++a)
    for (int b = 0; b < n_sites; ++b)
      if (a != b) m.at(site_id(static_cast<std::size_t>(a)), site_id(static_cast<std::size_t>(b))) = uni(0, 4) == 0 ? 0.0 : uni(1, 40);
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, TravelSpec{}, m));
  Robot r;
  r.start = site_id(0);
  r.end = site_id(static_cast<std::size_t>(uni(0, 1)));
  r.t_end = std::max(40.0 + uni(0, 60), p.t(r.start, r.end) + 5.0);
  p.robots = {r};
  int group = 0;
  for (int i = 0; i < visits; ++i) {
    Visit v;
    v.name = std::string("v").append(std::to_string(i));
    v.from = site_id(static_cast<std::size_t>(uni(0, n_sites - 1)));
    v.to = uni(0, 2) == 0 ? site_id(static_cast<std::size_t>(uni(0, n_sites - 1))) : v.from;
    v.duration = uni(0, 4);
    if (uni(0, 1) == 0) {
      v.window_open = uni(0, 50);
      v.window_close = v.window_open + uni(0, 40);
    }
    v.reward = Reward::constant(uni(0, 8));
    if (uni(0, 3) == 0 && i > 0 && p.visits.back().mutex < 0) {
      p.visits.back().mutex = group;
      v.mutex = group++;
    }
    p.visits.push_back(v);
  }
  p.objectives = {{ObjectiveKind::optional_reward, "prize"}};
  validate(p, p.name);
  return p;
}

// Gap k of a mixed set: shape_of(k) for k < `shaped`, then mixed_shape
// (OPTW-like, 8 to 13 visits) for k < `random`, every fourth of those with
// traversals, then matrix_gap of 3 to 9 visits; seeds random_seed + k and
// matrix_seed + k.
inline Problem mixed_set_gap(int k, int shaped, int random, std::uint64_t random_seed, std::uint64_t matrix_seed) {
  if (k >= random) return matrix_gap(matrix_seed + static_cast<std::uint64_t>(k), 3 + k % 7);
  mip::testing::GapShape g = k < shaped ? mip::testing::shape_of(k) : mip::testing::mixed_shape(k, 8 + k % 6);
  if (k % 4 == 3) g.traversals = true;
  return mip::testing::random_gap(random_seed + static_cast<std::uint64_t>(k), g);
}

}  // namespace exsched::dp::testing
