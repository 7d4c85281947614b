#pragma once
// The experiment of the paper's Section 6: trials of consecutive 30-minute
// intervals in the office world; in each, four requests, a schedule from the
// algorithm under test, its execution, and learning from every door passed.
// docs/simulation.md describes the protocol, the seeds and the output.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exsched/problem/office/door_learner.hpp"
#include "exsched/problem/office/requests.hpp"
#include "exsched/sim/algorithm.hpp"
#include "exsched/solvers/options.hpp"

namespace exsched::sim {

struct SimulationConfig {
  std::vector<Algorithm> algorithms;  // run in this order in every trial
  int trials = 30;                    // Section 6.3: 30 trials
  int intervals = 100;                // of 100 intervals each
  std::uint64_t seed = 1;             // every stream derives from it (seeds.hpp)
  int threads = 1;                    // (trial, algorithm) runs in parallel; output independent of it
  int test_every = 10;                // the Section 6.3.2 test after every this many intervals
  int test_requests = 500;            // requests per test (the paper's 500)
  /// Per-interval solve limit (seconds). Infinite by default: every backend
  /// here stops on its own, and a limit that is hit makes results depend on
  /// the machine's speed.
  double time_limit_s = std::numeric_limits<double>::infinity();
  /// The interval's requests: four, windows 5 to 30 minutes, in [0, 30].
  office::RequestDrawParams requests;
  /// The robot's model of the doors (`--learner`, docs/learning.md); Eq. 4 by default.
  office::LearnerKind learner = office::LearnerKind::kernel;
  /// The family each trial's truth is drawn from (`--truth`); Eq. 3 by default.
  office::TruthFamily truth = office::TruthFamily::eq3;
  /// `--door-model FILE`: this truth in every trial instead of a drawn one.
  std::shared_ptr<const office::Truth> door_model;
  /// The pipeline's request-timing option for every algorithm that has it
  /// (earliest: as early as possible; ipopt: at the times of highest modelled
  /// success inside the restricted windows, docs/timing.md).
  std::string request_timing = "earliest";
  /// `--robots M`: a team of M identical robots from home over the interval
  /// (with_robots). Every request is served by one of them, each explores on
  /// its own, and every robot's observations feed the one learned model.
  int robots = 1;
  /// `--opt KEY=VALUE`: backend options, given to every algorithm whose
  /// backend has the option (validate: each key must belong to at least one).
  Params params;
};

/// Throws InputError naming the option (--trials, --intervals, ...) when a
/// value is out of range.
void validate(const SimulationConfig& c);

/// What one algorithm did in one interval of one trial, and its model after it.
struct IntervalRecord {
  int trial = 0;              // 0-based
  std::size_t algorithm = 0;  // index into SimulationConfig::algorithms
  int interval = 0;           // 1-based: the record is taken after this many intervals
  double model_error = 0.0;   // Figure 6: mean |model - truth| over doors and minutes 0..30
  /// Figure 7, after every test_every-th interval: the 500-request test's
  /// reward over the optimal reward; nullopt in other intervals.
  std::optional<double> success_rate;
  double test_reward = 0.0;  // the test's sums (0 when no test)
  double test_optimal = 0.0;
  std::string status;                     // the solve's Status
  bool rejected = false;                  // the checker rejected the schedule (must never happen)
  bool no_schedule = false;               // the solver returned no schedule (the robot stayed home)
  double objective_request_reward = 0.0;  // checker-recomputed objectives of the schedule
  double objective_start_sum = 0.0;
  double objective_exploration = 0.0;
  int tasks = 0;          // exploration tasks executed
  int travel_passes = 0;  // doors observed, by kind
  int explore_passes = 0;
  int deliver_passes = 0;
  int requests = 0;                    // deliveries executed
  int delivered = 0;                   // ... to an open door (drawn from the truth)
  double expected_delivered = 0.0;     // sum of the true probabilities at the deliveries
  std::size_t total_observations = 0;  // stored by the robot so far
  /// Figure 8, after the last interval only: observations per door, in door order.
  std::vector<int> door_observations;
  /// After the last interval only: observations over all doors per minute of
  /// the interval, minute m counting the times in [m, m + 1) (the last also
  /// its end): where in the half hour the model has its data.
  std::vector<int> minute_observations;
};

/// One algorithm through one trial: `intervals` records, in order.
std::vector<IntervalRecord> run_trial(const SimulationConfig& c, int trial, std::size_t algorithm);

/// Every (trial, algorithm) on c.threads threads. The records are ordered by
/// trial, then algorithm (config order), then interval, and are the same for
/// every number of threads. `progress(done, total)`, when set, is called after
/// each finished run, by the worker that finished it, under a mutex.
/// An exception of a run (InputError) stops the others and is rethrown.
std::vector<IntervalRecord> simulate(const SimulationConfig& c,
                                     const std::function<void(int, int)>& progress = {});

struct SimulationSummary {
  std::size_t records = 0;
  int rejected = 0;     // schedules the checker rejected
  int no_schedule = 0;  // solves that returned no schedule
};
SimulationSummary summarise(const std::vector<IntervalRecord>& records);

}  // namespace exsched::sim
