// window-split: the three exact backends keep the brute-force optimum on the
// split model, and the split model's copies partition each window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "exsched/mip/gap_model.hpp"
#include "gap_backends_support.hpp"

namespace exsched::mip {
namespace {

using testing::GapShape;
using testing::random_gap;
using testing::kExact;
using testing::expect_valid;
using testing::shape_of;
using testing::for_each_route;

// window-split: each wide window becomes copies with sub-windows, at most one
// visited. On 60 gaps with windows on three in four (the others have none,
// so every visit is split), mutexes, traversals and shortcuts, all three
// backends reach the brute-force optimum at two split shares; the copies
// exist (stat visits_split), and the best route, given as the caller's
// incumbent, is encoded into the copies (primal_start_reward) whatever
// sub-window its starts fall in.
TEST(GapBackends, WindowSplitKeepsTheOptimum) {
  int split_runs = 0;
  for (int k = 0; k < 60; ++k) {
    GapShape g = shape_of(k);
    g.visits = 4 + k % 5;  // 4 .. 8 visits
    const Problem p = random_gap(71'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    double oracle = -1.0;
    Route best_route;
    for_each_route(p, [&](const Route& route, double reward) {
      if (reward > oracle) oracle = reward, best_route = route;
    });
    ASSERT_GE(oracle, 0.0);
    for (const char* share : {"0.2", "0.5"})
      for (const char* b : kExact) {
        SolveOptions o;
        o.params["window-split"] = share;
        o.params["formulation"] = k % 2 == 0 ? "time-flow" : "big-m";
        const Result r = make_gap_solver(b)->solve(p, o);
        ASSERT_EQ(r.status, Status::optimal) << b << " " << share << ": " << r.message;
        expect_valid(p, r);
        EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << b << " " << share;
        split_runs += r.stats.at("visits_split") > 0.0;
      }
    Schedule s;
    s.routes.push_back(best_route);
    SolveOptions o;
    o.incumbent = s;
    o.node_limit = 0;
    o.params["primal-start"] = "none";
    o.params["window-split"] = "0.2";
    const Result r = make_gap_solver("mip")->solve(p, o);
    expect_valid(p, r);
    EXPECT_NEAR(r.stats.at("primal_start_reward"), oracle, 1e-6);
  }
  EXPECT_GE(split_runs, 200);  // of 360
}

// The split model itself: the copies of a visit partition its window
// (clipped to the interval), share one mutex group, and are named after it.
TEST(GapModel, WindowSplitCopiesPartitionTheWindow) {
  GapShape g = shape_of(3);
  g.windows = false;
  const Problem p = random_gap(71'500, g);
  const GapModel m(p, GapFormulation::time_flow, true, 0.25);
  const Problem& s = m.problem();
  const Robot& r = p.robots[0];
  EXPECT_EQ(m.visits_split(), static_cast<int>(p.visits.size()));
  std::size_t c = 0;
  for (const Visit& v : p.visits) {
    const double lo = std::max(v.window_open, r.t_begin), hi = std::min(v.window_close, r.t_end);
    const std::size_t n = static_cast<std::size_t>(std::ceil((hi - lo) / (0.25 * (r.t_end - r.t_begin)) - 1e-9));
    EXPECT_EQ(s.visits[c].window_open, lo);
    for (std::size_t q = 0; q < n; ++q, ++c) {
      ASSERT_LT(c, s.visits.size());
      EXPECT_EQ(s.visits[c].name, v.name + "#" + std::to_string(q));
      EXPECT_EQ(s.visits[c].mutex, s.visits[c - q].mutex);
      EXPECT_GE(s.visits[c].mutex, 0);
      EXPECT_LE(s.visits[c].window_close - s.visits[c].window_open, 0.25 * (r.t_end - r.t_begin) + 1e-9);
      if (q > 0) {
        EXPECT_EQ(s.visits[c].window_open, s.visits[c - 1].window_close);
      }
    }
    EXPECT_EQ(s.visits[c - 1].window_close, hi);
  }
  EXPECT_EQ(c, s.visits.size());
  // Without a split share the caller's problem is the model's.
  const GapModel plain(p, GapFormulation::time_flow);
  EXPECT_EQ(&plain.problem(), &p);
  EXPECT_EQ(plain.visits_split(), 0);
}

}  // namespace
}  // namespace exsched::mip
