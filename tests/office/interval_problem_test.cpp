// One interval of the office world as a Problem: sizes, layout, rewards.
#include "exsched/problem/office/interval_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "exsched/problem/check.hpp"
#include "office_test_util.hpp"
#include "building_lookup.hpp"

namespace exsched::office {
namespace {

using testing::B;

IntervalSpec spec_with(const DoorOpenModel& model, std::uint64_t seed, Time t0 = 0.0) {
  std::mt19937_64 rng(seed);
  IntervalSpec s;
  s.t0 = t0;
  s.requests = draw_feasible_requests(B(), rng, RequestDrawParams{}, B().home(), B().home());
  s.request_model = &model;
  return s;
}

TEST(IntervalProblem, SizesAndLayout) {
  const Truth truth = Truth::draw(203, 1);
  const Problem p = make_interval_problem(B(), spec_with(truth, 1));
  ASSERT_NO_THROW(validate(p));
  // The paper-scale gap: 30 hallways x 2 directions = 60 exploration tasks
  // (30 mutex pairs) besides the 4 requests, over 230 sites.
  EXPECT_EQ(p.visits.size(), 4u + 60u);
  EXPECT_EQ(p.sites.size(), 230u);
  ::testing::Test::RecordProperty("exploration_tasks", 60);
  EXPECT_EQ(p.objectives, Problem::paper_objectives());
  EXPECT_EQ(p.travel.get(), B().travel().get());  // shared, never copied
  EXPECT_EQ(p.robots.at(0).start, B().home());
  EXPECT_EQ(p.robots.at(0).end, B().home());
  std::set<int> groups;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    if (i < 4) {
      EXPECT_TRUE(v.required);
      EXPECT_EQ(v.from, v.to);
      EXPECT_EQ(v.duration, 0.0);
      EXPECT_EQ(v.mutex, -1);
      EXPECT_TRUE(B().door_at(v.from).has_value());
      continue;
    }
    const auto h = hallway_id((i - 4) / 2);
    const bool reverse = (i - 4) % 2 == 1;
    EXPECT_EQ(exploration_visit(4, h, reverse), visit_id(i));
    EXPECT_FALSE(v.required);
    EXPECT_EQ(v.mutex, static_cast<int>(idx(h)));
    groups.insert(v.mutex);
    EXPECT_EQ(v.from, reverse ? B().hallway(h).b : B().hallway(h).a);
    EXPECT_EQ(v.to, reverse ? B().hallway(h).a : B().hallway(h).b);
    EXPECT_DOUBLE_EQ(v.duration, B().traversal_time(h));
    EXPECT_EQ(v.window_open, 0.0);
    EXPECT_EQ(v.window_close, 30.0);
  }
  EXPECT_EQ(groups.size(), 30u);
  EXPECT_EQ(p.visits[4].name, "T7:SW>S");
  EXPECT_EQ(p.visits[5].name, "T7:S>SW");
}

TEST(IntervalProblem, RequestRewardsSampleTheModelEveryMinute) {
  const Truth truth = Truth::draw(203, 2);
  const IntervalSpec s = spec_with(truth, 2, 100.0);
  const Problem p = make_interval_problem(B(), s);
  ASSERT_NO_THROW(validate(p));
  for (std::size_t i = 0; i < 4; ++i) {
    const Visit& v = p.visits[i];
    const Request& r = s.requests[i];
    EXPECT_EQ(v.window_open, 100.0 + r.open);
    EXPECT_EQ(v.window_close, 100.0 + r.close);
    for (int m = 0; m <= 30; ++m) EXPECT_DOUBLE_EQ(v.reward.at(100.0 + m), truth.p_open(r.door, m));
    // Linear between whole minutes.
    const double mid = 0.5 * (truth.p_open(r.door, 7) + truth.p_open(r.door, 8));
    EXPECT_NEAR(v.reward.at(107.5), mid, 1e-12);
  }
  // No learning: every request worth 0.5 at every time.
  const ConstantModel half(203);
  const Problem q = make_interval_problem(B(), spec_with(half, 2));
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(q.visits[i].reward.is_constant());
  EXPECT_EQ(q.visits[0].reward.at(3.0), 0.5);
}

TEST(IntervalProblem, ExplorationRewards) {
  const ConstantModel half(203);
  IntervalSpec s = spec_with(half, 3);
  s.exploration = ExplorationReward::uniform;
  const Problem uni = make_interval_problem(B(), s);
  for (std::size_t i = 4; i < uni.visits.size(); ++i) EXPECT_EQ(uni.visits[i].reward, Reward::constant(1.0));

  // Informed, no observations yet: each door worth 1 (Eq. 5 with no samples).
  s.exploration = ExplorationReward::informed;
  const Problem none = make_interval_problem(B(), s);
  double total = 0;
  for (std::size_t i = 4; i < none.visits.size(); ++i) total += none.visits[i].reward.at(0.0);
  EXPECT_DOUBLE_EQ(total, 2.0 * 203.0);

  // One observation of the first door of hallway 0 at minute 4: that door's
  // term drops to 1 / (1 + k)^2 near minute 4.
  Learner l(203);
  const Hallway& h0 = B().hallway(hallway_id(0));
  l.observe(h0.doors[0], 4.0, true);
  s.learner = &l;
  const Problem inf = make_interval_problem(B(), s);
  const double others = static_cast<double>(h0.doors.size() - 1);
  for (int m = 0; m <= 30; ++m) {
    const double k = std::abs(m - 4.0) <= 10 ? std::exp(-(m - 4.0) * (m - 4.0) / 50.0) : 0.0;
    const double expect = others + 1.0 / ((1.0 + k) * (1.0 + k));
    EXPECT_DOUBLE_EQ(inf.visits[4].reward.at(m), expect) << m;
    EXPECT_DOUBLE_EQ(inf.visits[5].reward.at(m), expect) << m;
    EXPECT_DOUBLE_EQ(hallway_informed_reward(B(), &l, hallway_id(0), m), expect);
  }
  EXPECT_EQ(inf.visits[6].reward, Reward::constant(11.0));  // hallway 1: untouched, 11 doors
}

TEST(IntervalProblem, RequestsOnlyAndCustomEnds) {
  const ConstantModel half(203);
  IntervalSpec s = spec_with(half, 4);
  s.exploration_tasks = false;
  s.start = B().lobby(7, 1);
  s.end = B().lobby(7, 1);
  const Problem p = make_interval_problem(B(), s);
  EXPECT_EQ(p.visits.size(), 4u);
  EXPECT_EQ(p.robots[0].start, B().lobby(7, 1));
  EXPECT_NO_THROW(validate(p));
}

TEST(IntervalProblem, EarliestRequestScheduleIsValid) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Truth truth = Truth::draw(203, seed);
    const Problem p = make_interval_problem(B(), spec_with(truth, seed));
    const auto sched = ::exsched::testing::earliest_required_schedule(p);
    ASSERT_TRUE(sched.has_value()) << "seed " << seed;
    const CheckReport rep = check(p, *sched);
    EXPECT_TRUE(rep.valid()) << rep.violations.front().message;
  }
}

TEST(IntervalProblem, InconsistentSpecsRejected) {
  const ConstantModel half(203);
  IntervalSpec s = spec_with(half, 5);
  s.request_model = nullptr;
  EXPECT_THROW(make_interval_problem(B(), s), InputError);
  s = spec_with(half, 5);
  s.requests[1].close = 31.0;
  try {
    make_interval_problem(B(), s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("requests[1].window"), std::string::npos) << e.what();
  }
  const ConstantModel small(10);
  s = spec_with(small, 5);
  EXPECT_THROW(make_interval_problem(B(), s), InputError);
}

}  // namespace
}  // namespace exsched::office
