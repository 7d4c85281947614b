// `ils` and `sails` as gap backends: valid schedules on random gaps (traversals,
// mutexes, time-dependent rewards), their own objective equal to the checker's,
// same seed -> same schedule, the time limit, the statuses, the warm start.
#include <gtest/gtest.h>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/registry.hpp"
#include "gap_fixtures.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

class OrienteeringBackend : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Solver> make() const { return make_gap_solver(GetParam()); }
  // Short runs for the tests: sails stops after 300 idle iterations.
  SolveOptions quick(std::uint64_t seed = 1) const {
    SolveOptions o;
    o.seed = seed;
    if (GetParam() == "sails") o.params["max-no-improve"] = "300";
    return o;
  }
};

void expect_valid(const Problem& p, const Result& r) {
  ASSERT_TRUE(has_schedule(r)) << to_string(r.status) << ": " << r.message;
  const CheckReport rep = check(p, r.schedule);
  ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
  ASSERT_EQ(rep.objective.size(), r.objective.size());
  for (std::size_t i = 0; i < r.objective.size(); ++i) EXPECT_NEAR(rep.objective[i], r.objective[i], 1e-9);
}

TEST_P(OrienteeringBackend, ValidOnRandomGaps) {
  for (double piecewise : {0.0, 0.5}) {
    for (std::uint64_t seed = 1; seed <= 15; ++seed) {
      testing::GapShape shape;
      shape.piecewise = piecewise;
      shape.same_ends = seed % 3 == 0;
      const Problem p = testing::random_gap(seed, shape);
      const Result r = make()->solve(p, quick(seed));
      EXPECT_TRUE(r.status == Status::feasible || r.status == Status::optimal) << to_string(r.status);
      EXPECT_EQ(r.backend, GetParam());
      expect_valid(p, r);
      EXPECT_GT(r.objective[0], 0.0);
      ASSERT_FALSE(r.trajectory.empty());
      EXPECT_NEAR(r.trajectory.back().second, r.objective[0], 1e-9);
      for (std::size_t k = 1; k < r.trajectory.size(); ++k) {
        EXPECT_GT(r.trajectory[k].second, r.trajectory[k - 1].second);
        EXPECT_GE(r.trajectory[k].first, r.trajectory[k - 1].first);
      }
      EXPECT_GE(r.stats.at("iterations"), 1.0);
    }
  }
}

TEST_P(OrienteeringBackend, SameSeedSameSchedule) {
  testing::GapShape shape;
  shape.visits = 60;
  shape.budget = 300;
  shape.piecewise = 0.3;
  const Problem p = testing::random_gap(42, shape);
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    const Result a = make()->solve(p, quick(seed));
    const Result b = make()->solve(p, quick(seed));
    EXPECT_EQ(a.schedule, b.schedule);
    EXPECT_EQ(a.stats.at("iterations"), b.stats.at("iterations"));
  }
}

TEST(Sails, FindsTheOptimumOfThePaperExample) {
  const Problem p = read_problem(testing::source_path("problems/examples/paper-figure3.json").string());
  const Result r = make_gap_solver("sails")->solve(p, {});
  expect_valid(p, r);
  // Section 5.2.3: L1, T12, T23, L3 with reward 6 is the best path.
  ASSERT_EQ(r.schedule.routes[0].visits.size(), 2u);
  EXPECT_EQ(p.visit(r.schedule.routes[0].visits[0].visit).name, "T12");
  EXPECT_EQ(p.visit(r.schedule.routes[0].visits[1].visit).name, "T23");
  EXPECT_DOUBLE_EQ(r.objective[2], 6.0);
}

// The paper's ILS: no duration floor, no random choice, no restarts.
SolveOptions paper_ils() {
  SolveOptions o;
  o.params = {{"max-no-improve", "150"},       {"random-start", "false"}, {"r-below-tour-size", "false"},
              {"restart-best", "0"},           {"duration-floor", "false"}, {"random-ties", "false"},
              {"chain-length", "1"}};
  return o;
}

TEST(Ils, InsertsAChainWhereOneVisitAtATimeCannotBuildIt) {
  // testing::chain_gap(): one visit at a time, the search is stuck at D, H1
  // (11); the chain H1 H2 H3 (or back along it) as one insertion earns 12,
  // the optimum, every seed. Same seed, same schedule.
  const Problem p = testing::chain_gap();
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    SolveOptions single;
    single.seed = seed;
    single.params["chain-length"] = "1";
    const Result a = make_gap_solver("ils")->solve(p, single);
    expect_valid(p, a);
    EXPECT_DOUBLE_EQ(a.objective[0], 11.0) << "seed " << seed;
    for (const char* k : {"2", "3", "4"}) {
      SolveOptions o;
      o.seed = seed;
      if (std::string(k) != "4") o.params["chain-length"] = k;
      const Result b = make_gap_solver("ils")->solve(p, o);
      expect_valid(p, b);
      EXPECT_DOUBLE_EQ(b.objective[0], 12.0) << "seed " << seed << " chain_length " << k;
      EXPECT_EQ(b.schedule.routes[0].visits.size(), 3u);
      EXPECT_EQ(make_gap_solver("ils")->solve(p, o).schedule, b.schedule);
    }
  }
}

TEST(Ils, InsertsByRewardSquaredOverShiftOnThePaperExample) {
  // From L1 to L3 in 25 minutes, T13 (3 rooms, L1 to L3 in 12) costs no time
  // beyond the direct travel: Shift 0, the highest ratio. T12 then fits before
  // it (ratio 2^2 / 10); T23 never fits after T13. On a tour of two visits S
  // wraps back to 1 every time, so the shake only removes T12 and the
  // insertion puts it back: the paper's ILS ends at 5 where hill-climbing's
  // marginal reward R / (D + dur) finds 6.
  const Problem p = read_problem(testing::source_path("problems/examples/paper-figure3.json").string());
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SolveOptions o = paper_ils();
    o.seed = seed;  // the paper's ILS makes no random choice
    const Result r = make_gap_solver("ils")->solve(p, o);
    expect_valid(p, r);
    ASSERT_EQ(r.schedule.routes[0].visits.size(), 2u);
    EXPECT_EQ(p.visit(r.schedule.routes[0].visits[0].visit).name, "T12");
    EXPECT_EQ(p.visit(r.schedule.routes[0].visits[1].visit).name, "T13");
    EXPECT_DOUBLE_EQ(r.objective[2], 5.0);
  }
}

TEST(Ils, AZeroShiftTraversalNoLongerCrowdsOutTheBestPathOfThePaperExample) {
  // With Shift counted as at least the duration, T13 competes at 3^2 / 12
  // and the default ILS finds the best path T12, T23 (reward 6), every seed.
  const Problem p = read_problem(testing::source_path("problems/examples/paper-figure3.json").string());
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SolveOptions o;
    o.seed = seed;
    const Result r = make_gap_solver("ils")->solve(p, o);
    expect_valid(p, r);
    ASSERT_EQ(r.schedule.routes[0].visits.size(), 2u);
    EXPECT_EQ(p.visit(r.schedule.routes[0].visits[0].visit).name, "T12");
    EXPECT_EQ(p.visit(r.schedule.routes[0].visits[1].visit).name, "T23");
    EXPECT_DOUBLE_EQ(r.objective[2], 6.0);
  }
}

TEST(Ils, TheDefaultShakeKeepsImprovingWhereThePapersCycles) {
  // On rc101 (one tour of ~12 visits, n / 3 = 33) the paper's R soon exceeds
  // the tour, its shakes empty it and the same greedy tour comes back: it
  // stops at 213. The defaults
  // (random start, R below the tour size, restarts from the best) go on
  // find the optimum, 219, for every seed.
  EXSCHED_REQUIRE_DATA(data);
  const Problem p = read_problem((data / "optw" / "solomon" / "rc101.txt").string());
  SolveOptions paper = paper_ils();
  const Result a = make_gap_solver("ils")->solve(p, paper);
  expect_valid(p, a);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SolveOptions o;
    o.seed = seed;
    const Result b = make_gap_solver("ils")->solve(p, o);
    expect_valid(p, b);
    EXPECT_GT(b.objective[0], a.objective[0]) << "seed " << seed;
    EXPECT_GT(b.stats.at("restarts"), 0.0);
  }
}

TEST_P(OrienteeringBackend, RespectsTheTimeLimit) {
  OptwRandomParams big;
  big.visits = 3000;
  big.budget = 3000;
  big.window_width = 3000;
  const Problem p = generate_optw_random(big);
  SolveOptions o;
  o.time_limit_s = 0.05;
  const Result r = make()->solve(p, o);
  EXPECT_EQ(r.status, Status::time_limit);
  EXPECT_LT(r.wall_time_s, 0.05 + 0.25);  // one insertion step may overrun; the machine may be busy
  expect_valid(p, r);
}

TEST_P(OrienteeringBackend, IterationLimitIsNodeLimit) {
  const Problem p = testing::random_gap(3);
  SolveOptions o = quick();
  o.node_limit = 2;
  const Result r = make()->solve(p, o);
  EXPECT_EQ(r.status, Status::node_limit);
  EXPECT_EQ(r.stats.at("iterations"), 2.0);
  expect_valid(p, r);
}

TEST_P(OrienteeringBackend, ReportsWhatItCannotDo) {
  Problem with_request = testing::random_gap(1);
  with_request.visits[0].required = true;
  EXPECT_FALSE(make()->supports(with_request).ok);
  EXPECT_EQ(make()->solve(with_request, quick()).status, Status::unsupported);

  Problem travel_first = testing::random_gap(1);
  travel_first.objectives.insert(travel_first.objectives.begin(), {ObjectiveKind::travel_time, "travel"});
  EXPECT_EQ(make()->solve(travel_first, quick()).status, Status::unsupported);

  Problem too_short = testing::random_gap(1);
  too_short.robots[0].t_end = too_short.robots[0].t_begin;  // cannot even go from start to end
  ASSERT_GT(too_short.t(too_short.robots[0].start, too_short.robots[0].end), 0.0);
  const Result r = make()->solve(too_short, quick());
  EXPECT_EQ(r.status, Status::infeasible);
  EXPECT_FALSE(has_schedule(r));

  SolveOptions bad = quick();
  bad.params["no_such_option"] = "1";
  const Result e = make()->solve(testing::random_gap(1), bad);
  EXPECT_EQ(e.status, Status::error);
  EXPECT_NE(e.message.find("no_such_option"), std::string::npos);
}

TEST_P(OrienteeringBackend, StartsFromAValidIncumbentAndIgnoresABadOne) {
  testing::GapShape shape;
  shape.visits = 50;
  shape.budget = 250;
  const Problem p = testing::random_gap(8, shape);
  SolveOptions strong;
  strong.params["max-no-improve"] = "2000";
  const Result good = make_gap_solver("sails")->solve(p, strong);
  SolveOptions o = quick();
  o.incumbent = good.schedule;
  const Result r = make()->solve(p, o);
  expect_valid(p, r);
  EXPECT_GE(r.objective[0], good.objective[0] - 1e-9);
  EXPECT_NEAR(r.trajectory.front().second, good.objective[0], 1e-9);

  Schedule broken = good.schedule;
  ASSERT_FALSE(broken.routes[0].visits.empty());
  broken.routes[0].visits.push_back(broken.routes[0].visits.front());  // a repeat
  o.incumbent = broken;
  o.log_level = LogLevel::quiet;
  expect_valid(p, make()->solve(p, o));
}

TEST_P(OrienteeringBackend, ValidAndDeterministicInThePipelineOnOfficeIntervals) {
  auto solver = make_solver(GetParam());
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    OfficeParams op;
    op.seed = seed;
    const Problem p = generate_office(op);
    SolveOptions o = quick(seed);
    const Result a = solver->solve(p, o);
    ASSERT_EQ(a.status, Status::feasible) << a.message;
    expect_valid(p, a);
    EXPECT_EQ(solver->solve(p, o).schedule, a.schedule);
  }
}

INSTANTIATE_TEST_SUITE_P(Orienteering, OrienteeringBackend, ::testing::Values("ils", "sails"));

}  // namespace
}  // namespace exsched
