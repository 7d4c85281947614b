// dp is exact: on random small gaps (windows, mutex pairs, traversals, many
// of them shortcuts) it reaches the brute-force optimum and the optimum of
// mip, cbc and glpk; on gaps over a travel matrix without the triangle
// inequality (zero-time steps, zero rewards) the brute-force one; with every
// option value. Every bound it reports is at least the optimum.
#include <gtest/gtest.h>

#include <string>

#include "dp_support.hpp"
#include "test_support.hpp"

namespace exsched::dp {
namespace {

using mip::testing::brute_force_optimum;
using mip::testing::GapShape;
using mip::testing::kExact;
using mip::testing::mixed_shape;
using mip::testing::random_gap;
using mip::testing::shape_of;
using testing::expect_bounds_at_least;
using testing::expect_valid;
using testing::run_dp;

bool has_shortcut(const Problem& p) {
  for (const Visit& v : p.visits)
    if (v.duration < p.t(v.from, v.to) - 1e-9) return true;
  return false;
}

// 320 gaps: 200 of shape_of (3..10 visits, windows, mutexes, traversals)
// and 120 of mixed_shape (8..13 visits, OPTW-like). dp, mip, cbc and glpk
// are optimal and equal to the oracle.
TEST(Dp, EqualsBruteForceAndTheMipBackendsOnRandomGaps) {
  int shortcut = 0, mutex = 0, iterations_above_one = 0;
  for (int k = 0; k < 320; ++k) {
    GapShape g = k < 200 ? shape_of(k) : mixed_shape(k, 8 + k % 6);
    if (k >= 200) g.integer_rewards = k % 2 == 0;
    if (k % 4 == 3) g.traversals = true;
    const Problem p = random_gap(70'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    shortcut += has_shortcut(p);
    for (const Visit& v : p.visits) mutex += v.mutex >= 0;
    const double oracle = brute_force_optimum(p);
    ASSERT_GE(oracle, 0.0);
    const Result r = run_dp(p);
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    expect_valid(p, r);
    EXPECT_NEAR(r.objective.at(0), oracle, 1e-6);
    expect_bounds_at_least(r, oracle);
    EXPECT_NEAR(*r.bound, oracle, 1e-6);
    iterations_above_one += r.stats.at("dssr_iterations") > 1;
    if (k % exsched::testing::kSanitizerSample != 0) continue;  // every gap in Release
    for (const char* b : kExact) {
      const Result m = mip::testing::run(b, p);
      ASSERT_EQ(m.status, Status::optimal) << b << ": " << m.message;
      EXPECT_NEAR(m.objective.at(0), r.objective.at(0), 1e-6) << b;
    }
  }
  EXPECT_GE(shortcut, 80);
  EXPECT_GE(mutex, 100);
  EXPECT_GE(iterations_above_one, 30) << "DSSR must have had to add critical visits on some gaps";
}

// Without the triangle inequality (and with zero-time steps, zero-reward
// visits that may only serve as detours, traversals, mutex pairs): the
// brute-force optimum, on 150 gaps of 3..9 visits.
TEST(Dp, EqualsBruteForceWithoutTheTriangleInequality) {
  int zero_cycles = 0;
  for (int k = 0; k < 150; ++k) {
    const Problem p = testing::matrix_gap(90'000 + static_cast<std::uint64_t>(k), 3 + k % 7);
    SCOPED_TRACE(p.name);
    const double oracle = brute_force_optimum(p);
    ASSERT_GE(oracle, 0.0);
    const Result r = run_dp(p);
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    expect_valid(p, r);
    EXPECT_NEAR(r.objective.at(0), oracle, 1e-6);
    expect_bounds_at_least(r, oracle);
    zero_cycles += r.stats.at("zero_cycle_visits") > 0;
  }
  EXPECT_GE(zero_cycles, 5) << "some gaps must have cycles of zero-time steps";
}

// Every option value keeps the optimum: dssr-add=one, no completion bound,
// no primal start (the labeling alone finds the optimum).
TEST(Dp, EveryOptionKeepsTheOptimum) {
  const Params variants[] = {
      {{"dssr-add", "one"}},
      {{"completion-bound", "false"}},
      {{"primal-start", "none"}},
      {{"primal-start", "none"}, {"completion-bound", "false"}, {"dssr-add", "one"}},
      {{"primal-start", "sails"}},
      {{"dssr-memory", "cycle"}, {"primal-start", "none"}},
      {{"ng-size", "3"}, {"primal-start", "none"}},
      {{"ng-size", "2"}, {"dssr-memory", "cycle"}, {"dssr-add", "one"}, {"primal-start", "none"}},
  };
  for (int k = 0; k < 60; ++k) {
    const Problem p = k % 2 == 0 ? random_gap(80'000 + static_cast<std::uint64_t>(k), shape_of(k))
                                 : testing::matrix_gap(81'000 + static_cast<std::uint64_t>(k), 3 + k % 6);
    SCOPED_TRACE(p.name);
    const double oracle = brute_force_optimum(p);
    for (const Params& v : variants) {
      const Result r = run_dp(p, v);
      ASSERT_EQ(r.status, Status::optimal) << r.message;
      expect_valid(p, r);
      EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << v.begin()->first << "=" << v.begin()->second;
      expect_bounds_at_least(r, oracle);
    }
  }
}

// A visit of a mutex group repeated by the relaxation makes the whole group
// critical: two visits of one group, both worth taking, only one allowed.
TEST(Dp, MutexGroupsAreElementaryToo) {
  GapShape g;
  g.visits = 8;
  g.mutex = true;
  g.windows = false;
  g.traversals = true;
  g.budget = 250.0;  // room for everything but the mutex partners
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Problem p = random_gap(seed, g);
    const double oracle = brute_force_optimum(p);
    const Result r = run_dp(p, {{"primal-start", "none"}});
    ASSERT_EQ(r.status, Status::optimal);
    expect_valid(p, r);
    EXPECT_NEAR(r.objective.at(0), oracle, 1e-6);
    solved += r.stats.at("critical_set_size") > 0;
  }
  EXPECT_GE(solved, 10);
}

}  // namespace
}  // namespace exsched::dp
