// The request-scheduling MIP: our branch-and-bound, CBC and GLPK on the same
// model agree with each other and with the pipeline's exact order search
// (schedule_earliest), on request sets of 1 to 8 visits, feasible or not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "exsched/mip/request_model.hpp"
#include "exsched/mip/request_scheduler.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/problem/check.hpp"

namespace exsched {
namespace {

// n required visits (point visits and traversals, durations >= 1) with
// windows of 5 to 45 or 20 to 90 minutes in a 120-minute interval.
Problem random_requests(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  Problem p;
  p.name = std::string("req").append(std::to_string(seed));
  for (int s = 0; s < n + 2; ++s) p.sites.push_back({std::string("s").append(std::to_string(s)), uni(0, 40), uni(0, 40)});
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, spec));
  Robot r;
  r.start = site_id(0);
  r.end = site_id(seed % 2);
  r.t_begin = 0;
  r.t_end = 120;
  p.robots = {r};
  for (int i = 0; i < n; ++i) {
    Visit v;
    v.name = std::string("r").append(std::to_string(i));
    v.from = site_id(static_cast<std::size_t>(2 + i));
    v.to = u01(rng) < 0.3 ? site_id(static_cast<std::size_t>(std::uniform_int_distribution<int>(0, n + 1)(rng))) : v.from;
    v.duration = std::floor(uni(1, 6));
    v.window_open = std::floor(uni(0, 90));
    // Narrow windows for odd seeds (often infeasible), wide ones for even
    // seeds (many pairs can go either way: precedence variables).
    v.window_close = v.window_open + std::floor(seed % 2 ? uni(5, 45) : uni(20, 90));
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

// Valid for the checker (all visits present, windows, travel) with the sum reported.
void expect_valid(const Problem& p, const EarliestResult& r) {
  Schedule s;
  s.routes.push_back({r.route});
  const CheckReport rep = check(p, s);
  ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
  EXPECT_NEAR(rep.objective.at(1), r.start_sum, 1e-9);
}

TEST(RequestModel, ThreeEnginesAndTheOrderSearchAgreeOn80RequestSets) {
  int optimal = 0, infeasible = 0, binaries = 0;
  for (int k = 0; k < 80; ++k) {
    const Problem p = random_requests(500 + static_cast<std::uint64_t>(k), 1 + k % 8);
    SCOPED_TRACE(p.name);
    const auto visits = all_visits(p);
    const EarliestResult ref = schedule_earliest(p, visits);
    ASSERT_TRUE(ref.status == Status::optimal || ref.status == Status::infeasible) << ref.message;
    std::vector<mip::RequestItem> items;
    for (const TimedVisit& tv : visits) items.push_back({tv.visit, tv.open, tv.close});
    binaries += mip::RequestModel(p, items).num_precedence_vars();
    for (MipEngine e : {MipEngine::ours, MipEngine::cbc, MipEngine::glpk}) {
      const EarliestResult r = schedule_earliest_mip(p, visits, {}, e);
      ASSERT_EQ(to_string(r.status), std::string(to_string(ref.status))) << "engine " << static_cast<int>(e) << ": " << r.message;
      if (r.status == Status::optimal) {
        expect_valid(p, r);
        EXPECT_NEAR(r.start_sum, ref.start_sum, 1e-6 * std::max(1.0, ref.start_sum));
      }
    }
    (ref.status == Status::optimal ? optimal : infeasible)++;
  }
  EXPECT_GE(optimal, 25);
  EXPECT_GE(infeasible, 15);
  EXPECT_GE(binaries, 60);  // the sets really need precedence decisions
  std::printf("request sets: %d optimal, %d infeasible, %d precedence variables\n", optimal, infeasible, binaries);
}

// Every pair fits both ways but the three together do not: only the solve,
// not the pairwise preprocessing, can prove it.
TEST(RequestModel, JointlyInfeasibleSetIsProvenInfeasibleByEveryEngine) {
  Problem p = random_requests(1, 3);
  for (Visit& v : p.visits) {
    v.to = v.from;
    v.duration = 10;
    v.window_open = 20;
    v.window_close = 32;  // any two fit (10 + travel <= 12 apart), three never do
  }
  for (std::size_t i = 0; i < 3; ++i) p.sites[2 + i] = {std::string("c").append(std::to_string(i)), 20.0 + 0.3 * static_cast<double>(i), 20.0};
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, spec));
  const auto visits = all_visits(p);
  // Pairwise both orders fit: the model has its three precedence variables.
  std::vector<mip::RequestItem> items;
  for (const TimedVisit& tv : visits) items.push_back({tv.visit, tv.open, tv.close});
  const mip::RequestModel model(p, items);
  ASSERT_FALSE(model.infeasible()) << model.infeasible_reason();
  EXPECT_EQ(model.num_precedence_vars(), 3);
  ASSERT_EQ(schedule_earliest(p, visits).status, Status::infeasible);
  for (MipEngine e : {MipEngine::ours, MipEngine::cbc, MipEngine::glpk}) {
    const EarliestResult r = schedule_earliest_mip(p, visits, {}, e);
    EXPECT_EQ(r.status, Status::infeasible) << static_cast<int>(e) << " " << r.message;
    EXPECT_TRUE(r.route.empty());
  }
}

TEST(RequestModel, RestrictedWindowsAreTheOnesUsed) {
  // The first seed whose 4 requests fit together.
  std::uint64_t seed = 42;
  while (schedule_earliest_mip(random_requests(seed, 4), all_visits(random_requests(seed, 4))).status != Status::optimal) ++seed;
  const Problem p = random_requests(seed, 4);
  auto visits = all_visits(p);
  const EarliestResult full = schedule_earliest_mip(p, visits);
  ASSERT_EQ(full.status, Status::optimal);
  // Forbid the first visit's chosen start: the new schedule moves it.
  const ScheduledVisit first = full.route.front();
  for (TimedVisit& tv : visits)
    if (tv.visit == first.visit) tv.open = first.start + 1.0, tv.close = std::max(tv.close, tv.open);
  const EarliestResult r = schedule_earliest_mip(p, visits);
  const EarliestResult ref = schedule_earliest(p, visits);
  ASSERT_EQ(r.status, ref.status);
  if (r.status == Status::optimal) {
    EXPECT_NEAR(r.start_sum, ref.start_sum, 1e-6);
    for (const ScheduledVisit& sv : r.route)
      if (sv.visit == first.visit) {
        EXPECT_GE(sv.start, first.start + 1.0 - 1e-9);
      }
  }
}

TEST(RequestModel, MutexAndEmptySets) {
  Problem p = random_requests(7, 2);
  EXPECT_EQ(schedule_earliest_mip(p, {}).status, Status::optimal);
  p.visits[0].mutex = p.visits[1].mutex = 3;
  const EarliestResult r = schedule_earliest_mip(p, all_visits(p));
  EXPECT_EQ(r.status, Status::infeasible);
  EXPECT_NE(r.message.find("mutex"), std::string::npos) << r.message;
}

// Zero durations with travel rounded down can break the triangle
// inequality; then the exact order search answers, and says so.
TEST(RequestModel, WithoutTriangleInequalityTheOrderSearchAnswers) {
  Problem p = random_requests(3, 3);
  TravelMatrix m(p.sites.size(), 1.0);
  for (std::size_t i = 0; i < p.sites.size(); ++i) m.at(site_id(i), site_id(i)) = 0.0;
  m.at(site_id(2), site_id(4)) = 10.0;  // 2 -> 4 directly is slower than via 3
  Travel t;
  t.matrix = m;
  p.travel = std::make_shared<const Travel>(t);
  for (Visit& v : p.visits) {
    v.to = v.from;
    v.duration = 0;
    v.window_open = 0;
    v.window_close = 100;
  }
  const auto visits = all_visits(p);
  EXPECT_FALSE(mip::RequestModel(p, {{visit_id(0), 0, 100}, {visit_id(1), 0, 100}, {visit_id(2), 0, 100}}).exact());
  const EarliestResult r = schedule_earliest_mip(p, visits);
  const EarliestResult ref = schedule_earliest(p, visits);
  ASSERT_EQ(r.status, ref.status);
  EXPECT_NEAR(r.start_sum, ref.start_sum, 1e-9);
  EXPECT_NE(r.message.find("triangle"), std::string::npos);
}

}  // namespace
}  // namespace exsched
