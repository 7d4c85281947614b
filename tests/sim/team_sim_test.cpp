// The Section 6 experiment with a team (`simulate --robots M`): every robot's
// observations reach the one learned model, the requests are served once
// each, and the team size is checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "exsched/problem/check.hpp"
#include "exsched/problem/office/interval_problem.hpp"
#include "exsched/sim/execute.hpp"
#include "exsched/sim/simulate.hpp"
#include "building_lookup.hpp"

namespace exsched::sim {
namespace {

using testing::B;
using testing::door_named;

TEST(TeamSimulation, EveryRobotsPassesReachTheLearner) {
  // Two robots, one delivery each, on different floors (D8-05 and D7-01):
  // the learner sees both delivery doors and the doors on both robots' ways,
  // and the counts of the execution add up to what it stored.
  const office::Truth truth(std::vector<office::DoorTruth>(B().doors().size(), office::DoorTruth{1.0, 15.0, 1e30}));
  const office::ConstantModel half(B().doors().size());
  office::IntervalSpec spec;
  spec.requests = {office::Request{door_named("D8-05"), 0.0, 30.0}, office::Request{door_named("D7-01"), 0.0, 30.0}};
  spec.request_model = &half;
  spec.exploration_tasks = false;
  const Problem p = with_robots(office::make_interval_problem(B(), spec), 2);
  const Schedule s{{Route{{{visit_id(0), 2.0}}}, Route{{{visit_id(1), 3.0}}}}};
  ASSERT_TRUE(check(p, s).valid());

  office::Learner learner(B().doors().size());
  std::mt19937_64 rng(3);
  const std::vector<double> u{0.1, 0.1};
  const Execution ex = execute_interval(B(), p, s, 0.0, truth, u, rng, learner);
  EXPECT_EQ(ex.deliveries, 2);
  EXPECT_EQ(ex.delivered, 2);
  EXPECT_EQ(ex.deliver, 2);
  EXPECT_GT(ex.travel, 0);
  EXPECT_EQ(learner.total_observations(), static_cast<std::size_t>(ex.travel + ex.explore + ex.deliver));
  ASSERT_EQ(learner.observations(door_named("D8-05")).size(), 1U);
  EXPECT_DOUBLE_EQ(learner.observations(door_named("D8-05"))[0].t, 2.0);
  ASSERT_EQ(learner.observations(door_named("D7-01")).size(), 1U);
  EXPECT_DOUBLE_EQ(learner.observations(door_named("D7-01"))[0].t, 3.0);

  // Each robot's way is its own (from home at 0): the team stores exactly
  // what the two robots store executing their routes alone, at the same times.
  std::vector<std::vector<double>> want(B().doors().size());
  int travel = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    office::IntervalSpec one = spec;
    one.requests = {spec.requests[k]};
    const Problem q = office::make_interval_problem(B(), one);
    const Schedule sq{{Route{{{visit_id(0), s.routes[k].visits[0].start}}}}};
    ASSERT_TRUE(check(q, sq).valid());
    office::Learner l(B().doors().size());
    std::mt19937_64 r(3);
    const std::vector<double> uk{u[k]};
    travel += execute_interval(B(), q, sq, 0.0, truth, uk, r, l).travel;
    for (std::size_t d = 0; d < want.size(); ++d)
      for (const office::Observation& o : l.observations(office::door_id(d))) want[d].push_back(o.t);
  }
  EXPECT_EQ(ex.travel, travel);
  for (std::size_t d = 0; d < want.size(); ++d) {
    std::vector<double> got;
    for (const office::Observation& o : learner.observations(office::door_id(d))) got.push_back(o.t);
    std::sort(got.begin(), got.end());
    std::sort(want[d].begin(), want[d].end());
    ASSERT_EQ(got.size(), want[d].size()) << B().doors()[d].name;
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[d][i], 1e-12) << B().doors()[d].name;
  }
}

SimulationConfig team(const std::string& algorithms, int robots) {
  SimulationConfig c;
  c.algorithms = resolve_algorithms(algorithms);
  c.trials = 2;
  c.intervals = 10;
  c.seed = 77;
  c.threads = 2;
  c.test_every = 5;
  c.test_requests = 100;
  c.robots = robots;
  return c;
}

TEST(TeamSimulation, TwoRobotsServeEveryRequestAndExploreMore) {
  const std::vector<IntervalRecord> one = simulate(team("informed", 1));
  const std::vector<IntervalRecord> two = simulate(team("informed", 2));
  ASSERT_EQ(one.size(), two.size());
  const SimulationSummary sum = summarise(two);
  EXPECT_EQ(sum.rejected, 0);
  EXPECT_EQ(sum.no_schedule, 0);
  int tasks1 = 0, tasks2 = 0;
  std::size_t passes = 0;
  for (std::size_t i = 0; i < two.size(); ++i) {
    const IntervalRecord& r = two[i];
    EXPECT_EQ(r.requests, 4) << "every request is served by one robot";
    if (r.interval == 1) passes = 0;
    passes += static_cast<std::size_t>(r.travel_passes + r.explore_passes + r.deliver_passes);
    EXPECT_EQ(r.total_observations, passes) << "every pass of every robot is stored, interval " << r.interval;
    tasks1 += one[i].tasks;
    tasks2 += r.tasks;
  }
  // The same requests (the streams do not depend on the team): a second robot
  // explores in time the first spends on deliveries.
  EXPECT_GT(tasks2, tasks1 + 20 * 5);
}

TEST(TeamSimulation, RejectsTeamSizesOutsideOneTo64) {
  SimulationConfig c = team("informed", 0);
  EXPECT_THROW(validate(c), InputError);
  c = team("informed", static_cast<int>(kMaxRobots) + 1);
  EXPECT_THROW(validate(c), InputError);
  c = team("informed", static_cast<int>(kMaxRobots));
  EXPECT_NO_THROW(validate(c));
}

// A backend that cannot plan an interval (here `nearest`, one robot only, on
// a two-robot interval without requests, which the pipeline hands to it
// whole) stops the run with the backend's reason, instead of recording a run
// of intervals in which every robot stays home.
TEST(TeamSimulation, ABackendThatCannotPlanTheIntervalStopsTheRun) {
  SimulationConfig c = team("nearest", 2);
  c.requests.count = 0;
  c.intervals = 2;
  ASSERT_NO_THROW(validate(c));
  try {
    (void)run_trial(c, 0, 0);
    FAIL() << "run_trial planned an interval its backend does not support";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--algorithms: nearest cannot plan this interval"), std::string::npos) << m;
    EXPECT_NE(m.find("nearest plans one robot; the problem has 2"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_THROW((void)simulate(c), InputError) << "simulate passes the error on from its worker threads";
  // One robot: the same backend plans the same intervals.
  c.robots = 1;
  const std::vector<IntervalRecord> one = run_trial(c, 0, 0);
  ASSERT_EQ(one.size(), 2u);
  for (const IntervalRecord& r : one) EXPECT_EQ(r.status, "feasible") << "interval " << r.interval;
}

}  // namespace
}  // namespace exsched::sim
