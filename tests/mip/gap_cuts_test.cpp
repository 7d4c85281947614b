// The cuts of mip on the gap model: Gomory, c-MIR and path cuts keep the
// brute-force optimum, and the path separator cuts every infeasible path
// and no feasible route.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "gap_backends_support.hpp"

namespace exsched::mip {
namespace {

using testing::GapShape;
using testing::random_gap;
using testing::for_each_route;
using testing::generic_cuts_keep_the_optimum;

// Gomory mixed-integer cuts (off by default) cut off no integer optimum.
TEST(GapBackends, GomoryCutsKeepTheOptimum) {
  EXPECT_GE(generic_cuts_keep_the_optimum(61'000, {{"gomory-cuts", "50"}, {"mir-cuts", "0"}}, "gomory_cuts"), 20);
}

// Nor do c-MIR cuts (on by default), which also aggregate the cuts added
// before them.
TEST(GapBackends, MirCutsKeepTheOptimum) {
  EXPECT_GE(generic_cuts_keep_the_optimum(62'000, {{"mir-cuts", "50"}}, "mir_cuts"), 20);
}

// Infeasible two-arc path cuts (on by default with time-flow only) cut off no
// integer optimum, in either start-time model.
TEST(GapBackends, PathCutsKeepTheOptimum) {
  EXPECT_GE(generic_cuts_keep_the_optimum(65'000, {{"path-cuts", "on"}}, "path_cuts"), 10);
}

// Small windowed gaps for the path-cut tests: `visits` visits, direct
// traversals, the same or another end site, budgets 90 .. 125.
GapShape windowed_shape(int k, int visits, bool mutex) {
  GapShape g;
  g.visits = visits;
  g.mutex = mutex;
  g.windows = true;
  g.traversals = false;
  g.same_end = k % 2 == 0;
  g.budget = 90.0 + 5.0 * (k % 8);
  return g;
}

// Every path cut holds at every feasible route: on small windowed gaps, all
// routes are enumerated (visits at their earliest starts), encoded as model
// columns, and the path separator must return no cut for any of them.
// (PathCutsKeepTheOptimum shows that the separator does cut LP points.)
TEST(GapBackends, PathCutsHoldAtEveryFeasibleRoute) {
  int routes = 0;
  for (int k = 0; k < 40; ++k) {
    const Problem p = random_gap(66'000 + static_cast<std::uint64_t>(k), windowed_shape(k, 6 + k % 4, k % 3 == 0));
    SCOPED_TRACE(p.name);
    for (const auto f : {mip::GapFormulation::big_m, mip::GapFormulation::time_flow}) {
      const mip::GapModel model(p, f, false);
      if (model.infeasible()) continue;
      // The longest paths looked for: every cut the separator has (the
      // two-arc ones and minimal infeasible paths of 3..20 arcs).
      auto sep = model.make_path_separator(20);
      std::vector<std::vector<double>> points;
      for_each_route(p, [&](const Route& route, double) {
        Schedule sch;
        sch.routes.push_back(route);
        if (auto x = model.encode(sch)) points.push_back(std::move(*x));
      });
      ASSERT_FALSE(points.empty());
      for (const auto& x : points) {
        std::vector<Cut> cuts;
        sep->separate(x, cuts);
        EXPECT_TRUE(cuts.empty()) << "a path cut removes a feasible route";
        ++routes;
      }
    }
  }
  EXPECT_GT(routes, 500);  // 780 routes in all
}

// The converse at integral points: every start-to-end path of model arcs
// that misses a window (by the problem's own timing, as for_each_route
// times it) is cut, by at least 1, once the separator looks for paths as
// long as it; some of them only the longer paths cut (no two-arc sub-path
// of theirs is infeasible). And every cut found so holds at every feasible
// route (its coefficients, not only its path, are checked).
TEST(GapBackends, LongPathCutsCutEveryInfeasiblePath) {
  int infeasible = 0, long_only = 0, checked = 0;
  for (int k = 0; k < 40; ++k) {
    const Problem p = random_gap(67'000 + static_cast<std::uint64_t>(k), windowed_shape(k, 7 + k % 3, false));
    SCOPED_TRACE(p.name);
    const mip::GapModel model(p, mip::GapFormulation::time_flow, false);
    if (model.infeasible()) continue;
    auto all = model.make_path_separator(20);
    auto two = model.make_path_separator(2);
    const Robot& r = p.robots[0];
    const auto& nodes = model.nodes();
    std::vector<int> path_arcs;
    std::vector<Cut> pool;
    // Arcs out of `from` (a node index, or kStart).
    auto out_of = [&](int from) {
      std::vector<int> out;
      for (int a = 0; a < static_cast<int>(model.arcs().size()); ++a)
        if (model.arcs()[static_cast<std::size_t>(a)].from == from) out.push_back(a);
      return out;
    };
    std::function<void(int, SiteId, double, bool, int)> dfs = [&](int at, SiteId site, double t, bool missed,
                                                                   int depth) {
      for (int a : out_of(at)) {
        const mip::GapModel::Arc& arc = model.arcs()[static_cast<std::size_t>(a)];
        path_arcs.push_back(a);
        if (arc.to == mip::GapModel::kEnd) {
          if (missed || t + p.t(site, r.end) > r.t_end + 1e-9) {
            std::vector<double> x(static_cast<std::size_t>(model.mip().lp.num_cols()), 0.0);
            for (int b : path_arcs) {
              const mip::GapModel::Arc& pa = model.arcs()[static_cast<std::size_t>(b)];
              x[static_cast<std::size_t>(pa.col)] = 1.0;
              if (pa.to >= 0) x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(pa.to)].y_col)] = 1.0;
            }
            ++infeasible;
            std::vector<Cut> cuts, cuts2;
            all->separate(x, cuts);
            two->separate(x, cuts2);
            double best = 0.0;
            for (const Cut& c : cuts) best = std::max(best, c.violation(x));
            EXPECT_GE(best, 1.0 - 1e-9) << "an infeasible path of " << path_arcs.size() << " arcs is not cut";
            long_only += cuts2.empty() && !cuts.empty();
            pool.insert(pool.end(), cuts.begin(), cuts.end());
          }
        } else if (depth < 6 && std::find_if(path_arcs.begin(), path_arcs.end() - 1, [&](int b) {
                                  return model.arcs()[static_cast<std::size_t>(b)].from == arc.to;
                                }) == path_arcs.end() - 1) {
          const Visit& v = p.visit(nodes[static_cast<std::size_t>(arc.to)].visit);
          const double start = std::max(v.window_open, t + p.t(site, v.from));
          const bool miss = missed || start > v.window_close + 1e-9;
          dfs(arc.to, v.to, start + v.duration, miss, depth + 1);
        }
        path_arcs.pop_back();
      }
    };
    dfs(mip::GapModel::kStart, r.start, r.t_begin, false, 0);
    for_each_route(p, [&](const Route& route, double) {
      Schedule sch;
      sch.routes.push_back(route);
      const auto x = model.encode(sch);
      if (!x) return;
      for (const Cut& c : pool) {
        EXPECT_LE(c.violation(*x), 1e-9) << "a path cut removes a feasible route";
        ++checked;
      }
    });
  }
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(long_only, 0);
  EXPECT_GT(checked, 1000);
  std::printf("infeasible paths %d, cut by the longer paths only %d, cut-route checks %d\n", infeasible, long_only,
              checked);
}

}  // namespace
}  // namespace exsched::mip
