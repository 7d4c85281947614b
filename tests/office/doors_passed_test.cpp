// Observations made while travelling and exploring: the doors passed by a schedule.
#include "exsched/problem/office/doors_passed.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "exsched/problem/check.hpp"
#include "exsched/problem/office/interval_problem.hpp"
#include "building_lookup.hpp"
#include "office_test_util.hpp"

namespace exsched::office {
namespace {

using testing::B;
using testing::door_named;
using testing::hallway_named;

std::string two(int k) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%02d", k);
  return buf;
}

TEST(DoorsPassed, HandTracedSchedule) {
  // Floor 8 (docs/office.md): doors 01-11 on SW-S (3.75 m apart, numbered from
  // SW), 12-22 on S-SE (from S), 64-65 on the spine S-E1 at 4 and 8 m from S.
  // Home is the E1 lobby, 12 m north of S. Speed 45 m/min.
  const ConstantModel half(203);
  IntervalSpec spec;
  spec.requests = {Request{door_named("D8-05"), 0.0, 30.0}};
  spec.request_model = &half;
  const Problem p = make_interval_problem(B(), spec);
  const VisitId deliver = visit_id(0);
  const VisitId explore = exploration_visit(1, hallway_named("8:S-SE"), false);
  ASSERT_EQ(p.visit(explore).name, "T8:S>SE");
  // Home -> D8-05 (arrive at 38.25 m / 45, wait), deliver at 2; -> J8-S;
  // traverse S>SE from 5 to 6; -> home (57 m).
  const Schedule s{{Route{{{deliver, 2.0}, {explore, 5.0}}}}};
  ASSERT_TRUE(check(p, s).valid()) << check(p, s).violations.front().message;

  std::vector<DoorPass> want;
  auto add = [&](const std::string& d, Time t, PassKind k, std::optional<VisitId> v) {
    want.push_back({door_named(d), t, k, v});
  };
  add("D8-65", 4.0 / 45, PassKind::travel, deliver);
  add("D8-64", 8.0 / 45, PassKind::travel, deliver);
  for (int k = 11; k >= 6; --k) add("D8-" + two(k), (12.0 + 3.75 * (12 - k)) / 45, PassKind::travel, deliver);
  add("D8-05", 2.0, PassKind::deliver, deliver);
  for (int k = 6; k <= 11; ++k) add("D8-" + two(k), 2.0 + 3.75 * (k - 5) / 45, PassKind::travel, explore);
  for (int k = 12; k <= 22; ++k) add("D8-" + two(k), 5.0 + 3.75 * (k - 11) / 45, PassKind::explore, explore);
  for (int k = 22; k >= 12; --k)
    add("D8-" + two(k), 6.0 + 3.75 * (23 - k) / 45, PassKind::travel, std::nullopt);
  add("D8-64", 6.0 + 49.0 / 45, PassKind::travel, std::nullopt);
  add("D8-65", 6.0 + 53.0 / 45, PassKind::travel, std::nullopt);

  const std::vector<DoorPass> got = doors_passed(B(), p, s);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(B().door(got[i].door).name, B().door(want[i].door).name) << i;
    EXPECT_NEAR(got[i].time, want[i].time, 1e-9) << i;
    EXPECT_EQ(got[i].kind, want[i].kind) << i;
    EXPECT_EQ(got[i].visit, want[i].visit) << i;
  }
}

TEST(DoorsPassed, TimesAreOrderedAndInsideTheInterval) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Truth truth = Truth::draw(203, seed);
    std::mt19937_64 rng(seed);
    IntervalSpec spec;
    spec.t0 = 60.0;  // passes are in problem time
    spec.requests = draw_feasible_requests(B(), rng, {}, B().home(), B().home());
    spec.request_model = &truth;
    const Problem p = make_interval_problem(B(), spec);
    const auto s = ::exsched::testing::earliest_required_schedule(p);
    ASSERT_TRUE(s);
    const auto passes = doors_passed(B(), p, *s);
    int deliveries = 0;
    for (std::size_t i = 0; i < passes.size(); ++i) {
      EXPECT_GE(passes[i].time, 60.0);
      EXPECT_LE(passes[i].time, 90.0 + 1e-9);
      if (i > 0) {
        EXPECT_GE(passes[i].time, passes[i - 1].time - 1e-12);
      }
      if (passes[i].kind == PassKind::deliver) {
        const ScheduledVisit& sv = s->routes[0].visits[static_cast<std::size_t>(deliveries++)];
        EXPECT_EQ(passes[i].visit, sv.visit);
        EXPECT_EQ(passes[i].time, sv.start);
        EXPECT_EQ(B().door(passes[i].door).site, p.visit(sv.visit).from);
      }
    }
    EXPECT_EQ(deliveries, 4);
  }
}

TEST(DoorsPassed, RejectsForeignProblemsAndNonHallwayTraversals) {
  const ConstantModel half(203);
  IntervalSpec spec;
  spec.requests = {};
  spec.request_model = &half;
  Problem p = make_interval_problem(B(), spec);
  Visit& v = p.visits[0];  // T7:SW>S
  v.to = B().lobby(9, 2);  // not a hallway end
  const Schedule s{{Route{{{visit_id(0), 3.0}}}}};
  EXPECT_THROW(doors_passed(B(), p, s), InputError);
  Problem small = p;
  small.sites.resize(5);
  EXPECT_THROW(doors_passed(B(), small, Schedule{{Route{}}}), InputError);
  // An empty route observes nothing (home is a lobby and the robot stays).
  EXPECT_TRUE(doors_passed(B(), p, Schedule{{Route{}}}).empty());
}

}  // namespace
}  // namespace exsched::office
