// `ils` and `sails` on Team OPTW (with_robots): checker-valid schedules with one
// route per robot for m = 1..4 on small optw-random instances and pr01, the
// objective the checker computes, and the same seed giving the same schedule
// for m = 2 (iteration limit, so the clock plays no part).
#include <gtest/gtest.h>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/registry.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

std::vector<Problem> one_robot_cases() {
  std::vector<Problem> out;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    OptwRandomParams o;
    o.seed = seed;
    o.visits = 30;
    o.window_width = seed == 1 ? 100 : 300;
    o.budget = 200;
    out.push_back(generate_optw_random(o));
  }
  if (const auto data = testing::data_dir()) {
    const auto pr01 = *data / "optw" / "cordeau" / "pr01.txt";
    if (std::filesystem::exists(pr01)) out.push_back(read_problem(pr01.string()));
  }
  return out;
}

// Short runs: at most 60 iterations.
SolveOptions limited(std::uint64_t seed) {
  SolveOptions o;
  o.seed = seed;
  o.node_limit = 60;
  return o;
}

class TeamBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(TeamBackend, ValidOnOneToFourRobots) {
  for (const Problem& base : one_robot_cases()) {
    double previous = 0.0;
    for (std::size_t m = 1; m <= 4; ++m) {
      const Problem p = with_robots(base, m);
      const Result r = make_gap_solver(GetParam())->solve(p, limited(1));
      const std::string where = p.name + " m=" + std::to_string(m);
      ASSERT_TRUE(has_schedule(r)) << where << ": " << to_string(r.status) << " " << r.message;
      ASSERT_EQ(r.schedule.routes.size(), m) << where;
      const CheckReport rep = check(p, r.schedule);
      ASSERT_TRUE(rep.valid()) << where << ": " << rep.violations.front().message;
      EXPECT_NEAR(rep.objective[0], r.objective[0], 1e-9) << where;
      // A robot more is never worse here (the search starts from the greedy insertion into every tour).
      EXPECT_GE(r.objective[0], previous) << where;
      previous = r.objective[0];
    }
  }
}

TEST_P(TeamBackend, SameSeedSameScheduleForTwoRobots) {
  for (const Problem& base : one_robot_cases()) {
    const Problem p = with_robots(base, 2);
    for (std::uint64_t seed : {1u, 7u}) {
      const Result a = make_gap_solver(GetParam())->solve(p, limited(seed));
      const Result b = make_gap_solver(GetParam())->solve(p, limited(seed));
      EXPECT_EQ(a.schedule, b.schedule) << p.name << " seed " << seed;
      EXPECT_EQ(a.objective, b.objective);
      EXPECT_EQ(a.stats.at("iterations"), b.stats.at("iterations"));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Heuristics, TeamBackend, ::testing::Values("ils", "sails"));

}  // namespace
}  // namespace exsched
