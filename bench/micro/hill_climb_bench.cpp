// Latency of Algorithm 1 on one gap and of a whole office interval through the
// Section 5 pipeline (targets: <= 5 us per paper-scale gap, <= 1 ms per interval).
#include <benchmark/benchmark.h>

#include <vector>

#include "exsched/problem/generators.hpp"
#include "exsched/solvers/hill_climb/hill_climb.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/registry.hpp"
#include "synthetic_gap.hpp"

namespace {

using namespace exsched;

constexpr std::uint64_t kOfficeSeeds = 20;

std::vector<Problem> office_intervals() {
  std::vector<Problem> out;
  for (std::uint64_t s = 1; s <= kOfficeSeeds; ++s) {
    OfficeParams op;
    op.seed = s;
    out.push_back(generate_office(op));
  }
  return out;
}

// Paper-scale gaps: every gap of each office interval exactly as the pipeline
// builds them (requests restricted and scheduled, gaps in time order, each
// offered the tasks that earlier gaps left), about 60 tasks in the building.
std::vector<Problem> office_gaps() {
  std::vector<Problem> out;
  const GapFill by_hill_climb = [](const GapProblem& gp) {
    std::vector<VisitId> taken;
    const HillClimbOutcome climbed = hill_climb(gp.problem);  // named: a temporary's routes[0] would dangle
    for (const auto& sv : climbed.routes[0].visits) taken.push_back(gp.parent[idx(sv.visit)]);
    return taken;
  };
  for (const Problem& p : office_intervals())
    for (GapProblem& gp : interval_gaps(p, by_hill_climb).problems) out.push_back(std::move(gp.problem));
  return out;
}

// The whole 30-minute interval as one gap (the requests left out): all 60
// tasks over 30 minutes, the longest hill-climb an office interval can ask for.
std::vector<Problem> office_whole_intervals() {
  std::vector<Problem> out;
  for (const Problem& p : office_intervals()) {
    const Robot& rb = p.robots[0];
    out.push_back(make_gap_problem(p, Gap{rb.start, rb.t_begin, rb.end, rb.t_end}, UsedVisits(p)).problem);
  }
  return out;
}

void run_gaps(benchmark::State& state, const std::vector<Problem>& gaps) {
  std::size_t i = 0;
  double tasks = 0, scheduled = 0, reward = 0, runs = 0;
  for (auto _ : state) {
    const Problem& g = gaps[i++ % gaps.size()];
    HillClimbOutcome out = hill_climb(g);
    benchmark::DoNotOptimize(out);
    tasks += static_cast<double>(g.visits.size());
    scheduled += static_cast<double>(out.routes[0].visits.size());
    reward += out.reward;
    ++runs;
  }
  state.counters["tasks"] = tasks / runs;
  state.counters["scheduled"] = scheduled / runs;
  state.counters["reward"] = reward / runs;
}

void BM_HillClimbOfficeGap(benchmark::State& state) {
  static const std::vector<Problem> gaps = office_gaps();
  run_gaps(state, gaps);
}
BENCHMARK(BM_HillClimbOfficeGap);

void BM_HillClimbOfficeWholeInterval(benchmark::State& state) {
  static const std::vector<Problem> gaps = office_whole_intervals();
  run_gaps(state, gaps);
}
BENCHMARK(BM_HillClimbOfficeWholeInterval);

void BM_HillClimbSynthetic(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<Problem> gaps = {bench::synthetic_gap(n, 30.0, 1)};
  run_gaps(state, gaps);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_HillClimbSynthetic)->RangeMultiplier(10)->Range(10, 10000)->Complexity();

// The whole pipeline on one office interval: Eq. 1/2 restriction, exact
// request scheduling, every gap built and solved, the merge.
void BM_PipelineOfficeInterval(benchmark::State& state) {
  static const std::vector<Problem> intervals = office_intervals();
  auto solver = make_solver("hill-climb");
  std::size_t i = 0;
  double tasks = 0, reward = 0, f = 0, runs = 0;
  for (auto _ : state) {
    const Problem& p = intervals[i++ % intervals.size()];
    Result r = solver->solve(p, {});
    benchmark::DoNotOptimize(r);
    tasks += r.stats["tasks"];
    reward += r.objective.empty() ? 0.0 : r.objective.back();
    f += r.stats["f"];
    ++runs;
  }
  state.counters["tasks"] = tasks / runs;
  state.counters["reward"] = reward / runs;
  state.counters["f"] = f / runs;
}
BENCHMARK(BM_PipelineOfficeInterval)->Unit(benchmark::kMicrosecond);

// Its first two steps alone, for the breakdown.
void BM_RequestRestrictionAndScheduling(benchmark::State& state) {
  static const std::vector<Problem> intervals = office_intervals();
  std::size_t i = 0;
  for (auto _ : state) {
    const Problem& p = intervals[i++ % intervals.size()];
    const RestrictedRequests rr = restrict_requests(p, {}, {});
    EarliestResult er = schedule_earliest(p, rr.windows);
    benchmark::DoNotOptimize(er);
  }
}
BENCHMARK(BM_RequestRestrictionAndScheduling)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
