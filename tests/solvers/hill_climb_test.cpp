// Algorithm 1: the paper's worked example (Section 5.2.3) and the extensions.
#include "exsched/solvers/hill_climb/hill_climb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/solvers/log.hpp"
#include "exsched/solvers/registry.hpp"
#include "solver_fixtures.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::map<std::string, TaskMarginal> by_name(const Problem& p, const HillClimbStep& s) {
  std::map<std::string, TaskMarginal> m;
  for (const auto& t : s.marginals) m[p.visit(t.task).name] = t;
  return m;
}

// The paper's numbers, step by step (Section 5.2.3).
void expect_figure3(const Problem& p) {
  std::vector<HillClimbStep> trace;
  const HillClimbOutcome out = hill_climb(p, {}, &trace);
  ASSERT_EQ(trace.size(), 3u);

  auto s1 = by_name(p, trace[0]);
  EXPECT_NEAR(s1["T12"].value, 0.4, 1e-12);
  EXPECT_NEAR(s1["T21"].value, 0.2, 1e-12);
  EXPECT_NEAR(s1["T13"].value, 0.25, 1e-12);
  EXPECT_NEAR(s1["T23"].value, 0.22, 0.005);  // 4 / 18
  EXPECT_EQ(s1["T31"].value, -kInf);
  EXPECT_EQ(s1["T31"].reason, Exclusion::no_time);  // 12 + 12 + 12 = 36 > 25
  EXPECT_EQ(s1["T32"].value, -kInf);
  EXPECT_EQ(s1["T32"].reason, Exclusion::no_time);
  ASSERT_TRUE(trace[0].chosen);
  EXPECT_EQ(p.visit(*trace[0].chosen).name, "T12");

  auto s2 = by_name(p, trace[1]);
  EXPECT_EQ(p.sites[idx(trace[1].at)].name, "L2");
  EXPECT_EQ(trace[1].time, 5.0);
  EXPECT_EQ(s2["T12"].reason, Exclusion::on_path);
  EXPECT_EQ(s2["T21"].reason, Exclusion::mutex);
  EXPECT_EQ(s2["T31"].reason, Exclusion::no_time);
  EXPECT_EQ(s2["T32"].reason, Exclusion::no_time);
  EXPECT_NEAR(s2["T13"].value, 0.18, 0.005);  // 3 / 17
  EXPECT_NEAR(s2["T23"].value, 0.31, 0.005);  // 4 / 13
  ASSERT_TRUE(trace[1].chosen);
  EXPECT_EQ(p.visit(*trace[1].chosen).name, "T23");

  // Then every task is -inf: no time for T13 and T31, mutex for T21 and T32.
  auto s3 = by_name(p, trace[2]);
  for (const auto& [name, m] : s3) EXPECT_EQ(m.value, -kInf) << name;
  EXPECT_EQ(s3["T13"].reason, Exclusion::no_time);
  EXPECT_EQ(s3["T31"].reason, Exclusion::no_time);
  EXPECT_EQ(s3["T21"].reason, Exclusion::mutex);
  EXPECT_EQ(s3["T32"].reason, Exclusion::mutex);
  EXPECT_FALSE(trace[2].chosen);

  // L1, T12, T23, L3 with reward 6, accepted by the checker.
  ASSERT_EQ(out.routes[0].visits.size(), 2u);
  EXPECT_EQ(p.visit(out.routes[0].visits[0].visit).name, "T12");
  EXPECT_EQ(out.routes[0].visits[0].start, 0.0);
  EXPECT_EQ(p.visit(out.routes[0].visits[1].visit).name, "T23");
  EXPECT_EQ(out.routes[0].visits[1].start, 5.0);
  EXPECT_EQ(out.reward, 6.0);
  const CheckReport rep = check(p, Schedule{{out.routes[0]}});
  ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
  EXPECT_EQ(rep.objective.back(), 6.0);  // exploration_reward
}

TEST(HillClimbFigure3, PaperMarginalsBuiltInCode) { expect_figure3(testing::figure3_problem()); }

TEST(HillClimbFigure3, PaperMarginalsFromTheShippedExample) {
  const auto file = testing::source_path("problems/examples/paper-figure3.json");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "skipped: " << file << " not written yet";
  const Problem p = read_problem(file.string());
  expect_figure3(p);
}

TEST(HillClimbFigure3, TheTraceOptionLogsEveryStep) {
  std::vector<std::string> lines;
  set_log_sink([&](LogLevel, const std::string& m) { lines.push_back(m); });
  auto solver = make_solver("hill-climb");
  SolveOptions o;
  o.log_level = LogLevel::info;
  o.params["trace"] = "true";
  const Result r = solver->solve(testing::figure3_problem(), o);
  set_log_sink(nullptr);
  ASSERT_EQ(r.status, Status::feasible);
  std::vector<std::string> steps;
  for (const auto& l : lines)
    if (l.find("hill-climb step") != std::string::npos) steps.push_back(l);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_NE(steps[0].find("T12 0.4,"), std::string::npos) << steps[0];
  EXPECT_NE(steps[0].find("T31 -inf (no time)"), std::string::npos) << steps[0];
  EXPECT_NE(steps[0].find("-> T12"), std::string::npos) << steps[0];
  EXPECT_NE(steps[1].find("T21 -inf (mutex)"), std::string::npos) << steps[1];
  EXPECT_NE(steps[1].find("T23 0.3077"), std::string::npos) << steps[1];
  EXPECT_NE(steps[2].find("-> end"), std::string::npos) << steps[2];
  EXPECT_EQ(r.objective.back(), 6.0);
}

TEST(HillClimb, TiesGoToTheLowestIndex) {
  Problem p = testing::figure3_problem();
  p.visits[0].reward = Reward::constant(5);   // T12: 5 / 5 = 1
  p.visits[2].reward = Reward::constant(12);  // T13: 12 / 12 = 1, a tie
  std::vector<HillClimbStep> trace;
  hill_climb(p, {}, &trace);
  ASSERT_TRUE(trace[0].chosen);
  EXPECT_EQ(p.visit(*trace[0].chosen).name, "T12");
  std::swap(p.visits[0], p.visits[2]);  // now T13 has the lower index
  trace.clear();
  hill_climb(p, {}, &trace);
  EXPECT_EQ(p.visit(*trace[0].chosen).name, "T13");
}

TEST(HillClimb, ZeroCostTaskIsTakenFirst) {
  Problem p = testing::figure3_problem();
  Visit free_look;
  free_look.name = "look";
  free_look.from = free_look.to = site_id(0);
  free_look.reward = Reward::constant(0.5);
  p.visits.push_back(free_look);
  std::vector<HillClimbStep> trace;
  const auto out = hill_climb(p, {}, &trace);
  EXPECT_EQ(by_name(p, trace[0])["look"].value, kInf);
  EXPECT_EQ(p.visit(out.routes[0].visits.front().visit).name, "look");
  EXPECT_EQ(out.reward, 6.5);
  EXPECT_TRUE(check(p, Schedule{{out.routes[0]}}).valid());
}

TEST(HillClimb, WaitsForAWindowAndCountsTheWait) {
  Problem p = testing::figure3_problem();
  p.visits[0].window_open = 3;  // T12 from L1 not before 3: cost 3 wait + 5 = 8
  std::vector<HillClimbStep> trace;
  const auto out = hill_climb(p, {}, &trace);
  EXPECT_NEAR(by_name(p, trace[0])["T12"].value, 2.0 / 8.0, 1e-12);
  // T13 (0.25) now ties T12 (0.25) and has the higher index: T12 still wins.
  EXPECT_EQ(p.visit(out.routes[0].visits.front().visit).name, "T12");
  EXPECT_EQ(out.routes[0].visits.front().start, 3.0);
  EXPECT_TRUE(check(p, Schedule{{out.routes[0]}}).valid());
}

TEST(HillClimb, ExcludesATaskWhoseWindowHasClosed) {
  Problem p = testing::figure3_problem();
  p.visits[1].window_close = 4;  // T21 must start at L2 by 4, 5 minutes away
  std::vector<HillClimbStep> trace;
  hill_climb(p, {}, &trace);
  EXPECT_EQ(by_name(p, trace[0])["T21"].reason, Exclusion::window_closed);
}

TEST(HillClimb, AverageRewardOverTheGapOrRewardAtStart) {
  Problem p = testing::figure3_problem();
  // T13 worth 0 at t=0 rising to 12 at t=25: average 6 -> marginal 0.5 > T12's 0.4;
  // at its actual start (0) it is worth 0.
  p.visits[2].reward = Reward::piecewise({{0, 0}, {25, 12}});
  std::vector<HillClimbStep> trace;
  auto out = hill_climb(p, {}, &trace);
  EXPECT_NEAR(by_name(p, trace[0])["T13"].value, 0.5, 1e-12);
  EXPECT_EQ(p.visit(out.routes[0].visits.front().visit).name, "T13");
  trace.clear();
  out = hill_climb(p, {true}, &trace);
  EXPECT_NEAR(by_name(p, trace[0])["T13"].value, 0.0, 1e-12);
  EXPECT_EQ(p.visit(out.routes[0].visits.front().visit).name, "T12");
  EXPECT_TRUE(check(p, Schedule{{out.routes[0]}}).valid());
}

TEST(HillClimb, SolverRejectsRequiredVisitsAndUnknownOptions) {
  auto gap = make_gap_solver("hill-climb");
  Problem p = testing::figure3_problem();
  p.visits[0].required = true;
  EXPECT_EQ(gap->solve(p, {}).status, Status::unsupported);
  SolveOptions o;
  o.params["speed"] = "11";
  const Result r = gap->solve(testing::figure3_problem(), o);
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("backend 'hill-climb': unknown option 'speed'"), std::string::npos) << r.message;
}

TEST(HillClimb, DeterministicAndValidOnOptwLikeProblems) {
  auto solver = make_solver("hill-climb");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Problem p = testing::optw_like(seed, 60);
    SolveOptions o;
    o.seed = seed;
    const Result a = solver->solve(p, o);
    const Result b = solver->solve(p, o);
    ASSERT_EQ(a.status, Status::feasible);
    EXPECT_EQ(a.schedule, b.schedule);
    const CheckReport rep = check(p, a.schedule);
    ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
    EXPECT_NEAR(rep.objective[0], a.objective[0], 1e-9);
    EXPECT_GT(a.objective[0], 0.0);
  }
}

TEST(HillClimb, TracedAndUntracedScansChooseTheSame) {
  // The untraced scan drops dead tasks as it goes; the traced one lists all.
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Problem p = testing::optw_like(seed, 80, 300.0);
    for (std::size_t i = 0; i < p.visits.size(); ++i) {
      p.visits[i].mutex = static_cast<int>(i % 25);  // mutex groups of about three
      if (i % 3 == 0) p.visits[i].reward = Reward::piecewise({{0, 0}, {150, 9}, {300, 1}});
    }
    for (bool at_start : {false, true}) {
      std::vector<HillClimbStep> trace;
      const HillClimbOutcome traced = hill_climb(p, {at_start}, &trace);
      const HillClimbOutcome plain = hill_climb(p, {at_start});
      EXPECT_EQ(traced.routes, plain.routes) << "seed " << seed << " at_start " << at_start;
      EXPECT_EQ(traced.steps, plain.steps);
      EXPECT_EQ(trace.size(), static_cast<std::size_t>(traced.steps));
      EXPECT_TRUE(check(p, Schedule{{plain.routes[0]}}).valid());
    }
  }
}

TEST(HillClimb, HonoursAnExpiredTimeLimit) {
  const Problem p = testing::optw_like(5, 3000, 4000.0, 300.0);
  auto solver = make_solver("hill-climb");
  SolveOptions o;
  o.time_limit_s = 0.0;
  const Result r = solver->solve(p, o);
  EXPECT_EQ(r.status, Status::time_limit);
  EXPECT_TRUE(has_schedule(r));
  EXPECT_TRUE(check(p, r.schedule).valid());
  EXPECT_LT(r.wall_time_s, 5.0);  // a generous sanity bound, not a timing test
}

}  // namespace
}  // namespace exsched
