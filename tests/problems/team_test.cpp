// Teams of robots in the checker and the native JSON: a visit or a mutex
// group is exclusive across robots, each robot is held to its own start, end
// and interval, and a team round-trips through the JSON format.
#include <gtest/gtest.h>

#include <sstream>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "line_problem.hpp"

namespace exsched {
namespace {

// The line problem (line_problem.hpp) with two robots: r1 H -> H over
// [0, 100]; r2 B -> B over [0, 60] (its own start, end and interval).
Problem team() {
  return testing::line_problem("team", {Robot{"r1", SiteId{0}, SiteId{0}, 0, 100}, Robot{"r2", SiteId{2}, SiteId{2}, 0, 60}});
}

using testing::kHall;
using testing::kLate;
using testing::kLlah;
using testing::kReq;

Schedule two(std::initializer_list<ScheduledVisit> a, std::initializer_list<ScheduledVisit> b) {
  return Schedule{{Route{a}, Route{b}}};
}

void expect_only(const CheckReport& r, ViolationKind k, const std::string& mentions) {
  ASSERT_FALSE(r.valid());
  for (const auto& v : r.violations) {
    EXPECT_EQ(v.kind, k) << to_string(v.kind) << ": " << v.message;
    EXPECT_EQ(v.message.find('\n'), std::string::npos);
  }
  EXPECT_NE(r.violations.front().message.find(mentions), std::string::npos) << r.violations.front().message;
}

TEST(TeamCheck, AcceptsAValidTwoRobotScheduleAndRecomputesObjectives) {
  const Problem p = team();
  // r1: H->A (10), req 10..12, hall A->B 12..22, B->H (20): 42 <= 100.
  // r2: late at B at 0 (duration 0), stays at B: 0 <= 60.
  const CheckReport r = check(p, two({{kReq, 10}, {kHall, 12}}, {{kLate, 0}}));
  ASSERT_TRUE(r.valid()) << r.violations.front().message;
  ASSERT_EQ(r.objective.size(), 4u);
  EXPECT_NEAR(r.objective[0], 0.9, 1e-12);          // request reward at t=10
  EXPECT_NEAR(r.objective[1], 10.0, 1e-12);         // sum of request starts
  EXPECT_NEAR(r.objective[2], 3.0 + 5.0, 1e-12);    // both robots' exploration reward
  EXPECT_NEAR(r.objective[3], 10 + 0 + 20 + 0 + 0, 1e-12);  // both robots' travel
}

TEST(TeamCheck, TheRequiredVisitMayBeServedByEitherRobot) {
  const Problem p = team();
  // r2: B->A (10), req 10..12, A->B (10): 22 <= 60; r1 stays home.
  const CheckReport r = check(p, two({}, {{kReq, 10}}));
  ASSERT_TRUE(r.valid()) << r.violations.front().message;
  EXPECT_NEAR(r.objective[3], 20.0, 1e-12);
}

TEST(TeamCheck, RejectsAVisitUsedByTwoRobots) {
  // hall by r1 at 12..22 and by r2 (B->A 10, hall 10..20, stays at B 20 <= 60).
  expect_only(check(team(), two({{kReq, 10}, {kHall, 12}}, {{kHall, 10}})), ViolationKind::repeated_visit,
              "route 1");
}

TEST(TeamCheck, RejectsAMutexGroupUsedByTwoRobots) {
  // hall by r1; llah (same mutex group) by r2 at 0..10 at A, back A->B 10: 20 <= 60.
  expect_only(check(team(), two({{kReq, 10}, {kHall, 12}}, {{kLlah, 0}})), ViolationKind::mutex,
              "already used by visit 'hall'");
}

TEST(TeamCheck, EachRobotIsHeldToItsOwnInterval) {
  const Problem p = team();
  // r2: hall at 45..55 ends at B (its end): 55 <= 60.
  EXPECT_TRUE(check(p, two({{kReq, 10}}, {{kHall, 45}})).valid());
  // hall at 55..65: fine for r1's [0, 100], not for r2's [0, 60].
  expect_only(check(p, two({{kReq, 10}}, {{kHall, 55}})), ViolationKind::interval, "route 1");
  // Each robot leaves from its own start: late at B at 0 is fine for r2 (above), not for
  // r1 after req at A (free at 27, B is 10 away).
  expect_only(check(p, two({{kReq, 25}, {kLate, 0}}, {})), ViolationKind::travel, "route 0");
}

TEST(TeamCheck, RejectsARouteCountOtherThanTheTeamSize) {
  const Problem p = team();
  const CheckReport one = check(p, Schedule{{Route{{{kReq, 10}}}}});
  expect_only(one, ViolationKind::route_count, "1 routes for 2 robots");
  const CheckReport three = check(p, Schedule{{Route{{{kReq, 10}}}, Route{}, Route{}}});
  expect_only(three, ViolationKind::route_count, "3 routes for 2 robots");
}

TEST(TeamJson, SeveralRobotsWithTheirOwnStartEndAndIntervalRoundTrip) {
  const Problem p = team();
  const auto j = problem_to_json(p);
  ASSERT_EQ(j["robots"].size(), 2u);
  std::istringstream in(j.dump(1));
  const Problem q = read_json_problem(in, "team.json");
  ASSERT_EQ(q.robots.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(q.robots[r].name, p.robots[r].name);
    EXPECT_EQ(q.robots[r].start, p.robots[r].start);
    EXPECT_EQ(q.robots[r].end, p.robots[r].end);
    EXPECT_EQ(q.robots[r].t_begin, p.robots[r].t_begin);
    EXPECT_EQ(q.robots[r].t_end, p.robots[r].t_end);
  }
  EXPECT_EQ(problem_to_json(q), j);  // a second trip changes nothing
  // A team schedule round-trips too, and keeps its verdict.
  const Schedule s = two({{kReq, 10}, {kHall, 12}}, {{kLate, 0}});
  const Schedule t = schedule_from_json(q, nlohmann::json::parse(schedule_to_json(q, s).dump()), "s.json");
  ASSERT_EQ(t.routes.size(), 2u);
  EXPECT_EQ(t.routes[1].visits.size(), 1u);
  EXPECT_TRUE(check(q, t).valid());
}

TEST(TeamJson, WithRobotsCopiesTheOnlyRobot) {
  Problem p = team();
  p.robots.resize(1);
  const Problem q = with_robots(p, 3, "x");
  ASSERT_EQ(q.robots.size(), 3u);
  EXPECT_EQ(q.robots[2].name, "r13");
  EXPECT_EQ(q.robots[2].t_end, 100.0);
  EXPECT_EQ(problem_from_json(nlohmann::json::parse(problem_to_json(q).dump()), "q.json").robots.size(), 3u);
}

}  // namespace
}  // namespace exsched
