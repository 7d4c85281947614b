// The exact backends against a brute-force oracle over every route: gaps
// with shortcut traversals, and mip with the rows the root's fixing implies
// dropped.
#include <gtest/gtest.h>

#include "gap_backends_support.hpp"

namespace exsched::mip {
namespace {

using testing::GapShape;
using testing::random_gap;
using testing::kExact;
using testing::run;
using testing::expect_valid;
using testing::shape_of;
using testing::brute_force_optimum;
using testing::expect_mip_reaches;

// A traversal shorter than the travel between its ends is a shortcut; the
// model's windows must allow every path through such visits (a bound from
// direct travel alone cut off feasible schedules, and cbc and glpk, on the
// same model, agreed with it). Checked against the oracle, on gaps where
// shortcuts are common (traversals to random sites take 1-10 minutes).
TEST(GapBackends, OptimumEqualsBruteForceWithShortcutTraversals) {
  int with_shortcut = 0;
  for (int k = 0; k < 120; ++k) {
    GapShape g = shape_of(k);
    g.visits = 3 + k % 5;  // 3 .. 7 visits (mutex partners included)
    g.traversals = true;
    const Problem p = random_gap(50'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    bool shortcut = false;
    for (const Visit& v : p.visits) shortcut = shortcut || v.duration < p.t(v.from, v.to) - 1e-9;
    with_shortcut += shortcut;
    const double oracle = brute_force_optimum(p);
    ASSERT_GE(oracle, 0.0);  // validate() keeps the direct trip feasible
    for (const char* b : kExact) {
      const Result r = run(b, p);
      ASSERT_EQ(r.status, Status::optimal) << b << ": " << r.message;
      expect_valid(p, r);
      EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << b;
    }
  }
  EXPECT_GE(with_shortcut, 40);
}

// After the root's reduced-cost fixing, the rows its bounds imply leave the
// LP for the whole tree (and rows left with one unfixed column become its
// bounds). The optimum stays the brute-force one, in both formulations with
// start times, and the rows really go (stats rows_dropped_at_root).
TEST(GapBackends, RowsDroppedAtTheRootKeepTheOptimum) {
  int dropped_runs = 0;
  for (int k = 0; k < 40; ++k) {
    GapShape g;
    g.visits = 12 + k % 4;
    g.mutex = k % 3 == 0;
    g.traversals = false;
    g.same_end = true;
    g.budget = 100.0 + 5.0 * (k % 8);
    const Problem p = random_gap(60'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    const double oracle = brute_force_optimum(p);
    ASSERT_GE(oracle, 0.0);
    // No start: the root's rounding heuristic leaves a tree to fix columns
    // in; drop whatever the bounds imply, however little.
    dropped_runs += expect_mip_reaches(p, oracle, {{"primal-start", "none"}, {"drop-rows-share", "0"}},
                                       "rows_dropped_at_root");
  }
  EXPECT_GE(dropped_runs, 10);
}

}  // namespace
}  // namespace exsched::mip
