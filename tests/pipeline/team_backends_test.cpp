// hill-climb, random and none on teams of 1 to 4 robots: valid by the
// checker, every request served by exactly one robot, the team rule of
// hill-climbing, one robot unchanged, same seed same result.
#include <gtest/gtest.h>

#include <map>

#include "../solvers/solver_fixtures.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/hill_climb/hill_climb.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched {
namespace {

Problem office(std::uint64_t seed) {
  OfficeParams op;
  op.seed = seed;
  return generate_office(op);
}

void expect_valid(const Problem& p, const Result& r) {
  ASSERT_TRUE(has_schedule(r)) << to_string(r.status) << ": " << r.message;
  ASSERT_EQ(r.schedule.routes.size(), p.robots.size());
  const CheckReport rep = check(p, r.schedule);
  ASSERT_TRUE(rep.valid()) << r.backend << " on " << p.name << " m=" << p.robots.size() << ": "
                           << rep.violations.front().message;
  for (std::size_t i = 0; i < rep.objective.size(); ++i) EXPECT_NEAR(rep.objective[i], r.objective[i], 1e-9);
  // Every request in exactly one route (the checker says so too; counted here).
  std::vector<int> n(p.visits.size(), 0);
  for (const Route& route : r.schedule.routes)
    for (const ScheduledVisit& sv : route.visits) ++n[idx(sv.visit)];
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    if (p.visits[i].required) {
      EXPECT_EQ(n[i], 1) << p.visits[i].name;
    }
    EXPECT_LE(n[i], 1) << p.visits[i].name;
  }
}

// The requests of a schedule with their robot and start, in visit order.
std::map<std::size_t, std::pair<std::size_t, Time>> requests_of(const Problem& p, const Schedule& s) {
  std::map<std::size_t, std::pair<std::size_t, Time>> out;
  for (std::size_t r = 0; r < s.routes.size(); ++r)
    for (const ScheduledVisit& sv : s.routes[r].visits)
      if (p.visit(sv.visit).required) out[idx(sv.visit)] = {r, sv.start};
  return out;
}

TEST(TeamHillClimb, EveryStepExtendsTheRobotWithTheBestMarginal) {
  // Robot 1 at A, robot 2 at B (10 apart); X at B is worth 10, Y at A 1.
  Problem p;
  p.name = "two-robots";
  p.sites = {{"A", 0, 0}, {"B", 10, 0}};
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, spec));
  p.robots = {Robot{"r1", site_id(0), site_id(0), 0, 100}, Robot{"r2", site_id(1), site_id(1), 0, 100}};
  auto task = [&](const char* name, std::size_t at, double reward) {
    Visit v;
    v.name = name;
    v.from = v.to = site_id(at);
    v.duration = 1;
    v.reward = Reward::constant(reward);
    p.visits.push_back(v);
  };
  task("X", 1, 10);
  task("Y", 0, 1);
  p.objectives = {{ObjectiveKind::optional_reward, "prize"}};
  std::vector<HillClimbStep> trace;
  const HillClimbOutcome out = hill_climb(p, {}, &trace);
  // Step 1: r1's best is Y (1/1), r2's is X (10/1): r2 takes X. Step 2: r1
  // takes Y (1/1 beats r2's 1/11). Step 3: nothing left.
  ASSERT_EQ(out.routes.size(), 2u);
  ASSERT_EQ(out.routes[0].visits.size(), 1u);
  ASSERT_EQ(out.routes[1].visits.size(), 1u);
  EXPECT_EQ(p.visit(out.routes[0].visits[0].visit).name, "Y");
  EXPECT_EQ(p.visit(out.routes[1].visits[0].visit).name, "X");
  EXPECT_EQ(out.routes[1].visits[0].start, 0.0);
  EXPECT_EQ(out.reward, 11.0);
  ASSERT_GE(trace.size(), 4u);
  EXPECT_EQ(trace[0].robot, 0u);
  EXPECT_FALSE(trace[0].chosen);
  EXPECT_EQ(trace[1].robot, 1u);
  EXPECT_EQ(trace[1].chosen, visit_id(0));
  EXPECT_EQ(trace[2].chosen, visit_id(1));
  EXPECT_EQ(format_step(p, trace[1], 1).rfind("step 1 r2 at B", 0), 0u) << format_step(p, trace[1], 1);
  EXPECT_TRUE(check(p, Schedule{out.routes}).valid());
}

TEST(TeamHillClimb, ARobotThatCannotMoveLeavesTheOtherOnesRouteAsAlone) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    for (bool at_start : {false, true}) {
      const Problem p = testing::optw_like(seed, 60);
      Problem team = p;
      team.robots.push_back(Robot{"idle", site_id(0), site_id(0), 0.0, 0.0});
      HillClimbOptions o;
      o.reward_at_start = at_start;
      std::vector<HillClimbStep> alone_trace, team_trace;
      const HillClimbOutcome alone = hill_climb(p, o, &alone_trace);
      const HillClimbOutcome both = hill_climb(team, o, &team_trace);
      ASSERT_EQ(both.routes.size(), 2u);
      EXPECT_EQ(both.routes[0], alone.routes[0]);
      EXPECT_TRUE(both.routes[1].visits.empty());
      EXPECT_EQ(both.reward, alone.reward);
      // Robot 1's trace entries are the single robot's steps.
      std::vector<HillClimbStep> first;
      for (const HillClimbStep& s : team_trace)
        if (s.robot == 0) first.push_back(s);
      ASSERT_EQ(first.size(), alone_trace.size());
      for (std::size_t k = 0; k < first.size(); ++k) {
        EXPECT_EQ(first[k].chosen, alone_trace[k].chosen);
        EXPECT_EQ(first[k].time, alone_trace[k].time);
      }
    }
}

TEST(TeamHillClimb, ValidOnOneToFourRobotsTracedEqualsPlainSameSeedSameResult) {
  auto solver = make_solver("hill-climb");
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (std::size_t m = 1; m <= 4; ++m) {
      for (const Problem& base : {testing::optw_like(seed, 50), testing::small_world(seed, 10, 0, 6, 120.0)}) {
        const Problem p = with_robots(base, m);
        SolveOptions o;
        o.seed = seed;
        const Result r = solver->solve(p, o);
        ASSERT_EQ(r.status, Status::feasible) << r.message;
        expect_valid(p, r);
        EXPECT_EQ(solver->solve(p, o).schedule, r.schedule);
        std::vector<HillClimbStep> trace;
        EXPECT_EQ(hill_climb(p, {}, &trace).routes, r.schedule.routes);
      }
    }
}

TEST(TeamPipeline, OfficeWithOneToFourRobots) {
  auto hc = make_solver("hill-climb");
  auto none = make_solver("none");
  auto random = make_solver("random");
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    for (std::size_t m = 1; m <= 4; ++m) {
      OfficeParams op;
      op.seed = seed;
      op.robots = static_cast<int>(m);
      const Problem p = generate_office(op);
      SCOPED_TRACE("seed " + std::to_string(seed) + " m " + std::to_string(m));
      SolveOptions o;
      o.seed = seed;
      const Result a = hc->solve(p, o), b = none->solve(p, o), c = random->solve(p, o);
      for (const Result* r : {&a, &b, &c}) {
        EXPECT_EQ(r->status, Status::feasible) << r->backend << ": " << r->message;
        expect_valid(p, *r);
      }
      std::size_t requests = 0;
      for (const Visit& v : p.visits) requests += v.required;
      EXPECT_EQ(a.stats.at("gaps"), static_cast<double>(requests + m));
      // The same requests by the same robots at the same times, with or without exploration.
      EXPECT_EQ(requests_of(p, a.schedule), requests_of(p, b.schedule));
      EXPECT_EQ(b.objective[2], 0.0);
      EXPECT_GT(a.objective[2], 0.0);
      const double drawn = c.stats.at("tasks_drawn");
      EXPECT_TRUE(c.stats.at("tasks") == drawn || c.stats.at("tasks") == 0.0);
      EXPECT_GE(drawn, 4.0);
      EXPECT_LE(drawn, 7.0);
      EXPECT_EQ(hc->solve(p, o).schedule, a.schedule);
      EXPECT_EQ(random->solve(p, o).schedule, c.schedule);
    }
}

// A team can serve windows one robot cannot: its flexibility f is never larger.
TEST(TeamPipeline, TeamFlexibilityIsAtMostOneRobotsAndTheRequestMipAgrees) {
  auto none = make_solver("none");
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Problem one = office(seed), two = with_robots(office(seed), 2);
    const Result r1 = none->solve(one, {}), r2 = none->solve(two, {});
    ASSERT_EQ(r1.status, Status::feasible) << r1.message;
    ASSERT_EQ(r2.status, Status::feasible) << r2.message;
    EXPECT_LE(r2.stats.at("f"), r1.stats.at("f"));
    SolveOptions o;
    o.params = {{"request-solver", "mip"}};
    const Result mip = none->solve(two, o);
    expect_valid(two, mip);
    EXPECT_EQ(mip.stats.at("f"), r2.stats.at("f"));
    EXPECT_NEAR(mip.objective[1], r2.objective[1], 1e-6);  // the minimised start sum
  }
}

// The office world with a team: the same building, visits and requests as
// one robot; every robot from the home lobby over the interval.
TEST(TeamOffice, GeneratorMakesTheTeamOfTheOneRobotInterval) {
  OfficeParams op;
  op.seed = 4;
  const Problem one = generate_office(op);
  for (int m : {2, 3}) {
    op.robots = m;
    const Problem team = generate_office(op);
    ASSERT_EQ(team.robots.size(), static_cast<std::size_t>(m));
    EXPECT_EQ(team.name, one.name + "-r" + std::to_string(m));
    EXPECT_EQ(team.visits, one.visits);
    EXPECT_EQ(team.sites, one.sites);
    for (const Robot& r : team.robots) {
      EXPECT_EQ(r.start, one.robots[0].start);
      EXPECT_EQ(r.t_end, one.robots[0].t_end);
    }
  }
  op.robots = 0;
  try {
    generate_office(op);
    FAIL() << "robots = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("office.robots: 0", 0), 0u) << e.what();
  }
}

TEST(TeamRandom, ValidOnOneToFourRobotsWithoutRequests) {
  auto random = make_solver("random");
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (std::size_t m = 1; m <= 4; ++m) {
      const Problem p = with_robots(testing::optw_like(seed, 30), m);
      SolveOptions o;
      o.seed = seed;
      const Result r = random->solve(p, o);
      EXPECT_EQ(r.status, Status::feasible) << r.message;
      expect_valid(p, r);
      EXPECT_EQ(random->solve(p, o).schedule, r.schedule);
      std::size_t tasks = 0;
      for (const Route& route : r.schedule.routes) tasks += route.visits.size();
      EXPECT_EQ(static_cast<double>(tasks), r.stats.at("tasks"));
    }
}

}  // namespace
}  // namespace exsched
