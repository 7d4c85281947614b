// The gap MIP for a team of m identical robots (one flow of m units): mip,
// cbc and glpk against a team brute force (gap_team_support.hpp) on small
// random gaps with windows, mutex groups, shortcut traversals and
// time-dependent rewards; the cuts at every sampled team schedule; the
// primal start's team schedule in the model; robots that differ refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "gap_backends_support.hpp"
#include "gap_team_support.hpp"

namespace exsched::mip {
namespace {

using testing::expect_valid;
using testing::GapShape;
using testing::random_gap;
using testing::team_optimum;
using testing::team_routes;

// 6..9 visits; windows, mutex pairs and traversals (many of them shortcuts)
// on most; short intervals, so that m robots cannot make every visit.
GapShape team_shape(int k) {
  GapShape g;
  g.visits = 6 + k % 4;
  g.windows = k % 4 != 1;
  g.mutex = k % 3 != 2;
  g.traversals = k % 5 < 3;
  g.integer_rewards = k % 2 == 0;
  g.same_end = k % 3 == 0;
  g.budget = 80.0 + 15.0 * (k % 5);
  return g;
}

// Runs `backend` on p with the given params: optimal, checker-valid, one
// route per robot, the oracle's value.
void expect_optimum(const std::string& backend, const Problem& p, double oracle, const Params& params = {}) {
  SolveOptions o;
  o.time_limit_s = 60.0;
  o.params = params;
  const Result r = make_gap_solver(backend)->solve(p, o);
  ASSERT_EQ(r.status, Status::optimal) << backend << ": " << r.message;
  expect_valid(p, r);
  EXPECT_EQ(r.schedule.routes.size(), p.robots.size()) << backend;
  EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << backend;
  if (r.bound) {
    EXPECT_NEAR(*r.bound, oracle, 1e-6 * std::max(1.0, oracle)) << backend;
  }
}

// The optimum of all three backends (mip on both start-time models, and
// with split windows) is the team brute force's, for m = 2 and 3, and above the one-robot optimum on
// most gaps (the team is really used).
TEST(GapTeam, OptimumEqualsBruteForce) {
  int team_gains = 0, shortcuts = 0;
  for (int k = 0; k < 24; ++k) {
    const Problem one = random_gap(90'000 + static_cast<std::uint64_t>(k), team_shape(k));
    const int m = 2 + k % 2;
    const Problem p = with_robots(one, static_cast<std::size_t>(m));
    SCOPED_TRACE(p.name + " m=" + std::to_string(m));
    for (const Visit& v : p.visits) shortcuts += v.duration < p.t(v.from, v.to) - 1e-9;
    const testing::TeamRoutes routes = team_routes(p);
    const double oracle = team_optimum(routes, m);
    ASSERT_GE(oracle, 0.0);
    team_gains += oracle > team_optimum(routes, 1) + 1e-9;
    expect_optimum("mip", p, oracle, {{"formulation", "big-m"}});
    expect_optimum("mip", p, oracle, {{"formulation", "time-flow"}});
    expect_optimum("mip", p, oracle, {{"primal-start", "none"}, {"formulation", "time-flow"}});
    expect_optimum("cbc", p, oracle);
    expect_optimum("glpk", p, oracle);
    // Windows split into copies (encode spreads every route over them).
    expect_optimum("mip", p, oracle, {{"window-split", "0.3"}});
  }
  EXPECT_GE(team_gains, 16);
  EXPECT_GE(shortcuts, 10);
  std::printf("the team beats one robot on %d of 24 gaps; %d shortcut traversals\n", team_gains, shortcuts);
}

// Rewards that fall with the start time (piecewise linear): earliest starts
// are then best, so the brute force stays exact; the model has its reward
// pieces (big-M and time-flow).
TEST(GapTeam, TimeDependentRewardsEqualBruteForce) {
  for (int k = 0; k < 16; ++k) {
    Problem one = random_gap(91'000 + static_cast<std::uint64_t>(k), team_shape(k));
    std::mt19937_64 rng(static_cast<std::uint64_t>(k));
    for (Visit& v : one.visits) {
      std::vector<Reward::Point> pts;
      double value = 2.0 + static_cast<double>(rng() % 9);
      for (double t = 0; t <= one.robots[0].t_end; t += 10.0 + static_cast<double>(rng() % 20)) {
        pts.push_back({t, value});
        value = std::max(0.0, value - static_cast<double>(rng() % 4));
      }
      v.reward = Reward::piecewise(pts);
    }
    const int m = 2 + k % 2;
    const Problem p = with_robots(one, static_cast<std::size_t>(m));
    SCOPED_TRACE(p.name + " m=" + std::to_string(m));
    const double oracle = team_optimum(team_routes(p), m);
    ASSERT_GE(oracle, 0.0);
    expect_optimum("mip", p, oracle);
    expect_optimum("mip", p, oracle, {{"formulation", "time-flow"}});
    expect_optimum("cbc", p, oracle);
    expect_optimum("glpk", p, oracle);
  }
}

// Rewards of any shape (they may rise: a robot waits for them): no oracle,
// but the three agree, and each schedule's reward is the checker's.
TEST(GapTeam, MipCbcGlpkAgreeWithTimeDependentRewards) {
  for (int k = 0; k < 12; ++k) {
    Problem one = random_gap(92'000 + static_cast<std::uint64_t>(k), team_shape(k));
    std::mt19937_64 rng(static_cast<std::uint64_t>(k));
    for (Visit& v : one.visits) {
      std::vector<Reward::Point> pts;
      for (double t = 0; t <= one.robots[0].t_end; t += 10.0 + static_cast<double>(rng() % 20))
        pts.push_back({t, static_cast<double>(rng() % 10)});
      v.reward = Reward::piecewise(pts);
    }
    const Problem p = with_robots(one, 2);
    SCOPED_TRACE(p.name);
    testing::expect_agree(p, /*check_bound=*/true);
  }
}

// Every cut of the model (subtour, clique, two-arc and longer path cuts)
// holds at every sampled feasible team schedule, encoded as columns; the
// decoded schedule is the encoded one's reward. A clique cut of visits that
// no one route can hold both of, with right-hand side 1, fails here: two
// robots make them.
TEST(GapTeam, CutsHoldAtTeamSchedules) {
  int points = 0, cut_checks = 0;
  for (int k = 0; k < 24; ++k) {
    const Problem one = random_gap(93'000 + static_cast<std::uint64_t>(k), team_shape(k));
    const int m = 2 + k % 2;
    const Problem p = with_robots(one, static_cast<std::size_t>(m));
    SCOPED_TRACE(p.name);
    const testing::TeamRoutes routes = team_routes(p);
    const std::vector<Schedule> teams = testing::sample_teams(routes, m, 150, static_cast<std::uint64_t>(k));
    for (const auto f : {GapFormulation::big_m, GapFormulation::time_flow}) {
      const GapModel model(p, f, false);
      ASSERT_FALSE(model.infeasible());
      ASSERT_EQ(model.num_robots(), m);
      auto subtour = model.make_subtour_separator();
      auto clique = model.make_clique_separator();
      auto path = model.make_path_separator(20);
      for (const Schedule& s : teams) {
        const auto x = model.encode(s);
        ASSERT_TRUE(x.has_value()) << "a feasible team schedule does not fit the model";
        ++points;
        for (CutSeparator* sep : {subtour.get(), clique.get(), path.get()}) {
          std::vector<Cut> cuts;
          sep->separate(*x, cuts);
          EXPECT_TRUE(cuts.empty()) << sep->name() << " cuts off a feasible team schedule";
          ++cut_checks;
        }
        const auto back = model.decode(*x);
        ASSERT_TRUE(back.has_value());
        EXPECT_TRUE(check(p, *back).valid());
        double reward = 0.0;
        for (const Route& r : s.routes)
          for (const ScheduledVisit& sv : r.visits) reward += p.visit(sv.visit).reward.at(sv.start);
        EXPECT_NEAR(model.reward_of(*x), reward, 1e-9);
      }
    }
  }
  EXPECT_GT(points, 5000);
  std::printf("team schedules %d, separator runs %d\n", points, cut_checks);
}

// The primal start (ils on the team) maps into the m-unit model: its reward
// is recorded (it encoded), and the answer, with at most the root, is valid,
// one route per robot, and no worse than it.
TEST(GapTeam, PrimalStartMapsIntoTheTeamModel) {
  for (int k = 0; k < 6; ++k) {
    GapShape g = team_shape(k);
    g.budget = 130.0;  // room for visits: the start has something to encode
    const Problem p = with_robots(random_gap(94'000 + static_cast<std::uint64_t>(k), g),
                                  static_cast<std::size_t>(2 + k % 3));
    SCOPED_TRACE(p.name);
    for (const char* b : testing::kExact) {
      SolveOptions o;
      o.node_limit = 0;
      const Result r = make_gap_solver(b)->solve(p, o);
      expect_valid(p, r);
      ASSERT_TRUE(r.stats.count("primal_start_reward")) << b << ": the start did not encode";
      EXPECT_GE(r.objective.at(0), r.stats.at("primal_start_reward") - 1e-9) << b;
      EXPECT_GT(r.stats.at("primal_start_reward"), 0.0) << b;
    }
  }
}

// Robots with their own start, end or interval are not modelled: unsupported,
// with a message naming the robot.
TEST(GapTeam, RobotsThatDifferAreUnsupported) {
  Problem p = with_robots(random_gap(95'000, team_shape(0)), 2);
  p.robots[1].t_end -= 5.0;
  for (const char* b : testing::kExact) {
    const Result r = make_gap_solver(b)->solve(p, {});
    EXPECT_EQ(r.status, Status::unsupported) << b;
    EXPECT_NE(r.message.find("identical robots"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(p.robots[1].name), std::string::npos) << r.message;
  }
}

}  // namespace
}  // namespace exsched::mip
