// dp with algorithm=pulse: exact on random small gaps (windows, mutex pairs,
// traversals and shortcuts; a travel matrix without the triangle
// inequality) against the brute-force oracle, the labeling and the MIP
// backends, with and without its bounding table; every bound it reports is
// at least the optimum; under a time or node limit a checker-valid
// incumbent and a valid bound; the same seed, the same result; time-
// dependent rewards are refused with a reason.
#include <gtest/gtest.h>

#include <string>

#include "dp_support.hpp"
#include "test_support.hpp"

namespace exsched::dp {
namespace {

using mip::testing::brute_force_optimum;
using mip::testing::kExact;
using testing::expect_bounds_at_least;
using testing::expect_valid;
using testing::large_optw;
using testing::medium;
using testing::run_dp;

Params pulse(Params extra = {}) {
  extra["algorithm"] = "pulse";
  return extra;
}

// 240 gaps: 100 of shape_of, 60 of mixed_shape (OPTW-like, 8..13 visits),
// 80 over a matrix without the triangle inequality. The pulse alone (no
// primal start), with the default table, without a table, with a table
// whose entries are mostly cut short (bounded by the successors they left
// open; with and without the backward bound and the probes), and with probes
// too short to finish, reaches the oracle; so does the labeling; the MIP
// backends on a sample of the first 160.
TEST(DpPulse, EqualsBruteForceTheLabelingAndTheMipBackends) {
  const Params variants[] = {
      pulse({{"primal-start", "none"}}),
      pulse(),
      pulse({{"pulse-bound-steps", "0"}, {"primal-start", "none"}}),
      pulse({{"pulse-bound-steps", "7"}, {"pulse-entry-pulses", "3"}, {"primal-start", "none"}}),
      pulse({{"pulse-bound-steps", "7"}, {"pulse-entry-pulses", "3"}, {"pulse-probe-ratio", "0"},
             {"completion-bound", "true"}, {"primal-start", "none"}}),
      pulse({{"pulse-probe-ratio", "0.01"}, {"primal-start", "none"}}),
  };
  int mutex = 0, rollback = 0, probed = 0;
  for (int k = 0; k < 240; ++k) {
    const Problem p = testing::mixed_set_gap(k, 100, 160, 170'000, 190'000);
    SCOPED_TRACE(p.name);
    for (const Visit& v : p.visits) mutex += v.mutex >= 0;
    const double oracle = brute_force_optimum(p);
    ASSERT_GE(oracle, 0.0);
    for (const Params& v : variants) {
      const Result r = run_dp(p, v);
      ASSERT_EQ(r.status, Status::optimal) << r.message;
      expect_valid(p, r);
      EXPECT_NEAR(r.objective.at(0), oracle, 1e-6);
      expect_bounds_at_least(r, oracle);
      EXPECT_NEAR(*r.bound, oracle, 1e-6);
      rollback += r.stats.at("pulse_pruned_rollback") > 0;
      probed += r.stats.at("pulse_probes") > 0;
    }
    const Result l = run_dp(p);
    ASSERT_EQ(l.status, Status::optimal) << l.message;
    EXPECT_NEAR(l.objective.at(0), oracle, 1e-6);
    // (The MIP models assume the triangle inequality: random_gap's gaps only.)
    if (k >= 160 || k % (4 * exsched::testing::kSanitizerSample) != 0) continue;
    for (const char* b : kExact) {
      const Result m = mip::testing::run(b, p);
      ASSERT_EQ(m.status, Status::optimal) << b << ": " << m.message;
      EXPECT_NEAR(m.objective.at(0), oracle, 1e-6) << b;
    }
  }
  EXPECT_GE(mutex, 60);
  EXPECT_GE(rollback, 20) << "rollback pruning must have cut some pulses";
  EXPECT_GE(probed, 240) << "the probes between the table's steps must have run";
}

TEST(DpPulse, MediumInstanceEqualsTheLabeling) {
  const Problem p = medium();
  const Result l = run_dp(p);
  ASSERT_EQ(l.status, Status::optimal) << l.message;
  for (const char* start : {"ils", "none"}) {
    const Result r = run_dp(p, pulse({{"primal-start", start}}));
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    expect_valid(p, r);
    EXPECT_NEAR(r.objective.at(0), l.objective.at(0), 1e-6);
    EXPECT_GT(r.stats.at("pulse_table_entries"), 0.0);
  }
}

TEST(DpPulse, NodeLimitGivesAValidIncumbentAndBound) {
  const Problem p = medium();
  const Result l = run_dp(p);
  ASSERT_EQ(l.status, Status::optimal);
  const double opt = l.objective.at(0);
  for (const char* steps : {"25", "0"})
    for (long long nodes : {0LL, 10LL, 300LL}) {
      SCOPED_TRACE(std::string(steps) + " " + std::to_string(nodes));
      const Result r = run_dp(p, pulse({{"pulse-bound-steps", steps}, {"primal-start", "none"}}), 60.0, 1, nodes);
      ASSERT_EQ(r.status, Status::node_limit) << r.message;
      expect_valid(p, r);  // at least the empty route
      expect_bounds_at_least(r, opt);
      EXPECT_LE(r.objective.at(0), opt + 1e-6);
      EXPECT_LE(r.stats.at("labels_extended"), static_cast<double>(nodes));
    }
}

// Cut in the search and cut in the bounding phase (all of the time given to it).
TEST(DpPulse, TimeLimitOnALargeInstanceGivesAValidIncumbentAndBound) {
  const Problem p = large_optw();
  SolveOptions o;
  o.time_limit_s = 3.0;
  const Result h = make_gap_solver("ils")->solve(p, o);
  ASSERT_TRUE(has_schedule(h));
  for (const char* share : {"0.3", "1"}) {
    SCOPED_TRACE(share);
    const Result r = run_dp(p, pulse({{"pulse-bound-share", share}}), 0.5);
    ASSERT_EQ(r.status, Status::time_limit) << r.message;
    EXPECT_LE(r.wall_time_s, 2.0);
    expect_valid(p, r);
    ASSERT_TRUE(r.bound.has_value());
    EXPECT_GE(*r.bound, r.objective.at(0));
    EXPECT_GE(*r.bound, h.objective.at(0) - 1e-6);  // at least what ils finds with much more time
  }
}

TEST(DpPulse, SameSeedSameResult) {
  const Problem p = medium();
  for (std::int64_t nodes : {-1, 2000}) {
    const Result a = run_dp(p, pulse(), 60.0, 5, nodes);
    const Result b = run_dp(p, pulse(), 60.0, 5, nodes);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.schedule, b.schedule);
    EXPECT_EQ(a.bound, b.bound);
    EXPECT_EQ(a.stats.at("labels_extended"), b.stats.at("labels_extended"));
  }
}

TEST(DpPulse, TimeDependentRewardsAreRefusedWithAReason) {
  Problem p = medium();
  p.visits[0].reward = Reward::piecewise({{0.0, 1.0}, {40.0, 9.0}, {60.0, 2.0}});
  const Result r = run_dp(p, pulse());
  EXPECT_EQ(r.status, Status::unsupported);
  EXPECT_NE(r.message.find("constant rewards"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace exsched::dp
