// The shared OPTW files (skipped when ../shared/instances is absent): the
// small ones that `mip` proves within the test budget reach their value in
// known.csv; a hard one stopped early keeps a valid incumbent and a bound
// on the right side of the known optimum.
#include <gtest/gtest.h>

#include <vector>

#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"
#include "exsched/solvers/registry.hpp"
#include "test_support.hpp"

namespace exsched {
namespace {

Result solve(const Problem& p, const std::string& backend, double limit, const std::string& formulation = "auto") {
  SolveOptions o;
  o.time_limit_s = limit;
  o.params["formulation"] = formulation;
  return make_gap_solver(backend)->solve(p, o);
}

struct Known {
  const char* file;
  double value;  // known.csv, proven optimal there
  const char* formulation = "auto";
};

// c101 takes seconds in Release and minutes under AddressSanitizer, so
// the sanitizer build proves r101 only. c105 is proven with the time-flow
// formulation (about 9 s in Release; big-M does not prove it in 60 s).
#if defined(EXSCHED_TEST_SANITIZED)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

TEST(OptwFiles, MipProvesTheKnownOptimum) {
  EXSCHED_REQUIRE_DATA(data);
  std::vector<Known> files = {{"solomon/r101.txt", 198}};
  if (!kSanitized) {
    files.push_back({"solomon/c101.txt", 320});
    files.push_back({"solomon/c105.txt", 340, "time-flow"});
  }
  for (const Known& k : files) {
    const Problem p = read_problem((data / "optw" / k.file).string());
    const Result r = solve(p, "mip", 300.0, k.formulation);
    SCOPED_TRACE(k.file);
    ASSERT_EQ(r.status, Status::optimal) << r.message;
    const CheckReport rep = check(p, r.schedule);
    ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
    EXPECT_NEAR(rep.objective.at(0), k.value, 1e-9);
    ASSERT_TRUE(r.bound.has_value());
    EXPECT_NEAR(*r.bound, k.value, 1e-9);
  }
}

TEST(OptwFiles, StoppedRunKeepsAValidIncumbentAndAValidBound) {
  EXSCHED_REQUIRE_DATA(data);
  const Problem p = read_problem((data / "optw" / "solomon" / "rc101.txt").string());
  const double known = 219;  // proven optimal in known.csv
  for (const char* b : {"mip", "cbc", "glpk"}) {
    const Result r = solve(p, b, 2.0);
    SCOPED_TRACE(b);
    ASSERT_EQ(r.status, Status::time_limit) << r.message;
    const CheckReport rep = check(p, r.schedule);
    ASSERT_TRUE(rep.valid()) << rep.violations.front().message;
    EXPECT_LE(rep.objective.at(0), known + 1e-9);
    if (r.bound) {
      EXPECT_GE(*r.bound, known - 1e-9);
    }
    EXPECT_LT(r.wall_time_s, 4.0);
  }
  // Ours always has its bound.
  EXPECT_TRUE(solve(p, "mip", 1.0).bound.has_value());
}

}  // namespace
}  // namespace exsched
