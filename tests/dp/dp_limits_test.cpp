// dp under limits: a time, node or label limit ends a solve with that status,
// a checker-valid incumbent and a valid bound; the label budget is honoured;
// the same seed gives the same result; what dp refuses, it says why.
#include <gtest/gtest.h>

#include <string>

#include "dp_support.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/generators.hpp"

namespace exsched::dp {
namespace {

using testing::expect_bounds_at_least;
using testing::expect_valid;
using testing::large_optw;
using testing::medium;
using testing::run_dp;

double medium_optimum() {
  static const double v = [] {
    const Result r = run_dp(medium());
    EXPECT_EQ(r.status, Status::optimal);
    return r.objective.at(0);
  }();
  return v;
}

TEST(DpLimits, MediumInstanceIsProvenAndAgreesWithMip) {
  const Problem p = medium();
  const Result r = run_dp(p);
  ASSERT_EQ(r.status, Status::optimal) << r.message;
  expect_valid(p, r);
  const Result m = mip::testing::run("mip", p, 300.0);  // a safety net: about 15 s under the sanitizers
  ASSERT_EQ(m.status, Status::optimal) << m.message;
  EXPECT_NEAR(r.objective.at(0), m.objective.at(0), 1e-6);
  EXPECT_GT(r.stats.at("labels_created"), 0.0);
  EXPECT_GE(r.stats.at("dssr_iterations"), 1.0);
}

TEST(DpLimits, LabelBudgetIsHonouredWithAValidIncumbentAndBound) {
  const Problem p = medium();
  const double opt = medium_optimum();
  for (const char* start : {"ils", "none"}) {
    for (long long limit : {1LL, 50LL, 400LL}) {
      SCOPED_TRACE(std::string(start) + " " + std::to_string(limit));
      // (algorithm=auto hands over to the pulse at the label budget: dp_auto_test.cpp.)
      const Result r =
          run_dp(p, {{"algorithm", "labeling"}, {"label-limit", std::to_string(limit)}, {"primal-start", start}});
      ASSERT_EQ(r.status, Status::node_limit) << r.message;
      EXPECT_NE(r.message.find("label budget"), std::string::npos) << r.message;
      expect_valid(p, r);  // at least the empty route
      expect_bounds_at_least(r, opt);
      EXPECT_LE(r.stats.at("labels_peak"), static_cast<double>(limit));
      EXPECT_LE(r.objective.at(0), opt + 1e-6);
    }
  }
}

TEST(DpLimits, NodeLimitGivesAValidIncumbentAndBound) {
  const Problem p = medium();
  const double opt = medium_optimum();
  for (long long nodes : {0LL, 10LL, 300LL}) {
    const Result r = run_dp(p, {}, 60.0, 1, nodes);
    ASSERT_EQ(r.status, Status::node_limit);
    expect_valid(p, r);
    expect_bounds_at_least(r, opt);
    EXPECT_LE(r.stats.at("labels_extended"), static_cast<double>(nodes));
  }
}

TEST(DpLimits, TimeLimitOnALargeInstanceGivesAValidIncumbentAndBound) {
  const Problem p = large_optw();
  const Result r = run_dp(p, {}, 0.5);
  ASSERT_EQ(r.status, Status::time_limit) << r.message;
  EXPECT_LE(r.wall_time_s, 2.0);
  expect_valid(p, r);
  ASSERT_TRUE(r.bound.has_value());
  EXPECT_GE(*r.bound, r.objective.at(0));
  // The bound is at least the best schedule ils finds with much more time.
  SolveOptions o;
  o.time_limit_s = 3.0;
  const Result h = make_gap_solver("ils")->solve(p, o);
  ASSERT_TRUE(has_schedule(h));
  EXPECT_GE(*r.bound, h.objective.at(0) - 1e-6);
}

TEST(DpLimits, SameSeedSameResult) {
  const Problem p = medium();
  for (std::int64_t nodes : {-1, 200}) {
    const Result a = run_dp(p, {}, 60.0, 5, nodes);
    const Result b = run_dp(p, {}, 60.0, 5, nodes);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.schedule, b.schedule);
    EXPECT_EQ(a.bound, b.bound);
    EXPECT_EQ(a.stats.at("labels_created"), b.stats.at("labels_created"));
  }
}

TEST(DpLimits, TheCallersIncumbentIsUsedWhenValid) {
  const Problem p = medium();
  SolveOptions o;
  o.params = {{"algorithm", "labeling"}, {"primal-start", "none"}, {"label-limit", "1"}};
  o.incumbent = make_gap_solver("ils")->solve(p, {}).schedule;
  const double given = check(p, *o.incumbent).objective.at(0);
  const Result r = make_gap_solver("dp")->solve(p, o);
  EXPECT_EQ(r.status, Status::node_limit);
  EXPECT_NEAR(r.objective.at(0), given, 1e-9);
  // An invalid one (a visit twice) is ignored.
  Schedule bad = *o.incumbent;
  ASSERT_FALSE(bad.routes[0].visits.empty());
  bad.routes[0].visits.push_back(bad.routes[0].visits.front());
  o.incumbent = bad;
  const Result q = make_gap_solver("dp")->solve(p, o);
  expect_valid(p, q);
  EXPECT_NEAR(q.objective.at(0), 0.0, 1e-9);
}

TEST(DpLimits, UnsupportedProblemsSayWhy) {
  const Problem base = medium();
  auto dp = make_gap_solver("dp");
  Problem td = base;
  td.visits[3].reward = Reward::piecewise({{0.0, 1.0}, {100.0, 5.0}});
  EXPECT_TRUE(dp->supports(td).ok) << "time-dependent rewards are supported (dp_time_dependent_test.cpp)";
  Problem two = base;
  two.robots.push_back(two.robots[0]);
  EXPECT_FALSE(dp->supports(two).ok);
  EXPECT_NE(dp->supports(two).reason.find("one robot"), std::string::npos);
  Problem req = base;
  req.visits[0].required = true;
  EXPECT_FALSE(dp->supports(req).ok);
  Problem travel = base;
  travel.objectives = {{ObjectiveKind::travel_time, "travel"}};
  EXPECT_FALSE(dp->supports(travel).ok);
}

// With the pipeline (make_solver), an office interval with requests: dp
// solves its gaps, the schedule is valid.
TEST(DpLimits, OfficeIntervalThroughThePipeline) {
  OfficeParams op;
  op.seed = 3;
  const Problem p = generate_office(op);
  const Result r = make_solver("dp")->solve(p, {});
  ASSERT_TRUE(has_schedule(r)) << r.message;
  EXPECT_TRUE(check(p, r.schedule).valid());
}

}  // namespace
}  // namespace exsched::dp
