// Latency of route timing by Ipopt on a whole office interval: the requests'
// route and every gap's tour, with rewards that vary in time (a learner that
// has seen 400 observations). Target: at most 5 ms per interval.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "exsched/problem/office/interval_problem.hpp"
#include "exsched/problem/office/requests.hpp"
#include "exsched/solvers/hill_climb/hill_climb.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/timing/retime.hpp"

namespace {

using namespace exsched;

struct TimedInterval {
  std::unique_ptr<office::Learner> learner;  // the rewards point into the problem, not here
  Problem problem;
  Route requests;                 // as the pipeline schedules them (earliest)
  std::vector<Problem> gaps;      // every gap, as the pipeline builds it
  std::vector<Route> tours;       // hill-climb's tour of each
};

// Seeds 1..20: a random truth, 400 random observations, one interval's
// requests; the gaps filled by Algorithm 1 as the pipeline would.
const std::vector<TimedInterval>& intervals() {
  static const std::vector<TimedInterval> built = [] {
    std::vector<TimedInterval> out;
    const office::Building& b = office::default_building();
    const std::size_t doors = b.doors().size();
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      TimedInterval ti;
      std::mt19937_64 rng(seed);
      const office::Truth truth = office::Truth::draw(doors, rng);
      ti.learner = std::make_unique<office::Learner>(doors, 30);
      std::uniform_int_distribution<std::size_t> door(0, doors - 1);
      std::uniform_real_distribution<double> minute(0.0, 30.0);
      for (int k = 0; k < 400; ++k) {
        const office::DoorId d = office::door_id(door(rng));
        const double t = minute(rng);
        ti.learner->observe(d, t, truth.observe(d, t, rng));
      }
      office::IntervalSpec spec;
      spec.requests = office::draw_feasible_requests(b, rng, {}, b.home(), b.home());
      spec.request_model = ti.learner.get();
      spec.learner = ti.learner.get();
      ti.problem = office::make_interval_problem(b, spec);
      std::vector<Route> tours;
      const GapFill fill = [&tours](const GapProblem& gp) {
        tours.push_back(hill_climb(gp.problem).routes[0]);
        std::vector<VisitId> taken;
        for (const auto& sv : tours.back().visits) taken.push_back(gp.parent[idx(sv.visit)]);
        return taken;
      };
      IntervalGaps ig = interval_gaps(ti.problem, fill);
      ti.requests.visits = ig.requests;
      for (std::size_t k = 0; k < ig.problems.size(); ++k)
        if (k < tours.size() && !tours[k].visits.empty()) {
          ti.gaps.push_back(std::move(ig.problems[k].problem));
          ti.tours.push_back(tours[k]);
        }
      out.push_back(std::move(ti));
    }
    return out;
  }();
  return built;
}

double stat(const std::map<std::string, double>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? 0.0 : it->second;
}

// As the pipeline calls the retimer: the requests' route, then every gap's
// tour in one call. Arg 0: exact Hessian; 1: limited-memory (L-BFGS).
void BM_RouteTimingOfficeInterval(benchmark::State& state) {
  timing::RetimeSettings settings;
  settings.timing.hessian = state.range(0) == 0 ? timing::Hessian::exact : timing::Hessian::limited_memory;
  const auto& all = intervals();
  std::vector<std::vector<RetimeJob>> gap_jobs;
  for (const TimedInterval& ti : all) {
    std::vector<RetimeJob>& jobs = gap_jobs.emplace_back();
    for (std::size_t k = 0; k < ti.gaps.size(); ++k) jobs.push_back({&ti.gaps[k], &ti.tours[k], {}});
  }
  std::size_t i = 0;
  double routes = 0, runs = 0, iterations = 0, replaced = 0, gain = 0, failures = 0, n = 0;
  for (auto _ : state) {
    const std::size_t at = i++ % all.size();
    const TimedInterval& ti = all[at];
    const RetimeOutcome r = timing::retime_route(ti.problem, ti.requests, {}, settings);
    const RetimeBatch b = timing::retime_routes(gap_jobs[at], settings);
    double g = r.gain, rep = r.replaced ? 1 : 0, fails = r.fell_back ? 1 : 0;
    for (const RetimeOutcome& o : b.routes) {
      g += o.gain;
      rep += o.replaced ? 1 : 0;
      fails += o.fell_back ? 1 : 0;
    }
    routes += 1.0 + static_cast<double>(ti.gaps.size());
    runs += stat(r.stats, "retime_runs") + stat(b.stats, "retime_runs");
    iterations += stat(r.stats, "retime_iterations") + stat(b.stats, "retime_iterations");
    replaced += rep, gain += g, failures += fails, ++n;
  }
  state.counters["routes"] = routes / n;
  state.counters["ipopt_runs"] = runs / n;
  state.counters["ipopt_iterations"] = iterations / n;
  state.counters["replaced"] = replaced / n;
  state.counters["fell_back"] = failures / n;
  state.counters["gain"] = gain / n;
}
BENCHMARK(BM_RouteTimingOfficeInterval)->ArgName("lbfgs")->Arg(0)->Arg(1)->Iterations(60)->Unit(benchmark::kMillisecond);

}  // namespace
