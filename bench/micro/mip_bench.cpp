// Latency of the exact stack's hot paths: one LP solve (the root relaxation
// of a gap orienteering model, cold and warm after a bound change) and one
// request-scheduling call (the order search against the request MIP by our
// branch-and-bound, CBC and GLPK) on the restricted requests of office
// intervals. results/latency/README.md has the command and the figures.
#include <benchmark/benchmark.h>

#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "exsched/mip/lp_solver.hpp"
#include "exsched/mip/reference.hpp"
#include "exsched/mip/request_scheduler.hpp"
#include "exsched/problem/generators.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"

namespace {

using namespace exsched;

// Root LP of the big-M gap model of a random OPTW instance with `visits`
// visits (arg 0); arg 1: the basis LU, 0 automatic, 1 dense (Eigen), 2 sparse (KLU).
void BM_LpGapRootCold(benchmark::State& state) {
  OptwRandomParams rp;
  rp.visits = static_cast<int>(state.range(0));
  const Problem p = generate_optw_random(rp);
  const mip::GapModel model(p);
  mip::LpOptions lo;
  lo.factor = state.range(1) == 1 ? mip::FactorKind::dense
              : state.range(1) == 2 ? mip::FactorKind::sparse
                                    : mip::FactorKind::automatic;
  std::int64_t iterations = 0;
  for (auto _ : state) {
    mip::LpSolver lp(model.mip().lp, lo);
    benchmark::DoNotOptimize(lp.solve());
    iterations += lp.last_iterations();
  }
  state.counters["rows"] = model.mip().lp.num_rows();
  state.counters["cols"] = model.mip().lp.num_cols();
  state.counters["iterations"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LpGapRootCold)
    ->ArgNames({"visits", "factor"})
    ->Args({20, 0})->Args({50, 0})->Args({100, 0})
    ->Args({20, 1})->Args({20, 2})  // dense LU on 1186 rows takes seconds: only the small model
    ->Unit(benchmark::kMicrosecond);

// The same LPs by GLPK's primal simplex (glp_simplex, presolve off), for scale.
void BM_LpGapRootGlpk(benchmark::State& state) {
  OptwRandomParams rp;
  rp.visits = static_cast<int>(state.range(0));
  const Problem p = generate_optw_random(rp);
  const mip::GapModel model(p);
  for (auto _ : state) benchmark::DoNotOptimize(mip::glpk_solve_lp(model.mip().lp).objective);
}
BENCHMARK(BM_LpGapRootGlpk)->ArgName("visits")->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

// The same LP re-solved from its optimal basis after fixing one visit
// variable to 0 and back (what a branch-and-bound child does).
void BM_LpGapRootWarm(benchmark::State& state) {
  OptwRandomParams rp;
  rp.visits = static_cast<int>(state.range(0));
  const Problem p = generate_optw_random(rp);
  const mip::GapModel model(p);
  mip::LpSolver lp(model.mip().lp);
  lp.solve();
  const auto& nodes = model.nodes();
  std::size_t k = 0;
  for (auto _ : state) {
    if (nodes.empty()) break;
    const int y = nodes[k++ % nodes.size()].y_col;
    lp.set_col_bounds(y, 0.0, 0.0);
    benchmark::DoNotOptimize(lp.solve());
    lp.set_col_bounds(y, 0.0, 1.0);
    benchmark::DoNotOptimize(lp.solve());
  }
}
BENCHMARK(BM_LpGapRootWarm)->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

struct RequestSet {
  Problem problem;
  std::vector<TimedVisit> windows;
};

// The restricted request windows (Eqs. 1-2) of 20 office intervals.
const std::vector<RequestSet>& office_requests() {
  static const std::vector<RequestSet> sets = [] {
    std::vector<RequestSet> out;
    for (std::uint64_t s = 1; s <= 20; ++s) {
      OfficeParams op;
      op.seed = s;
      Problem p = generate_office(op);
      RestrictedRequests rr = restrict_requests(p, {}, {});
      if (rr.status == Status::optimal) out.push_back({std::move(p), std::move(rr.windows)});
    }
    return out;
  }();
  return sets;
}

// Round robin over the office request sets; arg 0: order search, 1: our
// branch-and-bound, 2: CBC, 3: GLPK (all on the same request MIP but 0).
void BM_RequestScheduling(benchmark::State& state) {
  const auto& sets = office_requests();
  std::size_t k = 0;
  for (auto _ : state) {
    const RequestSet& rs = sets[k++ % sets.size()];
    EarliestResult r;
    switch (state.range(0)) {
      case 0: r = schedule_earliest(rs.problem, rs.windows); break;
      case 1: r = schedule_earliest_mip(rs.problem, rs.windows, {}, MipEngine::ours); break;
      case 2: r = schedule_earliest_mip(rs.problem, rs.windows, {}, MipEngine::cbc); break;
      default: r = schedule_earliest_mip(rs.problem, rs.windows, {}, MipEngine::glpk); break;
    }
    benchmark::DoNotOptimize(r.start_sum);
  }
  state.SetLabel(state.range(0) == 0 ? "order search" : state.range(0) == 1 ? "mip" : state.range(0) == 2 ? "cbc" : "glpk");
}
BENCHMARK(BM_RequestScheduling)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace
