// The LP layer against GLPK's simplex on seeded random LPs of mixed shape,
// size and flavour (general, degenerate, infeasible, unbounded, boxed).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "exsched/mip/lp_solver.hpp"
#include "exsched/mip/reference.hpp"
#include "random_lp.hpp"

namespace exsched::mip {
namespace {

using testing::LpFlavour;
using testing::random_lp;

using testing::close_rel;

LpStatus expected_status(const MipResult& g) {
  switch (g.status) {
    case MipStatus::optimal: return LpStatus::optimal;
    case MipStatus::infeasible: return LpStatus::infeasible;
    case MipStatus::unbounded: return LpStatus::unbounded;
    default: return LpStatus::numerical_error;
  }
}

struct Case {
  int m, n;
  double density;
  LpFlavour flavour;
  FactorKind factor = FactorKind::automatic;
};

Case make_case(int k) {
  std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(k));
  auto pick = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  const LpFlavour flavours[] = {LpFlavour::general, LpFlavour::degenerate, LpFlavour::infeasible,
                                LpFlavour::unbounded, LpFlavour::boxed};
  Case c{};
  c.flavour = flavours[(k + k / 10) % 5];
  if (k % 10 < 7) {  // small: dense LU
    c.m = pick(1, 40);
    c.n = pick(1, 50);
    c.density = std::uniform_real_distribution<double>(0.1, 0.6)(rng);
  } else if (k % 10 < 9) {  // medium
    c.m = pick(40, 150);
    c.n = pick(30, 200);
    c.density = std::uniform_real_distribution<double>(0.03, 0.15)(rng);
  } else {  // large and sparse: KLU
    c.m = pick(220, 400);
    c.n = pick(200, 500);
    c.density = std::uniform_real_distribution<double>(0.01, 0.03)(rng);
  }
  return c;
}

// 250 LPs; every fifth flavour, one in ten large enough for the sparse LU.
TEST(LpRandom, AgreesWithGlpkOn250SeededLps) {
  std::map<LpStatus, int> seen;
  int sparse = 0;
  for (int k = 0; k < 250; ++k) {
    const Case c = make_case(k);
    const LpModel lp = random_lp(static_cast<std::uint64_t>(k), c.m, c.n, c.density, c.flavour);
    const MipResult ref = glpk_solve_lp(lp);
    ASSERT_NE(ref.status, MipStatus::error) << "GLPK failed on case " << k;
    LpSolver solver(lp);
    const LpStatus st = solver.solve();
    SCOPED_TRACE(std::string("case ").append(std::to_string(k)) + std::string(" m=").append(std::to_string(lp.num_rows())) +
                 std::string(" n=").append(std::to_string(lp.num_cols())) + std::string(" flavour ").append(std::to_string(static_cast<int>(c.flavour))));
    ASSERT_EQ(to_string(st), std::string(to_string(expected_status(ref))));
    ++seen[st];
    if (lp.num_rows() >= 200) ++sparse;
    if (st == LpStatus::optimal) {
      EXPECT_TRUE(close_rel(solver.objective(), ref.objective)) << solver.objective() << " vs GLPK " << ref.objective;
      std::vector<double> x(solver.x().begin(), solver.x().end());
      EXPECT_LE(lp.max_violation(x), 1e-6);
      EXPECT_TRUE(close_rel(lp.objective(x), solver.objective()));
    }
  }
  // The mix really covers every outcome and both factorisations.
  EXPECT_GE(seen[LpStatus::optimal], 60);
  EXPECT_GE(seen[LpStatus::infeasible], 30);
  EXPECT_GE(seen[LpStatus::unbounded], 30);
  EXPECT_GE(sparse, 20);
}

// The same LPs with each factorisation forced and very frequent refactoring
// (eta file of 1 and of 3 updates) give the same answers.
TEST(LpRandom, FactorisationChoiceDoesNotChangeAnswers) {
  for (int k = 0; k < 60; ++k) {
    Case c = make_case(k * 7 + 3);
    // Dense LU at every third update is cubic: keep these below 120 rows.
    c.m = std::min(c.m, 120);
    const LpModel lp = random_lp(static_cast<std::uint64_t>(5000 + k), c.m, c.n, c.density, c.flavour);
    LpOptions a;
    a.factor = FactorKind::dense;
    a.refactor_interval = 3;
    LpOptions b;
    b.factor = FactorKind::sparse;
    b.refactor_interval = 1;
    LpSolver sa(lp, a), sb(lp, b);
    const LpStatus ra = sa.solve(), rb = sb.solve();
    SCOPED_TRACE(std::string("case ").append(std::to_string(k)));
    ASSERT_EQ(to_string(ra), std::string(to_string(rb)));
    if (ra == LpStatus::optimal) {
      EXPECT_TRUE(close_rel(sa.objective(), sb.objective()));
    }
  }
}

TEST(LpRandom, IterationAndTimeLimitsAreReported) {
  const LpModel lp = random_lp(77, 150, 200, 0.1, LpFlavour::boxed);
  LpOptions o;
  o.iteration_limit = 3;
  LpSolver s(lp, o);
  EXPECT_EQ(s.solve(), LpStatus::iteration_limit);
  EXPECT_LE(s.last_iterations(), 3);
  LpSolver t(lp);
  EXPECT_EQ(t.solve(0.0), LpStatus::time_limit);
  // And the stopped solver finishes from where it stopped.
  EXPECT_EQ(t.solve(), LpStatus::optimal);
  EXPECT_TRUE(close_rel(t.objective(), glpk_solve_lp(lp).objective));
}

}  // namespace
}  // namespace exsched::mip
