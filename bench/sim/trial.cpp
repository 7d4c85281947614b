// One algorithm through one trial (Section 6.1, 6.3): plan, check, execute,
// learn, measure, interval after interval.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "exsched/problem/check.hpp"
#include "exsched/problem/office/interval_problem.hpp"
#include "exsched/problem/office/seeded_random.hpp"
#include "exsched/sim/execute.hpp"
#include "exsched/sim/seeds.hpp"
#include "exsched/sim/simulate.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched::sim {

void validate(const SimulationConfig& c) {
  if (c.algorithms.empty()) throw InputError("--algorithms: no algorithm given");
  if (c.trials < 1) throw InputError("--trials: must be at least 1, got " + std::to_string(c.trials));
  if (c.intervals < 1)
    throw InputError("--intervals: must be at least 1, got " + std::to_string(c.intervals));
  if (c.threads < 1) throw InputError("--threads: must be at least 1, got " + std::to_string(c.threads));
  if (c.test_every < 1)
    throw InputError("--test-every: must be at least 1, got " + std::to_string(c.test_every));
  if (c.test_requests < 1)
    throw InputError("--test-requests: must be at least 1, got " + std::to_string(c.test_requests));
  if (!(c.time_limit_s > 0.0)) throw InputError("--time-limit: must be positive");
  office::validate(c.requests);
  if (c.requests.length != std::floor(c.requests.length))
    throw InputError("requests.length: the interval must be a whole number of minutes (the learner's grid)");
  if (c.request_timing != "earliest" && c.request_timing != "ipopt")
    throw InputError("--request-timing: must be earliest or ipopt, got '" + c.request_timing + "'");
  if (c.robots < 1 || c.robots > static_cast<int>(kMaxRobots))
    throw InputError("--robots: must be in 1.." + std::to_string(kMaxRobots) + ", got " + std::to_string(c.robots));
  if (c.params.count("request-timing") && c.request_timing != "earliest")
    throw InputError("--opt: request-timing is given by --request-timing too; give one of them");
  std::map<std::string, bool> used;
  for (const auto& [k, v] : c.params) used[k] = false;
  for (const Algorithm& a : c.algorithms) {
    const std::unique_ptr<Solver> s = make_solver(a.backend);
    const std::vector<OptionSpec> specs = s->options();
    Params mine;
    for (const auto& kv : c.params)
      if (std::any_of(specs.begin(), specs.end(), [&kv](const OptionSpec& o) { return o.name == kv.first; }))
        mine[kv.first] = kv.second, used[kv.first] = true;
    validate_params(a.backend, specs, mine);  // a bad value, named
  }
  for (const auto& [k, u] : used)
    if (!u) throw InputError("--opt: no algorithm's backend has the option '" + k + "'");
}

namespace {

// Every interval is the same 30 minutes of a day (docs/office.md): minute 0
// of the interval is problem time 0. The code still subtracts kT0 wherever a
// problem time meets a model, so that another choice stays correct.
constexpr Time kT0 = 0.0;

}  // namespace

std::vector<IntervalRecord> run_trial(const SimulationConfig& c, int trial, std::size_t algorithm) {
  const Algorithm& alg = c.algorithms.at(algorithm);
  const office::Building& b = office::default_building();
  const std::size_t doors = b.doors().size();
  const int minutes = static_cast<int>(c.requests.length);

  std::mt19937_64 truth_rng(stream_seed(c.seed, trial, Stream::truth));
  const office::Truth truth = c.door_model ? *c.door_model : office::Truth::draw(c.truth, doors, truth_rng);
  // The robot's store of observations and its model (c.learner). `no-learning`
  // keeps a kernel store too, only to count the doors it passed (Figure 8);
  // its model is the constant 0.5.
  const std::unique_ptr<office::DoorLearner> learner =
      office::make_learner(alg.learns ? c.learner : office::LearnerKind::kernel, doors, minutes);
  const office::ConstantModel half(doors, 0.5);
  const office::DoorOpenModel& model = alg.learns ? static_cast<const office::DoorOpenModel&>(*learner) : half;
  const double constant_error = office::mean_abs_error(half, truth, minutes);

  std::unique_ptr<Solver> solver = make_solver(alg.backend);
  SolveOptions opt;
  opt.time_limit_s = c.time_limit_s;
  opt.log_level = LogLevel::quiet;
  for (const OptionSpec& o : solver->options()) {  // the pipeline's option; `random` has none
    if (o.name == "request-timing" && c.request_timing != "earliest") opt.params["request-timing"] = c.request_timing;
    if (auto it = c.params.find(o.name); it != c.params.end()) opt.params[o.name] = it->second;
  }

  office::RequestDrawParams test_params = c.requests;
  test_params.count = c.test_requests;

  std::vector<IntervalRecord> out;
  out.reserve(static_cast<std::size_t>(c.intervals));
  for (int k = 0; k < c.intervals; ++k) {
    IntervalRecord rec;
    rec.trial = trial;
    rec.algorithm = algorithm;
    rec.interval = k + 1;

    // The interval's world: requests, then the problem the robot plans with
    // its own model (Eq. 4 or 0.5) for the request rewards (Eq. 1/2).
    std::mt19937_64 req_rng(stream_seed(c.seed, trial, Stream::requests, k));
    office::IntervalSpec spec;
    spec.name = "sim-t" + std::to_string(trial) + "-i" + std::to_string(k + 1);
    spec.t0 = kT0;
    spec.length = c.requests.length;
    spec.requests = office::draw_feasible_requests(b, req_rng, c.requests, b.home(), b.home());
    spec.request_model = &model;
    spec.exploration_tasks = alg.exploration_tasks;
    spec.exploration = alg.reward;
    spec.learner = alg.learns ? &learner->samples() : nullptr;  // Eq. 5 for every learner
    const Problem p =
        with_robots(office::make_interval_problem(b, spec), static_cast<std::size_t>(c.robots), "--robots");

    opt.seed = stream_seed(c.seed, trial, Stream::solver, k);
    const Result r = solver->solve(p, opt);
    rec.status = to_string(r.status);
    // A backend without teams would leave every robot home in every interval:
    // say so once instead of recording a run of empty intervals.
    if (r.status == Status::unsupported)
      throw InputError("--algorithms: " + alg.name + " cannot plan this interval (" + r.message + ")");

    std::vector<double> u(spec.requests.size());
    std::mt19937_64 delivery_rng(stream_seed(c.seed, trial, Stream::deliveries, k));
    for (double& x : u) x = office::uniform01(delivery_rng);
    std::mt19937_64 observation_rng(stream_seed(c.seed, trial, Stream::observations, k));

    if (!has_schedule(r)) {
      rec.no_schedule = true;  // the robot stays home: no delivery, no observation
    } else if (const CheckReport rep = check(p, r.schedule); !rep.valid()) {
      rec.rejected = true;  // never executed: the checker is the authority
    } else {
      rec.objective_request_reward = rep.objective.at(0);
      rec.objective_start_sum = rep.objective.at(1);
      rec.objective_exploration = rep.objective.at(2);
      const Execution ex = execute_interval(b, p, r.schedule, kT0, truth, u, observation_rng, *learner);
      rec.tasks = ex.tasks;
      rec.travel_passes = ex.travel;
      rec.explore_passes = ex.explore;
      rec.deliver_passes = ex.deliver;
      rec.requests = ex.deliveries;
      rec.delivered = ex.delivered;
      rec.expected_delivered = ex.expected_delivered;
    }
    if (alg.learns) learner->refit();  // the doors with new observations
    rec.total_observations = learner->samples().total_observations();
    rec.model_error = alg.learns ? office::mean_abs_error(*learner, truth, minutes) : constant_error;

    if ((k + 1) % c.test_every == 0) {
      // The same 500 test requests for every algorithm of the trial.
      std::mt19937_64 test_rng(stream_seed(c.seed, trial, Stream::test, k));
      const office::RequestTestResult t = office::request_test(model, truth, b, test_rng, test_params);
      rec.success_rate = t.ratio();
      rec.test_reward = t.reward;
      rec.test_optimal = t.optimal;
    }
    if (k + 1 == c.intervals) {
      rec.door_observations.resize(doors);
      for (std::size_t d = 0; d < doors; ++d)
        rec.door_observations[d] = static_cast<int>(learner->samples().observation_count(office::door_id(d)));
      rec.minute_observations.assign(static_cast<std::size_t>(minutes), 0);
      for (std::size_t d = 0; d < doors; ++d)
        for (const office::Observation& o : learner->samples().observations(office::door_id(d))) {
          const int m = std::clamp(static_cast<int>(std::floor(o.t - kT0)), 0, minutes - 1);
          ++rec.minute_observations[static_cast<std::size_t>(m)];
        }
    }
    out.push_back(std::move(rec));
  }
  return out;
}

}  // namespace exsched::sim
