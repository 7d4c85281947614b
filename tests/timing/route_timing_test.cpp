// time_route against the exact grid DP for a fixed order, on random routes
// with windows, waiting and multi-bump rewards; never worse; failure paths.
#include "exsched/solvers/timing/route_timing.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

#include <cmath>
#include <memory>
#include <random>

namespace exsched::timing {
namespace {

// Under AddressSanitizer Ipopt solves are many times slower (MUMPS's work
// arrays go through ASan's mmap allocator, which clears them), so the
// sanitizer build runs a sample; the Release build runs the full 2 x 120 routes.
#if defined(EXSCHED_TEST_SANITIZED)
constexpr int kRoutes = 8;
#else
constexpr int kRoutes = 120;
#endif

struct RandomRoute {
  std::vector<std::unique_ptr<Curve>> curves;
  std::vector<Reward> rewards;  // kept alive for the piecewise curves
  std::vector<TimedStep> steps;
  double lipschitz = 0.0;       // max over steps of |f'|
};

// n steps on [0, 60]: separations 0-6 minutes, windows of 0-30 minutes or
// the whole horizon, a step without reward now and then (it still moves and
// its separation forces waiting elsewhere); rewards of 1-3 Gaussian bumps
// (`piecewise`: the same sampled at whole minutes, linear in between).
RandomRoute random_route(std::mt19937_64& rng, bool piecewise) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr double kHorizon = 60.0;
  for (;;) {
    RandomRoute r;
    const int n = 1 + static_cast<int>(u(rng) * 8);
    r.rewards.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      TimedStep s;
      s.sep = 6.0 * u(rng);
      if (u(rng) < 0.3) {
        s.lo = 0.0, s.hi = kHorizon;
      } else {
        s.lo = kHorizon * u(rng);
        s.hi = std::min(kHorizon, s.lo + 30.0 * u(rng));
      }
      if (u(rng) < 0.85) {
        std::vector<GaussianSumCurve::Bump> bumps;
        double lip = 0.0;
        const int k = 1 + static_cast<int>(u(rng) * 3);
        for (int b = 0; b < k; ++b) {
          GaussianSumCurve::Bump bump{0.2 + 0.8 * u(rng), kHorizon * u(rng), 0.5 + 7.5 * u(rng)};
          lip += bump.a / (bump.sigma * std::sqrt(std::exp(1.0)));
          bumps.push_back(bump);
        }
        auto g = std::make_unique<GaussianSumCurve>(0.1 * u(rng), std::move(bumps));
        r.lipschitz = std::max(r.lipschitz, lip);
        if (piecewise) {
          std::vector<Reward::Point> pts;
          for (int m = 0; m <= 60; ++m) pts.push_back({static_cast<double>(m), g->exact(m)});
          r.rewards.push_back(Reward::piecewise(pts));
          r.curves.push_back(std::make_unique<PiecewiseCurve>(r.rewards.back()));
        } else {
          r.curves.push_back(std::move(g));
        }
        s.reward = r.curves.back().get();
      }
      r.steps.push_back(s);
    }
    std::vector<TimedStep> p = r.steps;
    if (propagate_bounds(p)) return r;
  }
}

std::vector<Time> earliest(std::vector<TimedStep> s) {
  propagate_bounds(s);
  std::vector<Time> x;
  for (const TimedStep& t : s) x.push_back(t.lo);
  return x;
}

// Ipopt from its starts reaches at least the exact optimum over a fine grid,
// minus what the grid step explains: the DP's value is within n L h of the
// continuous optimum (each start rounded to the grid moves by at most h), so
// a solver that found the continuous optimum is never more than n L h below.
void expect_at_least_the_grid_dp(bool piecewise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  constexpr double kStep = 0.01;
  int strictly_better = 0, below = 0;
  for (int k = 0; k < kRoutes; ++k) {
    const RandomRoute r = random_route(rng, piecewise);
    std::vector<TimedStep> p = r.steps;
    ASSERT_TRUE(propagate_bounds(p));
    const GridDpResult dp = grid_dp(p, kStep);
    ASSERT_FALSE(dp.starts.empty());
    ASSERT_TRUE(route_feasible(p, dp.starts));
    const RouteTimingResult t = time_route(r.steps, earliest(r.steps));
    EXPECT_FALSE(t.fell_back) << t.message;
    ASSERT_TRUE(route_feasible(p, t.starts)) << "route " << k;
    EXPECT_NEAR(t.value, route_value(p, t.starts), 1e-12);
    // Piecewise: the DP may also sit on a kink the grid contains; the slope
    // of the sampled curve is at most the Gaussian's Lipschitz constant too.
    const double tol = static_cast<double>(p.size()) * r.lipschitz * kStep + 1e-7;
    EXPECT_GE(t.value, dp.value - tol) << "route " << k << ": " << p.size() << " steps";
    strictly_better += t.value > dp.value + 1e-9;
    below += t.value < dp.value - 1e-9;
  }
  // Informative, and a guard against a vacuous comparison: Ipopt's
  // continuous times beat the grid on most routes.
  EXPECT_GT(strictly_better, kRoutes / 4) << below << " below the grid (within tolerance)";
}

TEST(RouteTiming, AtLeastTheFineGridDpOnSmoothMultiBumpRoutes) { expect_at_least_the_grid_dp(false, 11); }

TEST(RouteTiming, AtLeastTheFineGridDpOnPiecewiseLinearRoutes) { expect_at_least_the_grid_dp(true, 12); }

TEST(RouteTiming, NeverWorseThanAGivenFeasibleSchedule) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < kRoutes; ++k) {
    const RandomRoute r = random_route(rng, k % 2 == 1);
    std::vector<TimedStep> p = r.steps;
    propagate_bounds(p);
    // A random feasible schedule: each start uniform in what is left.
    std::vector<Time> given;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double lo = i == 0 ? p[0].lo : std::max(p[i].lo, given[i - 1] + p[i - 1].sep);
      given.push_back(lo + (p[i].hi - lo) * u(rng));
    }
    ASSERT_TRUE(route_feasible(p, given));
    const RouteTimingResult t = time_route(r.steps, given);
    EXPECT_GE(t.value, t.given_value);
    EXPECT_NEAR(t.given_value, route_value(p, given), 1e-12);
    EXPECT_TRUE(route_feasible(p, t.starts));
    if (!t.improved) {
      EXPECT_EQ(t.starts, given);
    }
  }
}

TEST(RouteTiming, IpoptFailuresFallBackToTheGivenSchedule) {
  std::mt19937_64 rng(5);
  const RandomRoute r = random_route(rng, false);
  const std::vector<Time> given = earliest(r.steps);
  RouteTimingOptions o;
  o.max_iter = 0;  // Ipopt stops before it converges, on every start
  const RouteTimingResult a = time_route(r.steps, given, o);
  EXPECT_TRUE(a.fell_back);
  EXPECT_FALSE(a.improved);
  EXPECT_EQ(a.starts, given);
  EXPECT_EQ(a.failures, a.starts_solved);
  EXPECT_GT(a.starts_solved, 0);
  EXPECT_NE(a.message.find("maximum_iterations_exceeded"), std::string::npos) << a.message;

  RouteTimingOptions nan;
  nan.inject_nan = true;  // every reward evaluates to NaN
  const RouteTimingResult b = time_route(r.steps, given, nan);
  EXPECT_TRUE(b.fell_back);
  EXPECT_EQ(b.starts, given);
  EXPECT_EQ(b.failures, b.starts_solved);
  EXPECT_NE(b.message.find("invalid_number"), std::string::npos) << b.message;

  RouteTimingOptions tight;
  tight.max_cpu_s = 0.0;  // an expired deadline: Ipopt's CPU limit, never a hang
  const RouteTimingResult c = time_route(r.steps, given, tight);
  EXPECT_EQ(c.starts.size(), given.size());
  EXPECT_GE(c.value, c.given_value);
}

TEST(RouteTiming, NothingToDoForConstantRewardsOrInfeasibleWindows) {
  const GaussianSumCurve flat(1.0, {});
  std::vector<TimedStep> s = {{0, 10, 1, &flat}, {0, 10, 0, &flat}};
  const RouteTimingResult a = time_route(s, std::vector<Time>{0.0, 1.0});
  EXPECT_EQ(a.runs, 0);
  EXPECT_EQ(a.message, "constant rewards");
  s = {{5, 6, 10, &flat}, {0, 10, 0, &flat}};  // 5 + 10 > 10
  const RouteTimingResult b = time_route(s, {});
  EXPECT_EQ(b.runs, 0);
  EXPECT_FALSE(b.improved);
}

// Routes timed together (one stacked Ipopt solve) each reach the fine grid
// DP's value, as when timed alone, and are never worse than their given times.
TEST(RouteTiming, RoutesTimedInOneSolveEachReachTheGridDp) {
  std::mt19937_64 rng(21);
  constexpr double kStep = 0.01;
  std::vector<RandomRoute> routes;
  std::vector<std::vector<Time>> given;
  for (int k = 0; k < 12; ++k) {
    routes.push_back(random_route(rng, k % 2 == 1));
    given.push_back(earliest(routes.back().steps));
  }
  std::vector<RouteTimingJob> jobs;
  for (std::size_t k = 0; k < routes.size(); ++k) jobs.push_back({routes[k].steps, given[k]});
  const RouteTimingBatch b = time_routes(jobs);
  ASSERT_EQ(b.routes.size(), routes.size());
  EXPECT_EQ(b.solves, 1);
  for (std::size_t k = 0; k < routes.size(); ++k) {
    std::vector<TimedStep> p = routes[k].steps;
    ASSERT_TRUE(propagate_bounds(p));
    const RouteTimingResult& t = b.routes[k];
    EXPECT_FALSE(t.fell_back) << t.message;
    ASSERT_TRUE(route_feasible(p, t.starts)) << "route " << k;
    EXPECT_GE(t.value, t.given_value);
    const double tol = static_cast<double>(p.size()) * routes[k].lipschitz * kStep + 1e-7;
    EXPECT_GE(t.value, grid_dp(p, kStep).value - tol) << "route " << k;
  }
}

// A reward that evaluates to NaN: its route's solve fails, the others' not.
class NanCurve final : public Curve {
 public:
  double exact(Time t) const override { return t; }
  void smooth(Time, double& v, double& d1, double& d2) const override { v = d1 = d2 = std::nan(""); }
};

TEST(RouteTiming, AFailingRouteOfABatchCostsOnlyItself) {
  const GaussianSumCurve bump(0.0, {{1.0, 20.0, 3.0}});
  const NanCurve nan;
  const std::vector<TimedStep> good = {{0, 60, 5, &bump}, {0, 60, 0, &bump}};
  const std::vector<TimedStep> bad = {{0, 60, 5, &nan}, {0, 60, 0, &bump}};
  const std::vector<Time> given = {0.0, 5.0};
  const std::vector<RouteTimingJob> jobs = {{good, given}, {bad, given}};
  const RouteTimingBatch b = time_routes(jobs);
  ASSERT_EQ(b.routes.size(), 2u);
  // The stacked solve meets the NaN; then every start is solved alone.
  EXPECT_EQ(b.solves, 1 + b.routes[0].starts_solved + b.routes[1].starts_solved);
  EXPECT_TRUE(b.routes[0].improved);
  EXPECT_FALSE(b.routes[0].fell_back);
  EXPECT_NEAR(b.routes[0].starts[0], 17.5, 1e-5);
  EXPECT_TRUE(b.routes[1].fell_back);
  EXPECT_EQ(b.routes[1].failures, b.routes[1].starts_solved);
  EXPECT_EQ(b.routes[1].starts, given);
  EXPECT_NE(b.routes[1].message.find("invalid_number"), std::string::npos) << b.routes[1].message;
}

TEST(RouteTiming, NothingToSolveWhenTheWindowsFixEveryStart) {
  const GaussianSumCurve bump(0.0, {{1.0, 20.0, 3.0}});
  // The windows fix both starts at 10 and 15 (the first ends by 15 - 5).
  const std::vector<TimedStep> s = {{10, 12, 5, &bump}, {15, 15, 0, &bump}};
  const RouteTimingResult a = time_route(s, std::vector<Time>{10.0, 15.0});
  EXPECT_EQ(a.runs, 0);
  EXPECT_FALSE(a.improved);
  EXPECT_NE(a.message.find("no slack"), std::string::npos) << a.message;
  // Windows a rounding error wide (a few 1e-15 minutes) fix them too.
  const std::vector<TimedStep> r = {{10, 10 + 4e-15, 5, &bump}, {15, 15 + 4e-15, 0, &bump}};
  ASSERT_LT(r[0].lo, r[0].hi);
  const RouteTimingResult b = time_route(r, std::vector<Time>{10.0, 15.0});
  EXPECT_EQ(b.runs, 0);
  EXPECT_NE(b.message.find("no slack"), std::string::npos) << b.message;
}

TEST(RouteTiming, ExactAndLimitedMemoryHessiansAgreeOnAOneBumpRoute) {
  const GaussianSumCurve bump(0.0, {{1.0, 20.0, 3.0}});
  const std::vector<TimedStep> s = {{0, 60, 5, &bump}, {0, 60, 0, &bump}};
  RouteTimingOptions lbfgs;
  lbfgs.hessian = Hessian::limited_memory;
  const RouteTimingResult a = time_route(s, std::vector<Time>{0.0, 5.0});
  const RouteTimingResult b = time_route(s, std::vector<Time>{0.0, 5.0}, lbfgs);
  // Two bumps at 20 five minutes apart: symmetric about it, 17.5 and 22.5.
  ASSERT_TRUE(a.improved && b.improved);
  EXPECT_NEAR(a.starts[0], 17.5, 1e-5);
  EXPECT_NEAR(a.starts[1], 22.5, 1e-5);
  EXPECT_NEAR(b.value, a.value, 1e-8);
}

}  // namespace
}  // namespace exsched::timing
