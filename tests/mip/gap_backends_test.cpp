// The three exact gap backends (`mip`, `cbc`, `glpk`) on the same seeded gap
// models: the same optimal objective, checker-valid schedules, infeasible
// gaps reported infeasible, and time-limited runs that keep a valid
// incumbent and a valid bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "exsched/mip/gap_model.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/solvers/registry.hpp"
#include "random_gap.hpp"

namespace exsched::mip {
namespace {

using testing::GapShape;
using testing::random_gap;

const char* const kExact[] = {"mip", "cbc", "glpk"};

Result run(const std::string& backend, const Problem& p, double time_limit = 60.0,
           std::uint64_t seed = 1) {
  SolveOptions o;
  o.time_limit_s = time_limit;
  o.seed = seed;
  return make_gap_solver(backend)->solve(p, o);
}

// Valid per the checker, and the reported objective is the recomputed one.
void expect_valid(const Problem& p, const Result& r) {
  ASSERT_TRUE(has_schedule(r)) << r.backend << ": " << to_string(r.status) << " " << r.message;
  const CheckReport rep = check(p, r.schedule);
  ASSERT_TRUE(rep.valid()) << r.backend << ": " << rep.violations.front().message;
  ASSERT_EQ(rep.objective.size(), r.objective.size());
  for (std::size_t i = 0; i < rep.objective.size(); ++i) EXPECT_NEAR(rep.objective[i], r.objective[i], 1e-9);
}

GapShape shape_of(int k) {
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
double expect_agree(const Problem& p, bool check_bound = false) {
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

// 240 gaps with mutexes, windows, traversals: the three agree to 1e-6.
TEST(GapBackends, MipCbcGlpkAgreeOn240SeededGaps) {
  int nontrivial = 0;
  for (int k = 0; k < 240; ++k) {
    const Problem p = random_gap(10'000 + static_cast<std::uint64_t>(k), shape_of(k));
    SCOPED_TRACE(p.name);
    if (expect_agree(p, true) > 0) ++nontrivial;
  }
  EXPECT_GE(nontrivial, 200);  // most gaps have something worth doing
}

// OPTW-like: depot start = end, point visits with windows, 12 to 20 visits.
// Rewards that are multiples of 10 (as in the Solomon OPTW files): our
// search prunes against the objective's lattice (offset + gcd * Z); the
// optimum must still be the references' one.
TEST(GapBackends, MipCbcGlpkAgreeWhenRewardsShareAFactor) {
  for (int k = 0; k < 30; ++k) {
    GapShape g = shape_of(k);
    g.integer_rewards = true;
    g.visits = 6 + k % 9;
    Problem p = random_gap(70'000 + static_cast<std::uint64_t>(k), g);
    for (Visit& v : p.visits) v.reward = Reward::constant(10.0 * v.reward.at(0.0));
    SCOPED_TRACE(p.name);
    EXPECT_NEAR(std::fmod(expect_agree(p), 10.0), 0.0, 1e-9);
  }
}

// Without binding windows `mip` drops the start times (formulation budget,
// exact there with its subtour separation); it must agree with its big-M
// model and with CBC, and fall back to big-M where a window binds. CBC and
// GLPK have no subtour separation: they refuse the budget formulation.
TEST(GapBackends, BudgetFormulationWhereExactAgreesWithBigM) {
  int budget_used = 0, fell_back = 0;
  for (int k = 0; k < 40; ++k) {
    GapShape g = shape_of(k);
    g.windows = k % 5 != 0;  // one in five keeps binding windows
    g.visits = 5 + k % 12;
    const Problem p = random_gap(80'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    const Result def = run("mip", p);
    SolveOptions o;
    o.params = {{"formulation", "big-m"}};
    const Result big_m = make_gap_solver("mip")->solve(p, o);
    const Result cbc = run("cbc", p);
    for (const Result* r : {&def, &big_m, &cbc}) {
      ASSERT_EQ(r->status, Status::optimal) << r->backend << ": " << r->message;
      expect_valid(p, *r);
    }
    EXPECT_NEAR(def.objective.at(0), big_m.objective.at(0), 1e-6);
    EXPECT_NEAR(def.objective.at(0), cbc.objective.at(0), 1e-6);
    EXPECT_EQ(big_m.stats.at("formulation"), 0.0);
    if (def.stats.at("formulation") == 2.0) ++budget_used;
    else ++fell_back;
  }
  // Travel rounded down to 0.1 breaks the triangle inequality on many of
  // these gaps, and binding windows on others: both fall back to big-M.
  EXPECT_GE(budget_used, 5);
  EXPECT_GE(fell_back, 5);
  SolveOptions o;
  o.params = {{"formulation", "budget"}};
  const Result r = make_gap_solver("cbc")->solve(random_gap(1, shape_of(1)), o);
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("option 'formulation': unknown value 'budget' (known: auto, big-m, time-flow)"),
            std::string::npos)
      << r.message;
}

TEST(GapBackends, MipCbcGlpkAgreeOnOptwLikeInstancesUpTo20Visits) {
  for (int k = 0; k < 30; ++k) {
    GapShape g;
    g.visits = 12 + k % 9;
    g.mutex = false;
    g.traversals = false;
    g.same_end = true;
    g.budget = 70.0 + 2.0 * (k % 10);
    const Problem p = random_gap(20'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    expect_agree(p);
  }
}

// An oracle independent of the model: every visiting order by depth-first
// search (earliest starts, windows, mutex groups, the end by t_end). The best
// reward, or -1 when not even the empty schedule exists.
// Calls fn(route, reward) for every feasible route of the gap (each visit at
// its earliest start after the one before), the empty one included.
void for_each_route(const Problem& p, const std::function<void(const Route&, double)>& fn) {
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

double brute_force_optimum(const Problem& p) {
  double best = -1.0;
  for_each_route(p, [&](const Route&, double reward) { best = std::max(best, reward); });
  return best;
}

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

// mip with `params` on both start-time models (big-M, time-flow): optimal,
// checker-valid and equal to `oracle`. Returns in how many of the two runs
// the statistic `stat` was positive (the feature under test acted).
int expect_mip_reaches(const Problem& p, double oracle, const Params& params, const char* stat) {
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

// The k-th gap shape of the 40-gap sets below: `visits` visits, windows on three in
// four, mutexes on one in three, no traversals, budgets 90 to 125.
GapShape mixed_shape(int k, int visits) {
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
int generic_cuts_keep_the_optimum(std::uint64_t seed_base, const Params& params, const char* stat) {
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

// The LP objective cutoff (on by default) prunes nodes and fixes
// strong-branching sides without losing the optimum; with strong branching
// on (so that its sides are cut off too), and without primal start (so that
// incumbents change during the search, and the cutoff with them).
TEST(GapBackends, LpCutoffKeepsTheOptimum) {
  EXPECT_GE(generic_cuts_keep_the_optimum(68'000, {{"lp-cutoff", "true"}, {"strong-branching", "5"}}, "lp_cutoffs"), 5);
  EXPECT_EQ(generic_cuts_keep_the_optimum(68'000, {{"lp-cutoff", "false"}}, "lp_cutoffs"), 0);
}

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

// The search options that change the tree but not the problem: visits
// branched first, the tree's c-MIR rounds off, the rounding heuristic
// without its ils polish. Each reaches the brute-force optimum.
TEST(GapBackends, SearchOptionsKeepTheOptimum) {
  const Params variants[] = {{{"visits-first", "true"}}, {{"mir-in-tree", "false"}}, {{"polish", "none"}},
                             {{"strong-branching", "5"}}, {{"lp-exact-row-weights", "false"}}, {{"backtrack", "1"}},
                             {{"polish-idle", "200"}}};
  for (const Params& v : variants)
    EXPECT_GE(generic_cuts_keep_the_optimum(63'000, v, "nodes"), 1) << v.begin()->first;
}

// Root restarts (the root's cut loop and fixing again once the fixing has
// fixed columns) keep the optimum, and they happen (stat root_restarts).
TEST(GapBackends, RootRestartsKeepTheOptimum) {
  EXPECT_GE(generic_cuts_keep_the_optimum(65'000, {{"root-restarts", "3"}}, "root_restarts"), 3);
}

// The split of the LP iterations (stats root_iterations, plunge_node_iterations,
// queue_node_iterations, cut_iterations, strong_branching_iterations): the
// parts that do not overlap add up to at most the total, the queue nodes are
// nodes below the root, and on 40 gaps of 14-18 visits (no start, no polish,
// no strong branching, so that the trees are deep) both kinds of node
// occur. Fails when a part is counted twice or a node's first LP is booked
// to the wrong kind.
TEST(GapBackends, IterationSplitAddsUp) {
  int plunged = 0, queued = 0, cut = 0;
  for (int k = 0; k < 40; ++k) {
    const Problem p = random_gap(69'000 + static_cast<std::uint64_t>(k), mixed_shape(k, 14 + k % 5));
    SCOPED_TRACE(p.name);
    SolveOptions o;
    o.params = {{"formulation", "time-flow"}, {"primal-start", "none"}, {"polish", "none"}, {"strong-branching", "0"}};
    const Result r = make_gap_solver("mip")->solve(p, o);
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    const auto st = [&](const char* key) { return r.stats.at(key); };
    const double total = st("lp_iterations");
    // Root (with its cut re-solves), node first LPs of either kind and the
    // strong-branching trials are disjoint; the tree's cut re-solves and the
    // root's reduced-LP re-solve are the rest.
    EXPECT_LE(st("root_iterations") + st("plunge_node_iterations") + st("queue_node_iterations") +
                  st("strong_branching_iterations"),
              total);
    EXPECT_LE(st("cut_iterations"), total);
    EXPECT_LE(st("queue_nodes"), std::max(0.0, st("nodes") - 1.0));
    if (st("nodes") <= 1.0) {
      EXPECT_EQ(st("plunge_node_iterations") + st("queue_node_iterations"), 0.0);
    }
    plunged += st("plunge_node_iterations") > 0.0;
    queued += st("queue_node_iterations") > 0.0;
    cut += st("cut_iterations") > 0.0;
  }
  EXPECT_GE(plunged, 5);
  EXPECT_GE(queued, 5);
  EXPECT_GE(cut, 5);
}

// The tree feeds the pseudocosts: child LPs that rise over their parent's
// value are observed as gains (stat branch_gains). Until session 8 the
// gain was taken after the child's value had replaced the parent's, so
// every observation was 0 and pseudocost branching picked by index. With
// reliability 0 the pseudocosts pick from the first branching on, and the
// optimum is still the brute-force one.
TEST(GapBackends, PseudocostsLearnFromTheTree) {
  EXPECT_GE(generic_cuts_keep_the_optimum(64'000, {{"reliability", "0"}}, "branch_gains"), 10);
}

// validate() rejects such a gap, so a pipeline never makes one; the backends
// still answer it with a proof rather than a crash or a bogus schedule.
TEST(GapBackends, GapTooShortToReachTheEndIsInfeasible) {
  int tested = 0;
  for (int k = 0; k < 12; ++k) {
    GapShape g = shape_of(k);
    Problem p = random_gap(30'000 + static_cast<std::uint64_t>(k), g);
    // Start and end far apart, interval shorter than the trip.
    p.robots[0].t_end = p.robots[0].t_begin + 0.5 * p.t(p.robots[0].start, p.robots[0].end);
    if (p.t(p.robots[0].start, p.robots[0].end) <= 0.0) continue;
    // A shortcut traversal can still make it (see the test above): then the
    // backends must find the oracle's optimum instead.
    const double oracle = brute_force_optimum(p);
    for (const char* b : kExact) {
      const Result r = run(b, p);
      if (oracle >= 0.0) {
        ASSERT_EQ(r.status, Status::optimal) << b << " on " << p.name << ": " << r.message;
        EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << b;
        continue;
      }
      EXPECT_EQ(r.status, Status::infeasible) << b << " on " << p.name << ": " << r.message;
      EXPECT_FALSE(has_schedule(r));
    }
    tested += oracle < 0.0;
  }
  EXPECT_GE(tested, 10);
}

// A search stopped by the time limit keeps a checker-valid incumbent and a
// bound no better than the optimum (for a maximisation: not below it).
TEST(GapBackends, TimeLimitedRunKeepsValidIncumbentAndBound) {
  GapShape g;  // a pure orienteering gap (no windows): hard enough for 0.05 s
  g.visits = 34;
  g.budget = 200.0;
  g.windows = false;
  const Problem p = random_gap(424242, g);
  const Result exact = run("mip", p, 120.0);
  ASSERT_EQ(exact.status, Status::optimal) << exact.message;
  const double optimum = exact.objective.at(0);
  for (const char* b : kExact) {
    const Result r = run(b, p, 0.05);
    SCOPED_TRACE(b);
    if (r.status == Status::optimal && std::string(b) != "mip") {  // a reference solver was fast
      EXPECT_NEAR(r.objective.at(0), optimum, 1e-6);
      continue;
    }
    ASSERT_EQ(r.status, Status::time_limit) << r.message;
    expect_valid(p, r);
    EXPECT_LE(r.objective.at(0), optimum + 1e-6);
    ASSERT_TRUE(r.bound.has_value());
    EXPECT_GE(*r.bound, optimum - 1e-6);
    EXPECT_LT(r.wall_time_s, 1.0);
  }
  // Our node limit stops the same way.
  SolveOptions o;
  o.node_limit = 3;
  const Result r = make_gap_solver("mip")->solve(p, o);
  if (r.status != Status::optimal) {
    ASSERT_EQ(r.status, Status::node_limit);
    expect_valid(p, r);
    ASSERT_TRUE(r.bound.has_value());
    EXPECT_GE(*r.bound, optimum - 1e-6);
  }
}

TEST(GapBackends, SameSeedGivesTheSameSchedule) {
  const Problem p = random_gap(777, shape_of(5));
  for (const char* b : kExact) {
    const Result a = run(b, p, 60.0, 9), c = run(b, p, 60.0, 9);
    EXPECT_EQ(a.schedule, c.schedule) << b;
  }
}

TEST(GapBackends, UnsupportedProblemsSaySo) {
  Problem p = random_gap(5, shape_of(3));
  Problem with_request = p;
  with_request.visits[0].required = true;
  Problem travel = p;
  travel.objectives = {{ObjectiveKind::travel_time, "travel"}};
  for (const char* b : kExact) {
    const Result r1 = run(b, with_request);
    EXPECT_EQ(r1.status, Status::unsupported) << b;
    EXPECT_NE(r1.message.find("optional visits only"), std::string::npos) << r1.message;
    EXPECT_EQ(run(b, travel).status, Status::unsupported) << b;
  }
}

// A reward that grows with the start time: the exact model waits for it.
TEST(GapBackends, TimeDependentRewardWaitsForTheBestStart) {
  Problem p = random_gap(8, shape_of(0));
  p.visits.resize(1);
  p.visits[0].mutex = -1;
  p.visits[0].window_open = -kInfTime;
  p.visits[0].window_close = kInfTime;
  p.visits[0].reward = Reward::piecewise({{0.0, 1.0}, {40.0, 9.0}, {60.0, 2.0}});
  p.robots[0].t_end = 200.0;
  const Visit& v = p.visits[0];
  const double latest = p.robots[0].t_end - v.duration - p.t(v.to, p.robots[0].end);
  const double earliest = p.t(p.robots[0].start, v.from);
  ASSERT_GT(latest, 40.0);
  ASSERT_LT(earliest, 40.0);
  for (const char* b : kExact) {
    const Result r = run(b, p);
    SCOPED_TRACE(b);
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    expect_valid(p, r);
    ASSERT_EQ(r.schedule.routes[0].visits.size(), 1u);
    EXPECT_NEAR(r.schedule.routes[0].visits[0].start, 40.0, 1e-6);  // the peak
    EXPECT_NEAR(r.objective.at(0), 9.0, 1e-6);
  }
}

// Piecewise-linear rewards (the office world's sampled Eq. 5 kind): the three
// agree on 40 gaps, and every schedule's reward is the checker's.
TEST(GapBackends, MipCbcGlpkAgreeWithTimeDependentRewards) {
  for (int k = 0; k < 40; ++k) {
    GapShape g = shape_of(k);
    g.visits = 3 + k % 6;
    Problem p = random_gap(40'000 + static_cast<std::uint64_t>(k), g);
    std::mt19937_64 rng(static_cast<std::uint64_t>(k));
    for (Visit& v : p.visits) {
      std::vector<Reward::Point> pts;
      for (double t = 0; t <= p.robots[0].t_end; t += 10.0 + static_cast<double>(rng() % 20))
        pts.push_back({t, static_cast<double>(rng() % 10)});
      v.reward = Reward::piecewise(pts);
    }
    SCOPED_TRACE(p.name);
    expect_agree(p);
  }
}

// The time-flow formulation is the same problem: same optima as big-M, for
// constant and for time-dependent rewards, through ours and through CBC.
TEST(GapBackends, TimeFlowFormulationHasTheSameOptima) {
  for (int k = 0; k < 30; ++k) {
    GapShape g = shape_of(k);
    g.visits = 3 + k % 7;
    Problem p = random_gap(50'000 + static_cast<std::uint64_t>(k), g);
    if (k % 2)
      for (Visit& v : p.visits) v.reward = Reward::piecewise({{0.0, 2.0}, {50.0, 7.0}, {100.0, 1.0}});
    SCOPED_TRACE(p.name);
    const Result ref = run("mip", p);
    ASSERT_EQ(ref.status, Status::optimal) << ref.message;
    for (const char* b : {"mip", "cbc"}) {
      SolveOptions o;
      o.params["formulation"] = "time-flow";
      const Result r = make_gap_solver(b)->solve(p, o);
      ASSERT_EQ(r.status, Status::optimal) << b << ": " << r.message;
      expect_valid(p, r);
      EXPECT_NEAR(r.objective.at(0), ref.objective.at(0), 1e-6 * std::max(1.0, ref.objective.at(0))) << b;
    }
  }
}

TEST(GapBackends, CallerIncumbentIsUsedAndNeverLost) {
  const Problem p = random_gap(99, shape_of(6));
  const Result best = run("mip", p);
  ASSERT_EQ(best.status, Status::optimal);
  SolveOptions o;
  o.incumbent = best.schedule;
  o.node_limit = 0;  // no node at all: the incumbent is all there is
  o.params["primal-start"] = "none";
  const Result r = make_gap_solver("mip")->solve(p, o);
  expect_valid(p, r);
  EXPECT_NEAR(r.objective.at(0), best.objective.at(0), 1e-9);
}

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
