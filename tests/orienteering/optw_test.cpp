// Every OPTW file of ../shared/instances/optw: `ils` and `sails` (short time
// limits) give checker-valid schedules whose objective is the checker's, and
// on average more prize than hill-climbing.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "exsched/orienteering/insertion.hpp"
#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/solvers/registry.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

std::vector<std::filesystem::path> optw_files(const std::filesystem::path& data) {
  std::vector<std::filesystem::path> files;
  for (const char* set : {"solomon", "cordeau"})
    for (const auto& e : std::filesystem::directory_iterator(data / "optw" / set))
      if (e.path().extension() == ".txt") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

double solve_valid(const std::string& backend, const Problem& p, double time_limit, const std::string& file) {
  SolveOptions o;
  o.time_limit_s = time_limit;
  const Result r = make_gap_solver(backend)->solve(p, o);
  EXPECT_TRUE(has_schedule(r)) << backend << " on " << file << ": " << to_string(r.status) << " " << r.message;
  if (!has_schedule(r)) return 0.0;
  EXPECT_LT(r.wall_time_s, time_limit + 0.25) << backend << " on " << file;
  const CheckReport rep = check(p, r.schedule);
  EXPECT_TRUE(rep.valid()) << backend << " on " << file << ": " << rep.violations.front().message;
  EXPECT_NEAR(rep.objective.at(0), r.objective.at(0), 1e-9) << backend << " on " << file;
  return rep.objective.at(0);
}

TEST(OptwFiles, IlsAndSailsAreValidAndBeatHillClimbingOnAverage) {
  EXSCHED_REQUIRE_DATA(data);
  const auto files = optw_files(data);
  ASSERT_EQ(files.size(), 39u);
  double hc = 0, ils = 0, sails = 0;
  for (const auto& f : files) {
    const Problem p = read_problem(f.string());
    // Point visits only: no chains, so `ils`'s chain insertion changes nothing here.
    EXPECT_TRUE(orienteering::Chains(orienteering::GapData(p), 4).empty()) << f.filename().string();
    hc += solve_valid("hill-climb", p, 10.0, f.filename().string());
    ils += solve_valid("ils", p, 0.3, f.filename().string());
    sails += solve_valid("sails", p, 0.15, f.filename().string());
  }
  const double n = static_cast<double>(files.size());
  RecordProperty("mean_prize_hill_climb", std::to_string(hc / n));
  RecordProperty("mean_prize_ils", std::to_string(ils / n));
  RecordProperty("mean_prize_sails", std::to_string(sails / n));
  EXPECT_GT(ils / n, hc / n);
  EXPECT_GT(sails / n, hc / n);
}

}  // namespace
}  // namespace exsched
