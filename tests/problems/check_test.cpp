// The checker: one hand-made invalid schedule per constraint kind, each
// rejected with exactly that kind, and the objective vector recomputed.
#include "exsched/problem/check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "line_problem.hpp"

namespace exsched {
namespace {

// The line problem (line_problem.hpp) with one robot H -> H over [0, 100].
Problem make() { return testing::line_problem("checker", {Robot{"r", SiteId{0}, SiteId{0}, 0, 100}}); }

Schedule sched(std::initializer_list<ScheduledVisit> v) { return Schedule{{Route{v}}}; }

using testing::kHall;
using testing::kLate;
using testing::kLlah;
using testing::kReq;

TEST(Check, AcceptsValidScheduleAndRecomputesObjectives) {
  const Problem p = make();
  // H->A (10), req at 10..12, hall A->B at 12..22, back B->H (20) at 42 <= 100.
  const CheckReport r = check(p, sched({{kReq, 10}, {kHall, 12}}));
  ASSERT_TRUE(r.valid()) << r.violations.front().message;
  ASSERT_EQ(r.objective.size(), 4u);
  EXPECT_NEAR(r.objective[0], 0.9, 1e-12);  // request reward at t=10
  EXPECT_NEAR(r.objective[1], 10.0, 1e-12); // sum of request starts
  EXPECT_NEAR(r.objective[2], 3.0, 1e-12);  // exploration reward
  EXPECT_NEAR(r.objective[3], 10.0 + 0.0 + 20.0, 1e-12);  // travel H->A, A->A, B->H
}

TEST(Check, WaitingIsAllowed) {
  const Problem p = make();
  EXPECT_TRUE(check(p, sched({{kReq, 25}, {kHall, 40}})).valid());
}

TEST(Check, ToleranceAbsorbsRounding) {
  const Problem p = make();
  EXPECT_TRUE(check(p, sched({{kReq, 10 - 1e-9}})).valid());
}

void expect_only(const CheckReport& r, ViolationKind k) {
  ASSERT_FALSE(r.valid());
  for (const auto& v : r.violations) {
    EXPECT_EQ(v.kind, k) << to_string(v.kind) << ": " << v.message;
    EXPECT_EQ(v.message.find('\n'), std::string::npos);
  }
}

TEST(Check, RejectsWrongRouteCount) {
  const Problem p = make();
  // No routes at all: the route count is wrong and the request is missing.
  const CheckReport none = check(p, Schedule{});
  ASSERT_EQ(none.violations.size(), 2u);
  EXPECT_EQ(none.violations[0].kind, ViolationKind::route_count);
  EXPECT_EQ(none.violations[1].kind, ViolationKind::missing_required);
  // Two routes for one robot: only the count is wrong.
  const CheckReport r = check(p, Schedule{{Route{{{kReq, 10}}}, Route{}}});
  expect_only(r, ViolationKind::route_count);
}

TEST(Check, RejectsUnknownVisit) {
  expect_only(check(make(), sched({{kReq, 10}, {VisitId{17}, 20}})), ViolationKind::unknown_visit);
}

TEST(Check, RejectsRepeatedVisit) {
  // hall twice (travel B->A 10 in between): repeated, and nothing else.
  expect_only(check(make(), sched({{kReq, 10}, {kHall, 12}, {kHall, 32}})), ViolationKind::repeated_visit);
}

TEST(Check, RejectsRepeatedVisitWithoutMutex) {
  const CheckReport r = check(make(), sched({{kReq, 10}, {kReq, 20}}));
  expect_only(r, ViolationKind::repeated_visit);
}

TEST(Check, RejectsNonFiniteTime) {
  expect_only(check(make(), sched({{kReq, 10}, {kHall, std::numeric_limits<double>::quiet_NaN()}})),
              ViolationKind::non_finite_time);
}

TEST(Check, RejectsStartOutsideWindow) {
  // late's window is [0, 15]; arriving at B by 22 is too late.
  expect_only(check(make(), sched({{kReq, 10}, {kHall, 12}, {kLate, 22}})), ViolationKind::window);
}

TEST(Check, RejectsTravelTooShort) {
  // hall starts at A at 11 but req ends at 12.
  expect_only(check(make(), sched({{kReq, 10}, {kHall, 11}})), ViolationKind::travel);
}

TEST(Check, RejectsEndAfterInterval) {
  // req at 30 ends 32 at A; hall until 42+... start hall at 85: ends 95 at B, back 20 -> 115 > 100.
  expect_only(check(make(), sched({{kReq, 30}, {kHall, 85}})), ViolationKind::interval);
}

TEST(Check, RejectsMissingRequired) {
  expect_only(check(make(), sched({{kHall, 10}})), ViolationKind::missing_required);
}

TEST(Check, RejectsMutexPair) {
  // hall A->B at 12..22, then llah B->A at 22..32: both of mutex group 0.
  expect_only(check(make(), sched({{kReq, 10}, {kHall, 12}, {kLlah, 22}})), ViolationKind::mutex);
}

TEST(Check, RejectsStartBeforeIntervalBegins) {
  Problem p = make();
  p.robots[0].t_begin = 5;
  // req window opens at 10 but travel from H takes 10 -> cannot start before 15.
  const CheckReport r = check(p, sched({{kReq, 12}}));
  expect_only(r, ViolationKind::travel);
}

}  // namespace
}  // namespace exsched
