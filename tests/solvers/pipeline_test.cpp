// The Section 5 pipeline: gaps, merging, options, statuses.
#include "exsched/solvers/pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <set>

#include "exsched/problem/check.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/registry.hpp"
#include "solver_fixtures.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

Problem office(std::uint64_t seed) {
  OfficeParams op;
  op.seed = seed;
  return generate_office(op);
}

void expect_valid(const Problem& p, const Result& r) {
  ASSERT_TRUE(has_schedule(r)) << to_string(r.status) << ": " << r.message;
  const CheckReport rep = check(p, r.schedule);
  ASSERT_TRUE(rep.valid()) << r.backend << " on " << p.name << ": " << rep.violations.front().message;
  ASSERT_EQ(rep.objective.size(), r.objective.size());
  for (std::size_t i = 0; i < rep.objective.size(); ++i) EXPECT_NEAR(rep.objective[i], r.objective[i], 1e-9);
}

TEST(Gaps, OneMoreThanTheRequestsAndTheyChain) {
  const Problem p = testing::small_world(3, 8, 3, 4, 200.0);
  std::vector<ScheduledVisit> req = {{visit_id(0), 10.0}, {visit_id(1), 50.0}, {visit_id(2), 90.0}};
  const auto gaps = gaps_between(p, req);
  ASSERT_EQ(gaps.size(), 4u);
  EXPECT_EQ(gaps[0].from, p.robots[0].start);
  EXPECT_EQ(gaps[0].t_begin, p.robots[0].t_begin);
  EXPECT_EQ(gaps[0].to, p.visits[0].from);
  EXPECT_EQ(gaps[0].t_end, 10.0);
  EXPECT_EQ(gaps[1].from, p.visits[0].to);
  EXPECT_EQ(gaps[1].t_begin, 10.0 + p.visits[0].duration);
  EXPECT_EQ(gaps[3].to, p.robots[0].end);
  EXPECT_EQ(gaps[3].t_end, p.robots[0].t_end);
}

TEST(Gaps, SubProblemSharesTheTravelMatrixAndSkipsUsedMutexGroups) {
  const Problem p = testing::small_world(4, 8, 2, 5, 200.0);
  UsedVisits used(p);
  const VisitId first_task = visit_id(2);  // H0a
  used.take(p, first_task);
  const GapProblem g = make_gap_problem(p, Gap{p.robots[0].start, 0.0, p.robots[0].end, 200.0}, used);
  EXPECT_EQ(g.problem.travel.get(), p.travel.get());  // the same matrix, not a copy
  EXPECT_EQ(g.problem.sites, p.sites);
  ASSERT_EQ(g.problem.objectives.size(), 1u);
  EXPECT_EQ(g.problem.objectives[0].kind, ObjectiveKind::optional_reward);
  EXPECT_FALSE(g.problem.has_required());
  ASSERT_EQ(g.parent.size(), g.problem.visits.size());
  for (std::size_t i = 0; i < g.parent.size(); ++i) {
    const Visit& parent = p.visit(g.parent[i]);
    EXPECT_EQ(parent, g.problem.visits[i]);
    EXPECT_NE(parent.mutex, p.visit(first_task).mutex);  // H0b is gone with H0a
  }
  EXPECT_EQ(g.problem.visits.size(), 8u);  // 10 tasks less the H0 pair
  EXPECT_NO_THROW(validate(g.problem, "gap"));
}

TEST(Pipeline, HillClimbOnOfficeIntervalsIsValidAndUsesEveryGap) {
  auto solver = make_solver("hill-climb");
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Problem p = office(seed);
    SolveOptions o;
    o.seed = seed;
    const Result r = solver->solve(p, o);
    ASSERT_EQ(r.status, Status::feasible) << r.message;
    expect_valid(p, r);
    std::size_t requests = 0;
    for (const Visit& v : p.visits) requests += v.required;
    EXPECT_EQ(r.stats.at("gaps"), static_cast<double>(requests + 1));
    double tasks = 0;
    for (std::size_t k = 0; k <= requests; ++k) tasks += r.stats.at(testing::numbered("gap", k) + "_tasks");
    EXPECT_EQ(tasks, static_cast<double>(r.schedule.routes[0].visits.size() - requests));
    EXPECT_GE(r.stats.at("f"), 0.0);
    EXPECT_GE(r.stats.at("request_orders_explored"), 1.0);
    EXPECT_GT(r.objective[2], 0.0);  // some exploration happened
    // Same seed, same schedule.
    EXPECT_EQ(solver->solve(p, o).schedule, r.schedule);
  }
}

TEST(Pipeline, RequestsAreTheSameWithAndWithoutExploration) {
  auto hc = make_solver("hill-climb");
  auto none = make_solver("none");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Problem p = office(seed);
    const Result a = hc->solve(p, {});
    const Result b = none->solve(p, {});
    expect_valid(p, a);
    expect_valid(p, b);
    // Exploration never moves a request (Section 2): objectives 1 and 2 agree.
    EXPECT_NEAR(a.objective[0], b.objective[0], 1e-9);
    EXPECT_NEAR(a.objective[1], b.objective[1], 1e-9);
    EXPECT_EQ(b.objective[2], 0.0);
    for (const auto& sv : b.schedule.routes[0].visits) EXPECT_TRUE(p.visit(sv.visit).required);
  }
}

TEST(Pipeline, RequestsAreScheduledAsEarlyAsPossibleInTheirWindows) {
  // Requests only: the pipeline's request schedule equals the exact optimum in
  // the restricted windows it reports.
  const Problem p = office(42);
  auto none = make_solver("none");
  const Result r = none->solve(p, {});
  expect_valid(p, r);
  const RestrictedRequests rr = restrict_requests(p, {}, {});
  ASSERT_EQ(rr.status, Status::optimal);
  EXPECT_DOUBLE_EQ(rr.f, r.stats.at("f"));
  const EarliestResult er = schedule_earliest(p, rr.windows);
  EXPECT_NEAR(er.start_sum, r.objective[1], 1e-9);
}

TEST(Pipeline, NoRequiredVisitsIsOneGapOnTheProblemItself) {
  const Problem p = testing::optw_like(9, 40);
  const Result via = make_solver("hill-climb")->solve(p, {});
  const Result bare = make_gap_solver("hill-climb")->solve(p, {});
  ASSERT_EQ(via.status, Status::feasible);
  EXPECT_EQ(via.schedule, bare.schedule);
  EXPECT_EQ(via.stats.at("gaps"), 1.0);
  EXPECT_EQ(via.backend, "hill-climb");
  expect_valid(p, via);
}

TEST(Pipeline, MutexGroupsHoldAcrossGaps) {
  // Many short hallways and requests spread out: every gap could take every
  // hallway; the merged schedule must still use each mutex group at most once.
  auto solver = make_solver("hill-climb");
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Problem p = testing::small_world(seed, 6, 3, 6, 120.0);
    try {
      validate(p);
    } catch (const InputError&) {
      continue;
    }
    const Result r = solver->solve(p, {});
    if (r.status == Status::infeasible) {
      EXPECT_EQ(restrict_requests(p, {}, {}).status, Status::infeasible);
      continue;
    }
    expect_valid(p, r);
    std::set<int> groups;
    for (const auto& sv : r.schedule.routes[0].visits)
      if (p.visit(sv.visit).mutex >= 0) {
        EXPECT_TRUE(groups.insert(p.visit(sv.visit).mutex).second);
      }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(Pipeline, RejectsUnknownOptionsNamingTheBackend) {
  auto solver = make_solver("hill-climb");
  SolveOptions o;
  o.params["flexstep"] = "0.2";
  Result r = solver->solve(office(1), o);
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("backend 'hill-climb': unknown option 'flexstep'"), std::string::npos)
      << r.message;
  o.params = {{"request-solver", "lp"}};
  r = solver->solve(office(1), o);
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("unknown value 'lp' (known: exact, mip, cbc, glpk)"), std::string::npos) << r.message;
  // The gap backend's own options pass through.
  o.params = {{"request-solver", "exact"}, {"reward-at-start", "true"}, {"minlength", "3"}};
  r = solver->solve(office(1), o);
  EXPECT_EQ(r.status, Status::feasible) << r.message;
  std::set<std::string> names;
  for (const auto& s : solver->options()) names.insert(s.name);
  for (const char* n : {"minlength", "flex-step", "resolution", "request-solver", "reward-at-start", "trace"})
    EXPECT_TRUE(names.count(n)) << n;
}

double start_sum(const Result& r, bool all_visits) {
  if (!all_visits) return r.objective.at(1);
  double sum = 0.0;
  for (const ScheduledVisit& sv : r.schedule.routes.at(0).visits) sum += sv.start;
  return sum;
}

// --request-solver: the order search and the request MIP (ours, CBC, GLPK)
// minimise the same sum of start times, so the requests start at the same
// times, and the random baseline draws the same tasks with every engine.
TEST(Pipeline, EveryRequestSolverGivesTheSameEarliestRequests) {
  for (const char* backend : {"hill-climb", "random"}) {
    auto solver = make_solver(backend);
    // Six office seeds; the sanitizer build takes the first two (test_support.hpp).
    for (std::uint64_t seed = 1; seed <= (exsched::testing::kSanitizerBuild ? 2u : 6u); ++seed) {
      const Problem p = office(seed);
      SolveOptions o;
      o.seed = seed;
      const Result exact = solver->solve(p, o);
      expect_valid(p, exact);
      for (const char* engine : {"mip", "cbc", "glpk"}) {
        o.params = {{"request-solver", engine}};
        const Result r = solver->solve(p, o);
        SCOPED_TRACE(std::string(backend) + " " + engine + " seed " + std::to_string(seed));
        expect_valid(p, r);
        // The minimised sum: of the requests' starts for the pipeline
        // (objective 1, Section 5.2), of every start for `random` (which
        // schedules its drawn tasks together with the requests; ties
        // between the two parts may split differently).
        EXPECT_NEAR(start_sum(r, std::string(backend) == "random"), start_sum(exact, std::string(backend) == "random"),
                    1e-6);
      }
    }
  }
}

// interval_gaps() (what the benchmarks solve gap by gap) forms the same gaps
// as the pipeline: filled by the gap backend's schedules, they give the
// pipeline's schedule visit for visit.
TEST(Gaps, IntervalGapsAreThePipelinesGaps) {
  auto pipeline = make_solver("hill-climb");
  auto gap_backend = make_gap_solver("hill-climb");
  std::size_t fewer = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Problem p = office(seed);
    const Result whole = pipeline->solve(p, {});
    ASSERT_EQ(whole.status, Status::feasible) << whole.message;
    std::vector<ScheduledVisit> from_gaps;
    const IntervalGaps ig = interval_gaps(p, [&](const GapProblem& gp) {
      std::vector<VisitId> taken;
      if (gp.problem.visits.empty()) return taken;
      const Result g = gap_backend->solve(gp.problem, {});
      EXPECT_TRUE(has_schedule(g)) << g.message;
      for (const ScheduledVisit& sv : g.schedule.routes.at(0).visits) {
        taken.push_back(gp.parent[idx(sv.visit)]);
        from_gaps.push_back({taken.back(), sv.start});
      }
      return taken;
    });
    ASSERT_EQ(ig.status, Status::optimal) << ig.message;
    ASSERT_EQ(ig.gaps.size(), ig.requests.size() + 1);
    ASSERT_EQ(ig.problems.size(), ig.gaps.size());
    std::vector<ScheduledVisit> optional;
    for (const ScheduledVisit& sv : whole.schedule.routes.at(0).visits)
      if (!p.visit(sv.visit).required) optional.push_back(sv);
    EXPECT_EQ(optional, from_gaps) << "seed " << seed;
    EXPECT_GT(from_gaps.size(), 0u);
    // Without a fill only the requests are used: every gap offers at least
    // what it offers after earlier gaps took visits, and some gap strictly more.
    const IntervalGaps bare = interval_gaps(p);
    ASSERT_EQ(bare.problems.size(), ig.problems.size());
    EXPECT_EQ(bare.problems[0].parent, ig.problems[0].parent);
    for (std::size_t g = 0; g < bare.problems.size(); ++g) {
      EXPECT_LE(ig.problems[g].parent.size(), bare.problems[g].parent.size());
      fewer += ig.problems[g].parent.size() < bare.problems[g].parent.size();
      for (VisitId v : bare.problems[g].parent) EXPECT_FALSE(p.visit(v).required);
    }
  }
  EXPECT_GT(fewer, 0u);
}

TEST(Pipeline, JointlyInfeasibleRequestsAreReportedInfeasible) {
  Problem p = testing::figure3_problem();
  // Two requests, at L2 and at L3, both in [13, 14]: 13 minutes apart.
  p.visits[0].required = true;  // T12 is now a request: L1 -> L2, 5 min
  for (auto& v : p.visits) v.mutex = -1;
  Visit r;
  r.name = "R3";
  r.from = r.to = site_id(2);
  r.window_open = 13;
  r.window_close = 14;
  r.required = true;
  p.visits.push_back(r);
  p.visits[0].window_open = 13;
  p.visits[0].window_close = 14;
  p.robots[0].t_end = 60;
  validate(p);
  const Result res = make_solver("hill-climb")->solve(p, {});
  EXPECT_EQ(res.status, Status::infeasible);
  EXPECT_FALSE(has_schedule(res));
  EXPECT_NE(res.message.find("cannot all be done"), std::string::npos) << res.message;
  // interval_gaps: no gaps, and the same reason.
  const IntervalGaps ig = interval_gaps(p);
  EXPECT_EQ(ig.status, Status::infeasible);
  EXPECT_TRUE(ig.gaps.empty());
  EXPECT_TRUE(ig.problems.empty());
  EXPECT_NE(ig.message.find("request restriction: "), std::string::npos) << ig.message;
}

TEST(Pipeline, HugeProblemWithATinyTimeLimitReturnsQuickly) {
  Problem p = testing::optw_like(11, 2500, 5000.0, 400.0);
  // Two far-apart requests make it a real pipeline run.
  for (int i = 0; i < 2; ++i) {
    p.visits[static_cast<std::size_t>(i)].required = true;
    p.visits[static_cast<std::size_t>(i)].window_open = 0;
    p.visits[static_cast<std::size_t>(i)].window_close = 5000;
  }
  p.objectives = Problem::paper_objectives();
  SolveOptions o;
  o.time_limit_s = 0.01;
  const Result r = make_solver("hill-climb")->solve(p, o);
  EXPECT_TRUE(r.status == Status::feasible || r.status == Status::time_limit) << to_string(r.status);
  if (has_schedule(r)) {
    EXPECT_TRUE(check(p, r.schedule).valid());
  }
  EXPECT_LT(r.wall_time_s, 10.0);  // a generous sanity bound, not a timing test
}

}  // namespace
}  // namespace exsched
