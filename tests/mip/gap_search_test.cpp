// The search options of mip on the gap model keep the brute-force optimum
// (LP cutoff, the tree's options, root restarts, pseudocosts), and its
// statistics of LP iterations add up.
#include <gtest/gtest.h>

#include <algorithm>

#include "gap_backends_support.hpp"

namespace exsched::mip {
namespace {

using testing::random_gap;
using testing::mixed_shape;
using testing::generic_cuts_keep_the_optimum;

// The LP objective cutoff (on by default) prunes nodes and fixes
// strong-branching sides without losing the optimum; with strong branching
// on (so that its sides are cut off too), and without primal start (so that
// incumbents change during the search, and the cutoff with them).
TEST(GapBackends, LpCutoffKeepsTheOptimum) {
  EXPECT_GE(generic_cuts_keep_the_optimum(68'000, {{"lp-cutoff", "true"}, {"strong-branching", "5"}}, "lp_cutoffs"), 5);
  EXPECT_EQ(generic_cuts_keep_the_optimum(68'000, {{"lp-cutoff", "false"}}, "lp_cutoffs"), 0);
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

}  // namespace
}  // namespace exsched::mip
