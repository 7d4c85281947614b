#pragma once
// What the gap backend tests (gap_*_test.cpp) share: running a backend on a
// seeded gap, the checker's verdict on its answer, the agreement of the three
// exact backends, a brute-force oracle over every route, and the runs of mip
// on both start-time models against it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "exsched/problem/check.hpp"
#include "exsched/solvers/registry.hpp"
#include "random_gap.hpp"

namespace exsched::mip::testing {

inline const char* const kExact[] = {"mip", "cbc", "glpk"};

inline Result run(const std::string& backend, const Problem& p, double time_limit = 60.0,
                  std::uint64_t seed = 1) {
  SolveOptions o;
  o.time_limit_s = time_limit;
  o.seed = seed;
  return make_gap_solver(backend)->solve(p, o);
}

// Valid per the checker, and the reported objective is the recomputed one.
inline void expect_valid(const Problem& p, const Result& r) {
  ASSERT_TRUE(has_schedule(r)) << r.backend << ": " << to_string(r.status) << " " << r.message;
  const CheckReport rep = check(p, r.schedule);
  ASSERT_TRUE(rep.valid()) << r.backend << ": " << rep.violations.front().message;
  ASSERT_EQ(rep.objective.size(), r.objective.size());
  for (std::size_t i = 0; i < rep.objective.size(); ++i) EXPECT_NEAR(rep.objective[i], r.objective[i], 1e-9);
}

inline GapShape shape_of(int k) {
  GapShape g;
  g.visits = 3 + k % 8;                  // 3 .. 10 visits
  g.windows = k % 4 != 1;
  g.mutex = k % 3 != 2;
  g.traversals = k % 5 < 3;
  g.integer_rewards = k % 2 == 0;
  g.same_end = k % 7 == 0;
  g.budget = 80.0 + 10.0 * (k % 9);
  return g;
}

// mip, cbc and glpk on `p`: each optimal and checker-valid (with a bound
// equal to its value when `check_bound`), all three equal to 1e-6
// (relative). Returns mip's optimum.
inline double expect_agree(const Problem& p, bool check_bound = false) {
  double value[3] = {0, 0, 0};
  for (int b = 0; b < 3; ++b) {
    const Result r = run(kExact[b], p);
    EXPECT_EQ(r.status, Status::optimal) << kExact[b] << ": " << r.message;
    if (r.status != Status::optimal) return -1.0;
    expect_valid(p, r);
    value[b] = r.objective.at(0);
    if (check_bound) {
      EXPECT_TRUE(r.bound.has_value()) << kExact[b];
      if (r.bound) {
        EXPECT_NEAR(*r.bound, value[b], 1e-6 * std::max(1.0, value[b])) << kExact[b];
      }
    }
  }
  EXPECT_NEAR(value[0], value[1], 1e-6 * std::max(1.0, value[1]));
  EXPECT_NEAR(value[0], value[2], 1e-6 * std::max(1.0, value[2]));
  return value[0];
}

// An oracle independent of the model: every visiting order by depth-first
// search (earliest starts, windows, mutex groups, the end by t_end). The best
// reward, or -1 when not even the empty schedule exists.
// Calls fn(route, reward) for every feasible route of the gap (each visit at
// its earliest start after the one before), the empty one included.
inline void for_each_route(const Problem& p, const std::function<void(const Route&, double)>& fn) {
  const Robot& r = p.robots[0];
  const std::size_t n = p.visits.size();
  std::vector<char> used(n, 0);
  std::vector<int> groups;
  Route route;
  std::function<void(SiteId, double, double)> dfs = [&](SiteId at, double t, double reward) {
    if (t + p.t(at, r.end) <= r.t_end + 1e-9) fn(route, reward);
    for (std::size_t i = 0; i < n; ++i) {
      const Visit& v = p.visits[i];
      if (used[i] || (v.mutex >= 0 && std::find(groups.begin(), groups.end(), v.mutex) != groups.end())) continue;
      const double start = std::max(v.window_open, t + p.t(at, v.from));
      if (start > v.window_close + 1e-9 || start + v.duration > r.t_end + 1e-9) continue;
      used[i] = 1;
      groups.push_back(v.mutex);
      route.visits.push_back({static_cast<VisitId>(i), start});
      dfs(v.to, start + v.duration, reward + v.reward.at(start));
      route.visits.pop_back();
      groups.pop_back();
      used[i] = 0;
    }
  };
  dfs(r.start, r.t_begin, 0.0);
}

inline double brute_force_optimum(const Problem& p) {
  double best = -1.0;
  for_each_route(p, [&](const Route&, double reward) { best = std::max(best, reward); });
  return best;
}

// mip with `params` on both start-time models (big-M, time-flow): optimal,
// checker-valid and equal to `oracle`. Returns in how many of the two runs
// the statistic `stat` was positive (the feature under test acted).
inline int expect_mip_reaches(const Problem& p, double oracle, const Params& params, const char* stat) {
  int acted = 0;
  for (const char* f : {"big-m", "time-flow"}) {
    SolveOptions o;
    o.params = params;
    o.params["formulation"] = f;
    const Result r = make_gap_solver("mip")->solve(p, o);
    EXPECT_EQ(r.status, Status::optimal) << f << ": " << r.message;
    if (r.status != Status::optimal) continue;
    expect_valid(p, r);
    EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << f;
    acted += r.stats.at(stat) > 0.0;
  }
  return acted;
}

// The k-th gap shape of the 40-gap sets (generic_cuts_keep_the_optimum below,
// IterationSplitAddsUp): `visits` visits, windows on three in
// four, mutexes on one in three, no traversals, budgets 90 to 125.
inline GapShape mixed_shape(int k, int visits) {
  GapShape g;
  g.visits = visits;
  g.mutex = k % 3 == 0;
  g.windows = k % 4 != 1;
  g.traversals = false;
  g.same_end = k % 5 != 0;
  g.budget = 90.0 + 5.0 * (k % 8);
  return g;
}

// A generic cut family (Gomory, c-MIR) at the root, on 40 gaps of 8-13
// visits (windows on three in four, mutexes on one in three) without a
// primal start, so that the root LP is fractional more often: mip reaches
// the brute-force optimum on both start-time models. Returns the runs in
// which the family made cuts (stat `stat`).
inline int generic_cuts_keep_the_optimum(std::uint64_t seed_base, const Params& params, const char* stat) {
  int with_cuts = 0;
  for (int k = 0; k < 40; ++k) {
    GapShape g = mixed_shape(k, 8 + k % 6);
    g.integer_rewards = k % 2 == 0;
    const Problem p = random_gap(seed_base + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    const double oracle = brute_force_optimum(p);
    EXPECT_GE(oracle, 0.0);
    if (oracle < 0.0) continue;
    Params all = params;
    all["primal-start"] = "none";
    with_cuts += expect_mip_reaches(p, oracle, all, stat);
  }
  return with_cuts;
}

}  // namespace exsched::mip::testing
