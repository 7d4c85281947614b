// Requests for a team: every request is served by exactly one robot. The
// team order search (schedule_earliest_team), a brute force over every
// assignment and order, and the request MIP (our branch-and-bound, CBC, GLPK)
// agree on the minimum sum of start times; every schedule passes the checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <random>

#include "exsched/mip/request_scheduler.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"

namespace exsched {
namespace {

std::string named(const char* prefix, std::size_t n) {
  std::string s(prefix);
  s.append(std::to_string(n));
  return s;
}

// n required visits (point visits and traversals) with windows in a
// 100-minute day, and m robots: identical ones (odd seeds) or robots with
// their own start, end and interval (even seeds).
Problem random_team(std::uint64_t seed, int n, std::size_t m) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  Problem p;
  p.name = named("team", seed);
  for (int s = 0; s < n + 3; ++s) p.sites.push_back({named("s", static_cast<std::size_t>(s)), uni(0, 30), uni(0, 30)});
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, spec));
  for (std::size_t r = 0; r < m; ++r) {
    Robot rb{named("robot", r + 1), site_id(0), site_id(0), 0.0, 100.0};
    if (seed % 2 == 0) {
      rb.start = site_id(r % 3);
      rb.end = site_id((r + 1) % 3);
      rb.t_begin = std::floor(uni(0, 20));
      rb.t_end = 100.0 - std::floor(uni(0, 20));
    }
    p.robots.push_back(rb);
  }
  for (int i = 0; i < n; ++i) {
    Visit v;
    v.name = named("r", static_cast<std::size_t>(i));
    v.from = site_id(static_cast<std::size_t>(3 + i));
    v.to = u01(rng) < 0.3 ? site_id(static_cast<std::size_t>(std::uniform_int_distribution<int>(0, n + 2)(rng))) : v.from;
    v.duration = std::floor(uni(2, 12));
    v.window_open = std::floor(uni(0, 70));
    v.window_close = v.window_open + std::floor(uni(3, 30));
    v.required = true;
    v.reward = Reward::constant(1.0);
    p.visits.push_back(v);
  }
  p.objectives = Problem::paper_objectives();
  return p;
}

std::vector<TimedVisit> all_visits(const Problem& p) {
  std::vector<TimedVisit> out;
  for (std::size_t i = 0; i < p.visits.size(); ++i)
    out.push_back({visit_id(i), p.visits[i].window_open, p.visits[i].window_close});
  return out;
}

// The least sum of start times over every assignment of the visits to robots
// and every order (each robot's visits at their earliest starts along the
// order); infinity when nothing fits. Independent of the search's pruning and
// symmetry breaking.
double brute_force(const Problem& p) {
  const std::size_t n = p.visits.size(), m = p.robots.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  double best = kInfTime;
  do {
    std::vector<std::size_t> who(n, 0);
    for (;;) {
      std::vector<SiteId> at;
      std::vector<Time> free;
      for (const Robot& rb : p.robots) at.push_back(rb.start), free.push_back(rb.t_begin);
      double sum = 0.0;
      bool ok = true;
      for (std::size_t k = 0; k < n && ok; ++k) {
        const Visit& v = p.visits[order[k]];
        const std::size_t r = who[k];
        const Time s = std::max(v.window_open, free[r] + p.t(at[r], v.from));
        ok = s <= v.window_close + 1e-9;
        sum += s;
        free[r] = s + v.duration;
        at[r] = v.to;
      }
      for (std::size_t r = 0; r < m && ok; ++r) ok = free[r] + p.t(at[r], p.robots[r].end) <= p.robots[r].t_end + 1e-9;
      if (ok) best = std::min(best, sum);
      std::size_t k = 0;
      while (k < n && ++who[k] == m) who[k++] = 0;
      if (k == n) break;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

// Every visit in exactly one robot's route, the checker accepts, the sum is the one reported.
void expect_team_valid(const Problem& p, const EarliestResult& r) {
  ASSERT_EQ(r.robot.size(), r.route.size());
  std::vector<int> served(p.visits.size(), 0);
  for (const ScheduledVisit& sv : r.route) ++served[idx(sv.visit)];
  for (std::size_t i = 0; i < p.visits.size(); ++i) EXPECT_EQ(served[i], 1) << p.visits[i].name;
  Schedule s;
  for (auto& route : routes_by_robot(r, p.robots.size())) s.routes.push_back({route});
  const CheckReport rep = check(p, s);
  ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
  EXPECT_NEAR(rep.objective.at(1), r.start_sum, 1e-6);
}

TEST(TeamRequests, OrderSearchBruteForceAndRequestMipAgree) {
  int optimal = 0, infeasible = 0, two_robots_busy = 0;
  for (int k = 0; k < 60; ++k) {
    const std::size_t m = 2 + static_cast<std::size_t>((k / 2) % 2);
    const int n = 1 + k % 5;
    std::uint64_t seed = 900 + static_cast<std::uint64_t>(k);
    Problem p = random_team(seed, n, m);
    // A request outside every robot's interval is invalid input: draw again
    // (same kind of robots: the seed's parity is kept).
    for (;;) {
      try {
        validate(p);
        break;
      } catch (const InputError&) {
        p = random_team(seed += 1000, n, m);
      }
    }
    SCOPED_TRACE(p.name + " m=" + std::to_string(m) + " n=" + std::to_string(n));
    const auto visits = all_visits(p);
    const EarliestResult ref = schedule_earliest(p, visits);
    ASSERT_TRUE(ref.status == Status::optimal || ref.status == Status::infeasible) << ref.message;
    const double brute = brute_force(p);
    if (ref.status == Status::infeasible) {
      EXPECT_FALSE(std::isfinite(brute));
      ++infeasible;
    } else {
      ++optimal;
      expect_team_valid(p, ref);
      EXPECT_NEAR(ref.start_sum, brute, 1e-6);
      std::vector<char> busy(m, 0);
      for (std::size_t r : ref.robot) busy[r] = 1;
      two_robots_busy += std::count(busy.begin(), busy.end(), 1) >= 2;
    }
    for (MipEngine e : {MipEngine::ours, MipEngine::cbc, MipEngine::glpk}) {
      const EarliestResult r = schedule_earliest_mip(p, visits, {}, e);
      ASSERT_EQ(to_string(r.status), std::string(to_string(ref.status))) << "engine " << static_cast<int>(e) << ": " << r.message;
      if (r.status == Status::optimal) {
        expect_team_valid(p, r);
        EXPECT_NEAR(r.start_sum, ref.start_sum, 1e-6 * std::max(1.0, ref.start_sum));
      }
    }
  }
  EXPECT_GE(optimal, 30);
  EXPECT_GE(infeasible, 3);
  EXPECT_GE(two_robots_busy, 10);  // the assignment really splits the requests
  std::printf("team request sets: %d optimal (%d using two robots or more), %d infeasible\n", optimal, two_robots_busy,
              infeasible);
}

TEST(TeamRequests, SameSearchSameResultAndFirstFeasibleIsValid) {
  std::uint64_t seed = 7;  // the first odd seed whose 5 requests fit 3 robots
  while (schedule_earliest(random_team(seed, 5, 3), all_visits(random_team(seed, 5, 3))).status != Status::optimal)
    seed += 2;
  const Problem p = random_team(seed, 5, 3);
  const auto visits = all_visits(p);
  const EarliestResult a = schedule_earliest(p, visits), b = schedule_earliest(p, visits);
  ASSERT_EQ(a.status, Status::optimal) << a.message;
  EXPECT_EQ(a.route, b.route);
  EXPECT_EQ(a.robot, b.robot);
  EarliestOptions first;
  first.first_feasible = true;
  const EarliestResult f = schedule_earliest(p, visits, first);
  ASSERT_EQ(f.status, Status::feasible);
  expect_team_valid(p, f);
  EXPECT_GE(f.start_sum, a.start_sum - 1e-9);
}

// Two requests at the same time at two places: one robot cannot, two can.
TEST(TeamRequests, TwoSimultaneousRequestsNeedTwoRobots) {
  Problem p = random_team(11, 2, 1);
  p.robots[0].t_end = 200;
  for (Visit& v : p.visits) v.window_open = 60, v.window_close = 61, v.duration = 10, v.to = v.from;
  ASSERT_EQ(schedule_earliest(p, all_visits(p)).status, Status::infeasible);
  const Problem team = with_robots(p, 2);
  const EarliestResult r = schedule_earliest(team, all_visits(team));
  ASSERT_EQ(r.status, Status::optimal) << r.message;
  expect_team_valid(team, r);
  EXPECT_NE(r.robot[0], r.robot[1]);
  // The restriction (Eqs. 1-2) finds the team feasible; each robot's gaps
  // come from its own request.
  const RestrictedRequests rr = restrict_requests(team, FlexibilityParams{}, EarliestOptions{});
  EXPECT_EQ(rr.status, Status::optimal) << rr.message;
  EXPECT_EQ(restrict_requests(p, FlexibilityParams{}, EarliestOptions{}).status, Status::infeasible);
  const std::vector<Gap> gaps = team_gaps(team, routes_by_robot(r, 2));
  ASSERT_EQ(gaps.size(), 4u);
  for (const Gap& g : gaps) {
    const Visit& own = team.visit(r.route[g.robot == r.robot[0] ? 0 : 1].visit);
    if (g.index == 0) {
      EXPECT_EQ(g.to, own.from);
    } else {
      EXPECT_EQ(g.from, own.to);
    }
  }
  for (std::size_t k = 1; k < gaps.size(); ++k) EXPECT_LE(gaps[k - 1].t_begin, gaps[k].t_begin);
}

}  // namespace
}  // namespace exsched
