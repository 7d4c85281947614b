// The three exact gap backends (`mip`, `cbc`, `glpk`) on the same seeded gap
// models: the same optimal objective, checker-valid schedules, infeasible
// gaps reported infeasible, and time-limited runs that keep a valid
// incumbent and a valid bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "exsched/mip/reference.hpp"
#include "exsched/problem/generators.hpp"
#include "gap_backends_support.hpp"
#include "test_support.hpp"

namespace exsched::mip {
namespace {

using testing::GapShape;
using testing::random_gap;
using testing::kExact;
using testing::run;
using testing::expect_valid;
using testing::shape_of;
using testing::expect_agree;
using testing::brute_force_optimum;

// 240 gaps with mutexes, windows, traversals: the three agree to 1e-6
// (the sanitizer build: one gap in kSanitizerSample, test_support.hpp).
TEST(GapBackends, MipCbcGlpkAgreeOn240SeededGaps) {
  int nontrivial = 0;
  for (int k = 0; k < 240; k += exsched::testing::kSanitizerSample) {
    const Problem p = random_gap(10'000 + static_cast<std::uint64_t>(k), shape_of(k));
    SCOPED_TRACE(p.name);
    if (expect_agree(p, true) > 0) ++nontrivial;
  }
  EXPECT_GE(nontrivial, 200 / exsched::testing::kSanitizerSample);  // most gaps have something worth doing
}

// OPTW-like: depot start = end, point visits with windows, 12 to 20 visits.
// Rewards that are multiples of 10 (as in the Solomon OPTW files): our
// search prunes against the objective's lattice (offset + gcd * Z); the
// optimum must still be the references' one.
TEST(GapBackends, MipCbcGlpkAgreeWhenRewardsShareAFactor) {
  for (int k = 0; k < 30; ++k) {
    GapShape g = shape_of(k);
    g.integer_rewards = true;
    g.visits = 6 + k % 9;
    Problem p = random_gap(70'000 + static_cast<std::uint64_t>(k), g);
    for (Visit& v : p.visits) v.reward = Reward::constant(10.0 * v.reward.at(0.0));
    SCOPED_TRACE(p.name);
    EXPECT_NEAR(std::fmod(expect_agree(p), 10.0), 0.0, 1e-9);
  }
}

// Without binding windows `mip` drops the start times (formulation budget,
// exact there with its subtour separation); it must agree with its big-M
// model and with CBC, and fall back to big-M where a window binds. CBC and
// GLPK have no subtour separation: they refuse the budget formulation.
TEST(GapBackends, BudgetFormulationWhereExactAgreesWithBigM) {
  int budget_used = 0, fell_back = 0;
  for (int k = 0; k < 40; ++k) {
    GapShape g = shape_of(k);
    g.windows = k % 5 != 0;  // one in five keeps binding windows
    g.visits = 5 + k % 12;
    const Problem p = random_gap(80'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    const Result def = run("mip", p);
    SolveOptions o;
    o.params = {{"formulation", "big-m"}};
    const Result big_m = make_gap_solver("mip")->solve(p, o);
    const Result cbc = run("cbc", p);
    for (const Result* r : {&def, &big_m, &cbc}) {
      ASSERT_EQ(r->status, Status::optimal) << r->backend << ": " << r->message;
      expect_valid(p, *r);
    }
    EXPECT_NEAR(def.objective.at(0), big_m.objective.at(0), 1e-6);
    EXPECT_NEAR(def.objective.at(0), cbc.objective.at(0), 1e-6);
    EXPECT_EQ(big_m.stats.at("formulation"), 0.0);
    if (def.stats.at("formulation") == 2.0) ++budget_used;
    else ++fell_back;
  }
  // Travel rounded down to 0.1 breaks the triangle inequality on many of
  // these gaps, and binding windows on others: both fall back to big-M.
  EXPECT_GE(budget_used, 5);
  EXPECT_GE(fell_back, 5);
  SolveOptions o;
  o.params = {{"formulation", "budget"}};
  const Result r = make_gap_solver("cbc")->solve(random_gap(1, shape_of(1)), o);
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("option 'formulation': unknown value 'budget' (known: auto, big-m, time-flow)"),
            std::string::npos)
      << r.message;
}

TEST(GapBackends, MipCbcGlpkAgreeOnOptwLikeInstancesUpTo20Visits) {
  for (int k = 0; k < 30; ++k) {
    GapShape g;
    g.visits = 12 + k % 9;
    g.mutex = false;
    g.traversals = false;
    g.same_end = true;
    g.budget = 70.0 + 2.0 * (k % 10);
    const Problem p = random_gap(20'000 + static_cast<std::uint64_t>(k), g);
    SCOPED_TRACE(p.name);
    expect_agree(p);
  }
}

// validate() rejects such a gap, so a pipeline never makes one; the backends
// still answer it with a proof rather than a crash or a bogus schedule.
TEST(GapBackends, GapTooShortToReachTheEndIsInfeasible) {
  int tested = 0;
  for (int k = 0; k < 12; ++k) {
    GapShape g = shape_of(k);
    Problem p = random_gap(30'000 + static_cast<std::uint64_t>(k), g);
    // Start and end far apart, interval shorter than the trip.
    p.robots[0].t_end = p.robots[0].t_begin + 0.5 * p.t(p.robots[0].start, p.robots[0].end);
    if (p.t(p.robots[0].start, p.robots[0].end) <= 0.0) continue;
    // A shortcut traversal can still make it (see the test
    // OptimumEqualsBruteForceWithShortcutTraversals): then the backends must
    // find the oracle's optimum instead.
    const double oracle = brute_force_optimum(p);
    for (const char* b : kExact) {
      const Result r = run(b, p);
      if (oracle >= 0.0) {
        ASSERT_EQ(r.status, Status::optimal) << b << " on " << p.name << ": " << r.message;
        EXPECT_NEAR(r.objective.at(0), oracle, 1e-6) << b;
        continue;
      }
      EXPECT_EQ(r.status, Status::infeasible) << b << " on " << p.name << ": " << r.message;
      EXPECT_FALSE(has_schedule(r));
    }
    tested += oracle < 0.0;
  }
  EXPECT_GE(tested, 10);
}

// A search stopped by the time limit keeps a checker-valid incumbent and a
// bound no better than the optimum (for a maximisation: not below it).
TEST(GapBackends, TimeLimitedRunKeepsValidIncumbentAndBound) {
  GapShape g;  // a pure orienteering gap (no windows): hard enough for 0.05 s
  g.visits = 34;
  g.budget = 200.0;
  g.windows = false;
  const Problem p = random_gap(424242, g);
  const Result exact = run("mip", p, 120.0);
  ASSERT_EQ(exact.status, Status::optimal) << exact.message;
  const double optimum = exact.objective.at(0);
  for (const char* b : kExact) {
    const Result r = run(b, p, 0.05);
    SCOPED_TRACE(b);
    if (r.status == Status::optimal && std::string(b) != "mip") {  // a reference solver was fast
      EXPECT_NEAR(r.objective.at(0), optimum, 1e-6);
      continue;
    }
    ASSERT_EQ(r.status, Status::time_limit) << r.message;
    expect_valid(p, r);
    EXPECT_LE(r.objective.at(0), optimum + 1e-6);
    ASSERT_TRUE(r.bound.has_value());
    EXPECT_GE(*r.bound, optimum - 1e-6);
    EXPECT_LT(r.wall_time_s, 1.0);
  }
  // Our node limit stops the same way.
  SolveOptions o;
  o.node_limit = 3;
  const Result r = make_gap_solver("mip")->solve(p, o);
  if (r.status != Status::optimal) {
    ASSERT_EQ(r.status, Status::node_limit);
    expect_valid(p, r);
    ASSERT_TRUE(r.bound.has_value());
    EXPECT_GE(*r.bound, optimum - 1e-6);
  }
}

// The clique and path separators' setups ask the same stop function as the
// model's building and end with BuildInterrupted when told to.
TEST(GapBackends, SeparatorSetupsStopWhenAsked) {
  GapShape g;
  g.visits = 30;
  const Problem p = random_gap(777, g);
  const GapModel model(p, GapFormulation::time_flow, false);
  int asked = 0;
  EXPECT_THROW(model.make_clique_separator([&] { return ++asked >= 2; }), BuildInterrupted);
  EXPECT_EQ(asked, 2);
  asked = 0;
  EXPECT_THROW(model.make_path_separator(2, [&] { return ++asked >= 2; }), BuildInterrupted);
  EXPECT_EQ(asked, 2);
  EXPECT_NE(model.make_clique_separator([] { return false; }), nullptr);
  EXPECT_NE(model.make_path_separator(2, [] { return false; }), nullptr);
}

// CBC's and GLPK's setups cannot be interrupted: with no time left they are
// not started, and say so (time_limit, no solution of their own, the box
// bound; the backend then keeps its primal start).
TEST(GapBackends, ReferenceSolversAreNotStartedWithoutTimeForTheirSetup) {
  GapShape g;
  g.visits = 20;
  const Problem p = random_gap(99, g);
  const GapModel model(p, GapFormulation::time_flow, false);
  ReferenceOptions ro;
  ro.time_limit_s = 0.0;
  for (const bool use_cbc : {true, false}) {
    SCOPED_TRACE(use_cbc ? "cbc" : "glpk");
    const MipResult r = use_cbc ? cbc_solve_mip(model.mip(), ro) : glpk_solve_mip(model.mip(), ro);
    EXPECT_EQ(r.status, MipStatus::time_limit);
    EXPECT_FALSE(r.has_solution);
    EXPECT_NE(r.message.find("not started"), std::string::npos) << r.message;
    EXPECT_EQ(r.bound, model.mip().lp.box_bound());
  }
  // With time, both solve this small gap (the same optimum).
  ro.time_limit_s = 60.0;
  const MipResult c = cbc_solve_mip(model.mip(), ro), k = glpk_solve_mip(model.mip(), ro);
  ASSERT_EQ(c.status, MipStatus::optimal) << c.message;
  ASSERT_EQ(k.status, MipStatus::optimal) << k.message;
  EXPECT_NEAR(c.objective, k.objective, 1e-6 * std::max(1.0, std::abs(c.objective)));
}

// The model's building asks its stop function and ends with
// BuildInterrupted when told to; a backend whose limit runs out while it
// builds returns the primal start's schedule as a time-limited result.
TEST(GapBackends, ModelBuildingStopsWithTheTimeLimit) {
  OptwRandomParams big;
  big.visits = 400;
  big.window_width = 400.0;
  big.budget = 600.0;
  big.service = 2.0;
  const Problem p = generate_optw_random(big);
  int asked = 0;
  EXPECT_THROW(GapModel(p, GapFormulation::time_flow, false, 0.0, [&] { return ++asked >= 3; }), BuildInterrupted);
  EXPECT_EQ(asked, 3);
  const GapModel whole(p, GapFormulation::big_m, false, 0.0, [] { return false; });
  EXPECT_GT(whole.num_arcs(), 0);
  for (const char* b : kExact) {
    SCOPED_TRACE(b);
    // Far less than building this model takes, even on a fast machine.
    const Result r = run(b, p, 0.002);
    ASSERT_EQ(r.status, Status::time_limit) << r.message;
    if (has_schedule(r)) expect_valid(p, r);
    EXPECT_FALSE(r.bound.has_value() && *r.bound < r.objective.at(0) - 1e-6);
  }
}

TEST(GapBackends, SameSeedGivesTheSameSchedule) {
  const Problem p = random_gap(777, shape_of(5));
  for (const char* b : kExact) {
    const Result a = run(b, p, 60.0, 9), c = run(b, p, 60.0, 9);
    EXPECT_EQ(a.schedule, c.schedule) << b;
  }
}

TEST(GapBackends, UnsupportedProblemsSaySo) {
  Problem p = random_gap(5, shape_of(3));
  Problem with_request = p;
  with_request.visits[0].required = true;
  Problem travel = p;
  travel.objectives = {{ObjectiveKind::travel_time, "travel"}};
  for (const char* b : kExact) {
    const Result r1 = run(b, with_request);
    EXPECT_EQ(r1.status, Status::unsupported) << b;
    EXPECT_NE(r1.message.find("optional visits only"), std::string::npos) << r1.message;
    EXPECT_EQ(run(b, travel).status, Status::unsupported) << b;
  }
}

// A reward that grows with the start time: the exact model waits for it.
TEST(GapBackends, TimeDependentRewardWaitsForTheBestStart) {
  Problem p = random_gap(8, shape_of(0));
  p.visits.resize(1);
  p.visits[0].mutex = -1;
  p.visits[0].window_open = -kInfTime;
  p.visits[0].window_close = kInfTime;
  p.visits[0].reward = Reward::piecewise({{0.0, 1.0}, {40.0, 9.0}, {60.0, 2.0}});
  p.robots[0].t_end = 200.0;
  const Visit& v = p.visits[0];
  const double latest = p.robots[0].t_end - v.duration - p.t(v.to, p.robots[0].end);
  const double earliest = p.t(p.robots[0].start, v.from);
  ASSERT_GT(latest, 40.0);
  ASSERT_LT(earliest, 40.0);
  for (const char* b : kExact) {
    const Result r = run(b, p);
    SCOPED_TRACE(b);
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    expect_valid(p, r);
    ASSERT_EQ(r.schedule.routes[0].visits.size(), 1u);
    EXPECT_NEAR(r.schedule.routes[0].visits[0].start, 40.0, 1e-6);  // the peak
    EXPECT_NEAR(r.objective.at(0), 9.0, 1e-6);
  }
}

// Piecewise-linear rewards (the office world's sampled Eq. 5 kind): the three
// agree on 40 gaps, and every schedule's reward is the checker's.
TEST(GapBackends, MipCbcGlpkAgreeWithTimeDependentRewards) {
  for (int k = 0; k < 40; ++k) {
    GapShape g = shape_of(k);
    g.visits = 3 + k % 6;
    Problem p = random_gap(40'000 + static_cast<std::uint64_t>(k), g);
    std::mt19937_64 rng(static_cast<std::uint64_t>(k));
    for (Visit& v : p.visits) {
      std::vector<Reward::Point> pts;
      for (double t = 0; t <= p.robots[0].t_end; t += 10.0 + static_cast<double>(rng() % 20))
        pts.push_back({t, static_cast<double>(rng() % 10)});
      v.reward = Reward::piecewise(pts);
    }
    SCOPED_TRACE(p.name);
    expect_agree(p);
  }
}

// The time-flow formulation is the same problem: same optima as big-M, for
// constant and for time-dependent rewards, through ours and through CBC.
TEST(GapBackends, TimeFlowFormulationHasTheSameOptima) {
  for (int k = 0; k < 30; ++k) {
    GapShape g = shape_of(k);
    g.visits = 3 + k % 7;
    Problem p = random_gap(50'000 + static_cast<std::uint64_t>(k), g);
    if (k % 2)
      for (Visit& v : p.visits) v.reward = Reward::piecewise({{0.0, 2.0}, {50.0, 7.0}, {100.0, 1.0}});
    SCOPED_TRACE(p.name);
    const Result ref = run("mip", p);
    ASSERT_EQ(ref.status, Status::optimal) << ref.message;
    for (const char* b : {"mip", "cbc"}) {
      SolveOptions o;
      o.params["formulation"] = "time-flow";
      const Result r = make_gap_solver(b)->solve(p, o);
      ASSERT_EQ(r.status, Status::optimal) << b << ": " << r.message;
      expect_valid(p, r);
      EXPECT_NEAR(r.objective.at(0), ref.objective.at(0), 1e-6 * std::max(1.0, ref.objective.at(0))) << b;
    }
  }
}

TEST(GapBackends, CallerIncumbentIsUsedAndNeverLost) {
  const Problem p = random_gap(99, shape_of(6));
  const Result best = run("mip", p);
  ASSERT_EQ(best.status, Status::optimal);
  SolveOptions o;
  o.incumbent = best.schedule;
  o.node_limit = 0;  // no node at all: the incumbent is all there is
  o.params["primal-start"] = "none";
  const Result r = make_gap_solver("mip")->solve(p, o);
  expect_valid(p, r);
  EXPECT_NEAR(r.objective.at(0), best.objective.at(0), 1e-9);
}

}  // namespace
}  // namespace exsched::mip
