// Executing a schedule in the simulated world: the observations it makes
// (travelling, exploring, delivering), and what the learner and the next
// interval's informed rewards (Eq. 4, Eq. 5) make of them, against values
// computed by hand from the building's geometry (docs/office.md).
#include "exsched/sim/execute.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "exsched/problem/check.hpp"
#include "exsched/problem/office/interval_problem.hpp"
#include "building_lookup.hpp"

namespace exsched::sim {
namespace {

using testing::B;
using testing::door_named;
using testing::hallway_named;

using office::DoorId;
using office::DoorTruth;

// Eq. 3 with sigma huge is exactly 1 (exp(-tiny) rounds to 1.0): always open.
// With mu a million minutes away it is exactly 0: always closed. So every
// observation below is certain and the expected values are exact.
constexpr DoorTruth kOpen{1.0, 15.0, 1e30};
constexpr DoorTruth kClosed{1.0, 1e6, 2.0};

double k(double ts, double t) {
  return std::abs(ts - t) <= 10.0 ? std::exp(-(ts - t) * (ts - t) / 50.0) : 0.0;
}

constexpr double kSpeed = 45.0;  // m/min (docs/office.md)

TEST(Execute, TravelOnlyObservesTheDoorsOnBothPathsAtTheirTimes) {
  // One request at D8-05 (floor 8, hallway SW-S, 18.75 m from SW, i.e.
  // 26.25 m from S), delivered at 2. From home (the E1 lobby, 12 m north of
  // S) the robot passes D8-65 and D8-64 on the spine (4 m and 8 m from E1),
  // then D8-11 .. D8-06 (3.75 m apart from S), arrives at 38.25 m, waits;
  // at 2 it goes back the same way.
  const office::Truth truth(std::vector<DoorTruth>(B().doors().size(), kOpen));
  const office::ConstantModel half(B().doors().size());
  office::IntervalSpec spec;
  spec.requests = {office::Request{door_named("D8-05"), 0.0, 30.0}};
  spec.request_model = &half;
  spec.exploration_tasks = false;
  const Problem p = office::make_interval_problem(B(), spec);
  const Schedule s{{Route{{{visit_id(0), 2.0}}}}};
  ASSERT_TRUE(check(p, s).valid());

  office::Learner learner(B().doors().size());
  std::mt19937_64 rng(7);
  const std::vector<double> u{0.25};
  const Execution ex = execute_interval(B(), p, s, 0.0, truth, u, rng, learner);

  std::vector<std::pair<std::string, std::vector<double>>> want = {
      {"D8-65", {4.0 / kSpeed, 2.0 + (26.25 + 8.0) / kSpeed}},
      {"D8-64", {8.0 / kSpeed, 2.0 + (26.25 + 4.0) / kSpeed}},
  };
  for (int d = 11; d >= 6; --d) {
    const double from_s = 3.75 * (12 - d);
    want.push_back({"D8-" + std::string(d < 10 ? "0" : "") + std::to_string(d),
                    {(12.0 + from_s) / kSpeed, 2.0 + (26.25 - from_s) / kSpeed}});
  }
  std::size_t travel = 0;
  for (const auto& [name, times] : want) {
    const auto& obs = learner.observations(door_named(name));
    ASSERT_EQ(obs.size(), times.size()) << name;
    for (std::size_t i = 0; i < times.size(); ++i) {
      EXPECT_NEAR(obs[i].t, times[i], 1e-9) << name << " pass " << i;
      EXPECT_TRUE(obs[i].open) << name;
    }
    travel += times.size();
  }
  EXPECT_EQ(ex.travel, static_cast<int>(travel));
  EXPECT_EQ(ex.explore, 0);
  EXPECT_EQ(ex.deliver, 1);
  EXPECT_EQ(ex.tasks, 0);
  // The delivery door, seen once, at the delivery; open (u = 0.25 < 1): delivered.
  const auto& at_door = learner.observations(door_named("D8-05"));
  ASSERT_EQ(at_door.size(), 1U);
  EXPECT_DOUBLE_EQ(at_door[0].t, 2.0);
  EXPECT_TRUE(at_door[0].open);
  EXPECT_EQ(ex.deliveries, 1);
  EXPECT_EQ(ex.delivered, 1);
  EXPECT_DOUBLE_EQ(ex.expected_delivered, 1.0);
  // Nothing else was seen.
  EXPECT_EQ(learner.total_observations(), travel + 1);
}

TEST(Execute, LearnerAndNextIntervalRewardsMatchEq4AndEq5ByHand) {
  // Deliver at D8-05 at 2 (its door always closed: the delivery fails and the
  // robot sees it closed), then explore 8:S>SE from 5 to 6 (doors D8-12 ..
  // D8-22 always open, 3.75 m apart from S), then home via S: the hallway's
  // doors are passed a second time travelling, SE to S, from 6.
  std::vector<DoorTruth> params(B().doors().size(), kOpen);
  params[office::idx(door_named("D8-05"))] = kClosed;
  const office::Truth truth(params);
  const office::ConstantModel half(B().doors().size());
  office::IntervalSpec spec;
  spec.requests = {office::Request{door_named("D8-05"), 0.0, 30.0}};
  spec.request_model = &half;
  const Problem p = office::make_interval_problem(B(), spec);
  const office::HallwayId h = hallway_named("8:S-SE");
  const VisitId explore = office::exploration_visit(1, h, false);
  ASSERT_EQ(p.visit(explore).name, "T8:S>SE");
  const Schedule s{{Route{{{visit_id(0), 2.0}, {explore, 5.0}}}}};
  ASSERT_TRUE(check(p, s).valid());

  office::Learner learner(B().doors().size());
  std::mt19937_64 rng(11);
  const std::vector<double> u{0.0};  // any door with p > 0 would be open; this one has p = 0
  const Execution ex = execute_interval(B(), p, s, 0.0, truth, u, rng, learner);
  EXPECT_EQ(ex.delivered, 0);
  EXPECT_EQ(ex.deliveries, 1);
  EXPECT_EQ(ex.tasks, 1);
  EXPECT_EQ(ex.explore, 11);

  // Eq. 4 for the delivery door: one closed sample at 2.
  const DoorId d05 = door_named("D8-05");
  for (int m : {0, 2, 7, 12, 13}) {
    const double want = 0.5 / (1.0 + k(2.0, m));
    EXPECT_NEAR(learner.p_open(d05, m), want, 1e-12) << "minute " << m;
  }
  EXPECT_NEAR(learner.p_open(d05, 2.5), 0.5 / (1.0 + k(2.0, 2.5)), 1e-12);

  // Each door of the hallway: open at 5 + x/45 (exploring) and at 6 + (45 - x)/45 (travelling back).
  std::vector<double> t1, t2;
  for (int i = 1; i <= 11; ++i) {
    t1.push_back(5.0 + 3.75 * i / kSpeed);
    t2.push_back(6.0 + (45.0 - 3.75 * i) / kSpeed);
  }
  for (int i = 1; i <= 11; ++i) {
    const DoorId d = door_named("D8-" + std::to_string(11 + i));
    ASSERT_EQ(learner.observation_count(d), 2U);
    for (int m : {0, 3, 6, 14, 16, 17, 30}) {
      const double sum = k(t1[i - 1], m) + k(t2[i - 1], m);
      EXPECT_NEAR(learner.p_open(d, m), (0.5 + sum) / (1.0 + sum), 1e-12) << "door " << i << " minute " << m;
      EXPECT_NEAR(learner.explore_reward(d, m), 1.0 / ((1.0 + sum) * (1.0 + sum)), 1e-12);
    }
  }

  // The next interval's problem, informed by this learner: Eq. 5 summed over
  // the hallway's doors at each whole start minute, in both directions; an
  // unvisited hallway (floor 7, 11 doors) is worth 11.
  office::IntervalSpec next;
  next.requests = {office::Request{door_named("D7-01"), 0.0, 30.0}};
  next.request_model = &learner;
  next.learner = &learner;
  const Problem q = office::make_interval_problem(B(), next);
  for (int m : {0, 4, 6, 9, 16, 25}) {
    double want = 0.0;
    for (int i = 0; i < 11; ++i) {
      const double sum = k(t1[static_cast<std::size_t>(i)], m) + k(t2[static_cast<std::size_t>(i)], m);
      want += 1.0 / ((1.0 + sum) * (1.0 + sum));
    }
    EXPECT_NEAR(q.visit(office::exploration_visit(1, h, false)).reward.at(m), want, 1e-9) << "minute " << m;
    EXPECT_NEAR(q.visit(office::exploration_visit(1, h, true)).reward.at(m), want, 1e-9) << "minute " << m;
  }
  const office::HallwayId untouched = hallway_named("7:SW-S");
  EXPECT_NEAR(q.visit(office::exploration_visit(1, untouched, false)).reward.at(10.0), 11.0, 1e-12);
  // Eq. 4 enters the next interval as the request reward: D7-01 was never seen, 0.5.
  EXPECT_NEAR(q.visit(visit_id(0)).reward.at(10.0), 0.5, 1e-12);
}

TEST(Execute, MissingDeliveryDrawIsAnInputError) {
  const office::Truth truth(std::vector<DoorTruth>(B().doors().size(), kOpen));
  const office::ConstantModel half(B().doors().size());
  office::IntervalSpec spec;
  spec.requests = {office::Request{door_named("D8-05"), 0.0, 30.0}};
  spec.request_model = &half;
  spec.exploration_tasks = false;
  const Problem p = office::make_interval_problem(B(), spec);
  const Schedule s{{Route{{{visit_id(0), 2.0}}}}};
  office::Learner learner(B().doors().size());
  std::mt19937_64 rng(1);
  EXPECT_THROW(execute_interval(B(), p, s, 0.0, truth, {}, rng, learner), InputError);
}

}  // namespace
}  // namespace exsched::sim
