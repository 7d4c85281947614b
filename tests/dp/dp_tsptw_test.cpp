// dp on the TSPTW (every visit required, travel minimised): on random small
// instances over asymmetric matrices without the triangle inequality, with
// service times and windows, it reaches the brute-force minimum over every
// order, proves infeasibility exactly when no order fits, and under a node
// limit reports a bound at most the optimum. Through the pipeline (`exsched
// solve -b dp`) a TSPTW file is solved whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "dp_support.hpp"
#include "exsched/mip/reference.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/registry.hpp"
#include "test_support.hpp"
#include "tsptw_mip.hpp"

namespace exsched::dp {
namespace {

using testing::expect_valid;

constexpr double kNoRoute = std::numeric_limits<double>::infinity();

// n required point visits on sites 1..n, the depot 0; travel 1..20 at random
// (asymmetric), some steps made long so that the triangle inequality fails;
// windows around the times of a random order (width 0..`width`), or, for
// every third seed, drawn blindly (often infeasible).
Problem random_tsptw(std::uint64_t seed, int n, int width) {
  std::mt19937_64 rng(seed);
  auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  Problem p;
  p.name = std::string("tsptw").append(std::to_string(seed));
  for (int s = 0; s <= n; ++s) p.sites.push_back({std::string("s").append(std::to_string(s)), 0.0, 0.0});
  TravelMatrix m(static_cast<std::size_t>(n + 1));
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      if (a != b) m.at(site_id(static_cast<std::size_t>(a)), site_id(static_cast<std::size_t>(b))) = uni(1, 20) + (uni(0, 5) == 0 ? 25 : 0);
  p.travel = std::make_shared<const Travel>(Travel{TravelSpec{}, m});
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<double> when(static_cast<std::size_t>(n));
  double t = 0.0;
  std::size_t at = 0;
  std::vector<double> duration(static_cast<std::size_t>(n));
  for (int j : order) {
    const auto uj = static_cast<std::size_t>(j);
    duration[uj] = uni(0, 3);
    t += m(site_id(at), site_id(uj + 1)) + uni(0, 4);
    when[uj] = t;
    t += duration[uj];
    at = uj + 1;
  }
  const bool blind = seed % 3 == 0;
  const double horizon = t + m(site_id(at), site_id(0)) + 30;
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    Visit v;
    v.name = std::string("c").append(std::to_string(j + 1));
    v.from = v.to = site_id(uj + 1);
    v.duration = duration[uj];
    const double centre = blind ? uni(0, static_cast<int>(horizon)) : when[uj];
    v.window_open = std::max(0.0, centre - uni(0, width));
    v.window_close = centre + uni(0, width);
    v.required = true;
    p.visits.push_back(v);
  }
  p.robots.push_back({"robot", site_id(0), site_id(0), 0.0, horizon});
  p.objectives = {{ObjectiveKind::travel_time, "travel"}};
  return p;
}

// The least travel over every order that fits, by enumeration (+inf: none).
double brute_force_travel(const Problem& p) {
  std::vector<int> order(p.visits.size());
  std::iota(order.begin(), order.end(), 0);
  double best = kNoRoute;
  const Robot& r = p.robots[0];
  do {
    double t = r.t_begin, travel = 0.0;
    SiteId at = r.start;
    bool ok = true;
    for (int j : order) {
      const Visit& v = p.visits[static_cast<std::size_t>(j)];
      travel += p.t(at, v.from);
      const double s = std::max(t + p.t(at, v.from), v.window_open);
      if (s > v.window_close + 1e-9) {
        ok = false;
        break;
      }
      t = s + v.duration;
      at = v.to;
    }
    travel += p.t(at, r.end);
    if (ok && t + p.t(at, r.end) <= r.t_end + 1e-9) best = std::min(best, travel);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

bool each_visit_fits_alone(const Problem& p) {
  try {
    validate(p);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

TEST(DpTsptw, EqualsTheBruteForceMinimumAndProvesInfeasibility) {
  int solved = 0, infeasible = 0;
  for (std::uint64_t seed = 1; seed <= 90; ++seed) {
    const int n = 4 + static_cast<int>(seed % 4);  // 4..7 visits
    const Problem p = random_tsptw(seed, n, seed % 2 ? 6 : 25);
    if (!each_visit_fits_alone(p)) continue;
    SCOPED_TRACE(p.name);
    const double oracle = brute_force_travel(p);
    const Result r = testing::run_dp(p);
    if (oracle == kNoRoute) {
      EXPECT_EQ(r.status, Status::infeasible) << r.message;
      ++infeasible;
      continue;
    }
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    expect_valid(p, r);
    EXPECT_NEAR(r.objective.at(0), oracle, 1e-9);
    ASSERT_TRUE(r.bound.has_value());
    EXPECT_NEAR(*r.bound, oracle, 1e-9);
    ++solved;
  }
  EXPECT_GE(solved, 40);      // the seeds give both kinds, many of each
  EXPECT_GE(infeasible, 5);
}

// The same TSPTW as a MIP (tsptw_mip.hpp), solved by CBC and GLPK: where
// they prove an optimum, dp's equals it, and where they prove
// infeasibility, so does dp. On the random instances above (4 to 7 visits)
// and on generated instances of 20 customers (tsptw-random, windows 20 and
// 40 wide), where dp proves in milliseconds and CBC within its 60 s.
TEST(DpTsptw, EqualsCbcAndGlpkOnTheSameMip) {
  std::vector<Problem> set;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Problem p = random_tsptw(seed + 500, 4 + static_cast<int>(seed % 4), seed % 2 ? 6 : 25);
    if (each_visit_fits_alone(p)) set.push_back(std::move(p));
  }
  const int generated = exsched::testing::kSanitizerBuild ? 1 : 4;
  for (int k = 0; k < generated; ++k) {
    TsptwRandomParams g;
    g.seed = static_cast<std::uint64_t>(k + 1);
    g.visits = 20;
    g.width = k % 2 ? 40.0 : 20.0;
    set.push_back(generate_tsptw_random(g));
  }
  int proven = 0, infeasible = 0, large = 0;
  for (const Problem& p : set) {
    SCOPED_TRACE(p.name);
    const Result r = testing::run_dp(p);
    const testing::TsptwMip m = testing::tsptw_mip(p);
    if (m.empty_window) {
      EXPECT_EQ(r.status, Status::infeasible) << r.message;
      continue;
    }
    mip::ReferenceOptions o;
    o.time_limit_s = 60.0;
    const std::vector<mip::MipResult> refs = {mip::cbc_solve_mip(m.model, o), mip::glpk_solve_mip(m.model, o)};
    for (std::size_t s = 0; s < refs.size(); ++s) {
      const mip::MipResult& ref = refs[s];
      SCOPED_TRACE(s == 0 ? "cbc" : "glpk");
      if (ref.status == mip::MipStatus::infeasible) {
        EXPECT_EQ(r.status, Status::infeasible) << r.message;
        ++infeasible;
      } else if (ref.status == mip::MipStatus::optimal) {
        ASSERT_EQ(r.status, Status::optimal) << r.message;
        EXPECT_NEAR(r.objective.at(0), ref.objective, 1e-6);
        ++proven;
        large += p.visits.size() >= 20;
      } else if (ref.has_solution && r.status == Status::optimal) {
        EXPECT_LE(r.objective.at(0), ref.objective + 1e-6) << "an incumbent beats dp's optimum";
      }
    }
  }
  // (Release: 34 instances, 64 of the 68 reference solves prove an optimum, 4 infeasibility.)
  EXPECT_GE(proven, 50) << "the references must prove most of the set";
  EXPECT_GE(infeasible, 4);
  EXPECT_EQ(large, 2 * generated) << "CBC and GLPK must prove the 20-customer instances";
}

TEST(DpTsptw, ANodeLimitGivesABoundAtMostTheOptimum) {
  int limited = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Problem p = random_tsptw(seed * 7 + 1, 7, 25);
    if (!each_visit_fits_alone(p)) continue;
    const double oracle = brute_force_travel(p);
    if (oracle == kNoRoute) continue;
    SCOPED_TRACE(p.name);
    const Result r = testing::run_dp(p, {}, 60.0, 1, 20);
    if (r.status == Status::optimal) continue;  // solved within 20 extensions
    ++limited;
    EXPECT_EQ(r.status, Status::node_limit) << r.message;
    if (r.bound) {
      EXPECT_LE(*r.bound, oracle + 1e-9);
    }
    if (has_schedule(r)) {
      expect_valid(p, r);
      EXPECT_GE(r.objective.at(0), oracle - 1e-9);
    }
  }
  EXPECT_GE(limited, 10);
}

// The TSPTW search's setup (shortest paths between the sites, O(sites^3))
// watches the clock: with a limit spent before it starts, even an instance
// solved in a few extensions ends with time_limit, not optimal.
TEST(DpTsptw, ALimitSpentBeforeTheSetupEndsWithTimeLimit) {
  int tried = 0;
  for (std::uint64_t seed = 1; seed <= 30 && tried < 5; ++seed) {
    const Problem p = random_tsptw(seed * 7 + 1, 7, 25);
    if (!each_visit_fits_alone(p) || brute_force_travel(p) == kNoRoute) continue;
    ++tried;
    SCOPED_TRACE(p.name);
    ASSERT_EQ(testing::run_dp(p).status, Status::optimal);
    const Result r = testing::run_dp(p, {}, 1e-9);
    EXPECT_EQ(r.status, Status::time_limit) << r.message;
    EXPECT_EQ(r.stats.at("labels_created"), 0.0);
  }
  EXPECT_EQ(tried, 5);
}

TEST(DpTsptw, TheBackendSolvesATsptwFileWholeThroughThePipeline) {
  const Problem p = read_problem(exsched::testing::source_path("tests/data/good/tiny.tsptw").string());
  const double oracle = brute_force_travel(p);
  auto solver = make_solver("dp");
  ASSERT_TRUE(solver->supports(p).ok) << solver->supports(p).reason;
  const Result r = solver->solve(p, {});
  ASSERT_EQ(r.status, Status::optimal) << r.message;
  expect_valid(p, r);
  EXPECT_NEAR(r.objective.at(0), oracle, 1e-9);
  // A problem with requests that is not a TSPTW stays unsupported, saying why.
  Problem mixed = p;
  mixed.objectives.insert(mixed.objectives.begin(), {ObjectiveKind::total_reward, "reward"});
  const Support s = make_gap_solver("dp")->supports(mixed);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.reason.find("travel_time"), std::string::npos) << s.reason;
}

}  // namespace
}  // namespace exsched::dp
