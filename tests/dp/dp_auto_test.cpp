// dp with algorithm=auto: the labeling, handing over to the pulse after
// auto-labels extended labels (or at once when the backward pass of the
// completion bound needs more than auto-backward-labels). Exact on random
// small gaps against the brute-force oracle whatever the handover point;
// the user's node limit counts the labeling's and the pulse's work
// together; the same seed, the same result; time-dependent rewards run the
// labeling alone.
#include <gtest/gtest.h>

#include <string>

#include "dp_support.hpp"

namespace exsched::dp {
namespace {

using mip::testing::brute_force_optimum;
using testing::expect_bounds_at_least;
using testing::expect_valid;
using testing::medium;
using testing::run_dp;

Params automatic(Params extra = {}) {
  extra["algorithm"] = "auto";
  return extra;
}

// 160 gaps (shape_of, mixed_shape with traversals; a matrix without the
// triangle inequality): the handover at once, after a few labels, never,
// and at once because the backward pass is over its budget.
TEST(DpAuto, EqualsBruteForceWhereverTheLabelingHandsOver) {
  const Params variants[] = {
      automatic({{"auto-labels", "0"}, {"primal-start", "none"}}),
      automatic({{"auto-labels", "3"}, {"primal-start", "none"}}),
      automatic({{"auto-labels", "1000000"}}),
      automatic({{"auto-backward-labels", "2"}, {"primal-start", "none"}}),
      automatic(),
  };
  int handed_over = 0, kept = 0, skipped_backward = 0;
  for (int k = 0; k < 160; ++k) {
    const Problem p = testing::mixed_set_gap(k, 80, 120, 230'000, 250'000);
    SCOPED_TRACE(p.name);
    const double oracle = brute_force_optimum(p);
    ASSERT_GE(oracle, 0.0);
    for (const Params& v : variants) {
      const Result r = run_dp(p, v);
      ASSERT_EQ(r.status, Status::optimal) << r.message;
      expect_valid(p, r);
      EXPECT_NEAR(r.objective.at(0), oracle, 1e-6);
      expect_bounds_at_least(r, oracle);
      EXPECT_NEAR(*r.bound, oracle, 1e-6);
      const bool h = r.stats.at("auto_handover") > 0;
      handed_over += h;
      kept += !h;
      skipped_backward += r.stats.at("completion_bound_complete") == 0.0;
      // The pulse ran exactly when the labeling handed over.
      EXPECT_EQ(r.stats.count("pulse_probes") > 0, h);
    }
  }
  EXPECT_GE(handed_over, 300) << "auto-labels 0 and 3 and the backward budget must hand over";
  EXPECT_GE(kept, 100) << "with a large auto-labels the labeling must finish alone";
  EXPECT_GE(skipped_backward, 100) << "auto-backward-labels 2 must drop the backward pass";
}

// The user's node limit covers both phases: before the handover it stops
// the labeling, after it the pulse, and the count never passes it.
TEST(DpAuto, NodeLimitCountsBothPhases) {
  const Problem p = medium();
  const Result full = run_dp(p, automatic({{"auto-labels", "100"}}));
  ASSERT_EQ(full.status, Status::optimal) << full.message;
  ASSERT_EQ(full.stats.at("auto_handover"), 1.0);
  const double opt = full.objective.at(0);
  for (long long nodes : {50LL, 400LL}) {
    SCOPED_TRACE(nodes);
    const Result r = run_dp(p, automatic({{"auto-labels", "100"}, {"primal-start", "none"}}), 60.0, 1, nodes);
    ASSERT_EQ(r.status, Status::node_limit) << r.message;
    EXPECT_EQ(r.stats.at("auto_handover"), nodes > 100 ? 1.0 : 0.0);
    EXPECT_LE(r.stats.at("labels_extended"), static_cast<double>(nodes));
    expect_valid(p, r);
    expect_bounds_at_least(r, opt);
    EXPECT_LE(r.objective.at(0), opt + 1e-6);
  }
}

TEST(DpAuto, SameSeedSameResult) {
  const Problem p = medium();
  for (const char* labels : {"0", "100", "30000"}) {
    SCOPED_TRACE(labels);
    const Result a = run_dp(p, automatic({{"auto-labels", labels}}), 60.0, 5);
    const Result b = run_dp(p, automatic({{"auto-labels", labels}}), 60.0, 5);
    ASSERT_EQ(a.status, Status::optimal) << a.message;
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.schedule, b.schedule);
    EXPECT_EQ(a.bound, b.bound);
    EXPECT_EQ(a.stats.at("labels_extended"), b.stats.at("labels_extended"));
    EXPECT_EQ(a.stats.at("auto_handover"), b.stats.at("auto_handover"));
  }
}

// Time-dependent rewards: the pulse cannot take them, so auto is the
// labeling alone, with its answer.
TEST(DpAuto, TimeDependentRewardsRunTheLabelingAlone) {
  Problem p = medium();
  p.visits[0].reward = Reward::piecewise({{0.0, 1.0}, {40.0, 9.0}, {60.0, 2.0}});
  const Result a = run_dp(p, automatic({{"auto-labels", "0"}}));
  const Result l = run_dp(p, {{"algorithm", "labeling"}});
  ASSERT_EQ(a.status, Status::optimal) << a.message;
  ASSERT_EQ(l.status, Status::optimal) << l.message;
  EXPECT_EQ(a.schedule, l.schedule);
  EXPECT_EQ(a.stats.count("auto_handover"), 0u);
  EXPECT_EQ(a.stats.count("pulse_probes"), 0u);
}

}  // namespace
}  // namespace exsched::dp
