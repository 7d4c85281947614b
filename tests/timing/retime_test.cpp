// The pipeline's retime and request-timing options on office intervals whose
// rewards vary in time (a learner with observations): checker-valid, never
// worse on the objective they optimise; retime_route on its own.
#include "exsched/solvers/timing/retime.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

#include <random>

#include "exsched/problem/check.hpp"
#include "exsched/problem/office/interval_problem.hpp"
#include "exsched/problem/office/requests.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched {
namespace {

// Under AddressSanitizer Ipopt solves are many times slower (MUMPS's work
// arrays go through ASan's mmap allocator): the sanitizer build checks 2
// intervals per test, the Release build 8.
#if defined(EXSCHED_TEST_SANITIZED)
constexpr std::uint64_t kIntervals = 2;
#else
constexpr std::uint64_t kIntervals = 8;
#endif

// An office interval planned with a learner that has seen 400 random door
// observations drawn from a random truth: request rewards (Eq. 4) and
// exploration rewards (Eq. 5) both vary over the interval.
struct LearnedInterval {
  office::Learner learner;
  Problem problem;
};

std::unique_ptr<LearnedInterval> learned_interval(std::uint64_t seed) {
  const office::Building& b = office::default_building();
  const std::size_t doors = b.doors().size();
  std::mt19937_64 rng(seed);
  const office::Truth truth = office::Truth::draw(doors, rng);
  auto out = std::make_unique<LearnedInterval>(LearnedInterval{office::Learner(doors, 30), {}});
  std::uniform_int_distribution<std::size_t> door(0, doors - 1);
  std::uniform_real_distribution<double> minute(0.0, 30.0);
  for (int k = 0; k < 400; ++k) {
    const office::DoorId d = office::door_id(door(rng));
    const double t = minute(rng);
    out->learner.observe(d, t, truth.observe(d, t, rng));
  }
  office::IntervalSpec spec;
  spec.requests = office::draw_feasible_requests(b, rng, {}, b.home(), b.home());
  spec.request_model = &out->learner;
  spec.learner = &out->learner;
  out->problem = office::make_interval_problem(b, spec);
  return out;
}

Result solve(const Problem& p, Params params) {
  SolveOptions o;
  o.params = std::move(params);
  o.log_level = LogLevel::quiet;
  return make_solver("hill-climb")->solve(p, o);
}

TEST(Retime, GapToursRetimedByIpoptAreValidAndNeverWorse) {
  int replaced = 0;
  for (std::uint64_t seed = 1; seed <= kIntervals; ++seed) {
    const auto li = learned_interval(seed);
    const Problem& p = li->problem;
    const Result a = solve(p, {});
    const Result b = solve(p, {{"retime", "ipopt"}});
    ASSERT_TRUE(has_schedule(a) && has_schedule(b)) << b.message;
    const CheckReport ra = check(p, a.schedule), rb = check(p, b.schedule);
    ASSERT_TRUE(rb.valid()) << rb.violations.front().message;
    EXPECT_NEAR(rb.objective[0], ra.objective[0], 1e-12);  // the requests are not moved
    EXPECT_GE(rb.objective[2], ra.objective[2] - 1e-12);   // exploration reward
    for (std::size_t i = 0; i < rb.objective.size(); ++i) EXPECT_NEAR(rb.objective[i], b.objective[i], 1e-9);
    EXPECT_EQ(b.stats.at("retime_fell_back"), 0.0);
    replaced += static_cast<int>(b.stats.at("retime_replaced"));
    // Every tour keeps its visits and their order.
    ASSERT_EQ(a.schedule.routes[0].visits.size(), b.schedule.routes[0].visits.size());
    for (std::size_t i = 0; i < a.schedule.routes[0].visits.size(); ++i)
      EXPECT_EQ(a.schedule.routes[0].visits[i].visit, b.schedule.routes[0].visits[i].visit);
  }
  EXPECT_GT(replaced, 0);  // some tour somewhere gained: the test is not vacuous
}

// A team without requests (one gap, two robots): every robot's tour is
// retimed on its own, the visits and their order stay, the schedule stays
// valid and the exploration reward never falls.
TEST(Retime, EveryTourOfATeamIsRetimedOnItsOwn) {
  double replaced = 0;
  for (std::uint64_t seed = 1; seed <= kIntervals; ++seed) {
    const auto li = learned_interval(seed);
    const IntervalGaps between = interval_gaps(li->problem);
    ASSERT_EQ(between.status, Status::optimal) << between.message;
    std::size_t k = 0;
    for (std::size_t i = 0; i < between.problems.size(); ++i)
      if (between.problems[i].problem.visits.size() > between.problems[k].problem.visits.size()) k = i;
    const Problem team = with_robots(between.problems[k].problem, 2);
    SolveOptions o;
    o.node_limit = 300;  // the same tours with and without the post-pass
    o.log_level = LogLevel::quiet;
    const Result a = make_solver("sails")->solve(team, o);
    o.params = {{"retime", "ipopt"}};
    const Result b = make_solver("sails")->solve(team, o);
    ASSERT_TRUE(has_schedule(a) && has_schedule(b)) << b.message;
    const CheckReport ra = check(team, a.schedule), rb = check(team, b.schedule);
    ASSERT_TRUE(rb.valid()) << rb.violations.front().message;
    for (std::size_t i = 0; i < team.objectives.size(); ++i) {
      EXPECT_NEAR(rb.objective[i], b.objective[i], 1e-9);
      if (team.objectives[i].kind == ObjectiveKind::optional_reward) {
        EXPECT_GE(rb.objective[i], ra.objective[i] - 1e-9);
      }
    }
    ASSERT_EQ(b.schedule.routes.size(), 2u);
    for (std::size_t r = 0; r < 2; ++r) {
      ASSERT_EQ(a.schedule.routes[r].visits.size(), b.schedule.routes[r].visits.size());
      for (std::size_t i = 0; i < a.schedule.routes[r].visits.size(); ++i)
        EXPECT_EQ(a.schedule.routes[r].visits[i].visit, b.schedule.routes[r].visits[i].visit);
    }
    replaced += b.stats.at("retime_replaced");
  }
  EXPECT_GE(replaced, 1.0) << "Ipopt improved no tour of any team";
}

TEST(Retime, RequestTimingRaisesTheRequestRewardInsideTheRestrictedWindows) {
  int raised = 0;
  for (std::uint64_t seed = 1; seed <= kIntervals; ++seed) {
    const auto li = learned_interval(100 + seed);
    const Problem& p = li->problem;
    const Result a = solve(p, {});
    const Result b = solve(p, {{"request-timing", "ipopt"}});
    ASSERT_TRUE(has_schedule(b)) << b.message;
    const CheckReport ra = check(p, a.schedule), rb = check(p, b.schedule);
    ASSERT_TRUE(rb.valid()) << rb.violations.front().message;
    EXPECT_GE(rb.objective[0], ra.objective[0] - 1e-12);
    raised += rb.objective[0] > ra.objective[0] + 1e-9;
    EXPECT_EQ(b.stats.at("request_retime_fell_back"), 0.0);
  }
  EXPECT_GT(raised, 0);
}

TEST(Retime, RetimeRouteIsNotApplicableToNonRewardObjectivesAndKeepsTheRoute) {
  const auto li = learned_interval(7);
  Problem p = li->problem;
  const Result a = solve(p, {});
  p.objectives = {{ObjectiveKind::travel_time, "travel"}};
  const RetimeOutcome o = timing::retime_route(p, a.schedule.routes[0], {});
  EXPECT_FALSE(o.replaced);
  EXPECT_EQ(o.route, a.schedule.routes[0]);
  EXPECT_NE(o.message.find("not a reward"), std::string::npos);
}

TEST(Retime, AnExpiredDeadlineLeavesTheRouteAlone) {
  const auto li = learned_interval(9);
  const Result a = solve(li->problem, {});
  const Deadline expired(0.0);
  const RetimeOutcome o = timing::retime_route(li->problem, a.schedule.routes[0], {}, {}, &expired);
  EXPECT_FALSE(o.replaced);
  EXPECT_EQ(o.route, a.schedule.routes[0]);
}

TEST(Retime, BadValuesOfTheOptionsAreRejected) {
  const auto li = learned_interval(3);
  const Result r = solve(li->problem, {{"retime", "bogus"}});
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("retime"), std::string::npos) << r.message;
  const Result q = solve(li->problem, {{"request-timing", "latest"}});
  EXPECT_EQ(q.status, Status::error);
}

}  // namespace
}  // namespace exsched
