// `exsched simulate`: options -> SimulationConfig -> simulate() -> JSON Lines.
#include "exsched/sim/cli.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "exsched/problem/office/door_model_file.hpp"
#include "exsched/sim/output.hpp"
#include "exsched/sim/simulate.hpp"

namespace exsched::sim {

void add_simulate(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("simulate",
                         "the paper's Section 6 experiment: trials of office intervals, one JSON line per "
                         "(trial, algorithm, interval) (docs/simulation.md)");
  struct Args {
    std::string algorithms = "paper";
    int trials = 30, intervals = 100, threads = 1, test_every = 10, test_requests = 500;
    std::uint64_t seed = 1;
    double time_limit = std::numeric_limits<double>::infinity();
    std::string output;
    std::string learner = "kernel", truth = "eq3", door_model;
    bool quiet = false;
    std::string request_timing = "earliest";
    int robots = 1;
    std::vector<std::string> opts;
  };
  static Args a;
  cmd->add_option("--algorithms", a.algorithms,
                  "comma-separated: informed, uninformed, random, none, no-learning, a gap backend "
                  "(informed reward), informed-<gap>, uninformed-<gap>; 'paper' = the five of Section 6.2")
      ->capture_default_str();
  cmd->add_option("--trials", a.trials, "trials (each its own truth and requests)")->capture_default_str();
  cmd->add_option("--intervals", a.intervals, "30-minute intervals per trial")->capture_default_str();
  cmd->add_option("--seed", a.seed, "master seed; every stream derives from it")->capture_default_str();
  cmd->add_option("--threads", a.threads,
                  "(trial, algorithm) runs in parallel; the output does not depend on it")
      ->capture_default_str();
  cmd->add_option("--test-every", a.test_every, "run the 500-request test after every N intervals (Figure 7)")
      ->capture_default_str();
  cmd->add_option("--test-requests", a.test_requests, "requests per test (Section 6.3.2)")
      ->capture_default_str();
  cmd->add_option("--time-limit", a.time_limit, "seconds per interval solve (default: none)");
  cmd->add_option("--learner", a.learner,
                  "the robot's door model: kernel (Eq. 4), gaussian (Eq. 3 by maximum likelihood), spline "
                  "(penalised logistic spline); docs/learning.md")
      ->capture_default_str();
  cmd->add_option("--truth", a.truth, "each trial's true door model: eq3 (the paper's) or two-bump")
      ->capture_default_str();
  cmd->add_option("--door-model", a.door_model,
                  "a door-model file (docs/formats.md): the same piecewise-linear truth in every trial");
  cmd->add_option("-o,--output", a.output, "results file (JSON Lines, written atomically)")->required();
  cmd->add_flag("--quiet", a.quiet, "no progress lines on stderr");
  cmd->add_option("--request-timing", a.request_timing,
                  "earliest|ipopt: requests as early as possible, or timed by Ipopt for the highest modelled "
                  "success in their restricted windows (docs/timing.md)")
      ->capture_default_str();
  cmd->add_option("--robots", a.robots,
                  "a team of M robots from home: each request served by one, every robot's observations "
                  "feed the one learned model (docs/simulation.md)")
      ->capture_default_str();
  cmd->add_option("--opt", a.opts,
                  "backend option KEY=VALUE for every algorithm whose backend has it (repeatable; "
                  "`exsched backends --options`)");
  int* code = &exit_code;
  cmd->callback([code] {
    SimulationConfig c;
    c.algorithms = resolve_algorithms(a.algorithms);
    c.trials = a.trials;
    c.intervals = a.intervals;
    c.seed = a.seed;
    c.threads = a.threads;
    c.test_every = a.test_every;
    c.test_requests = a.test_requests;
    c.time_limit_s = a.time_limit;
    c.learner = office::parse_learner_kind(a.learner, "--learner");
    c.truth = office::parse_truth_family(a.truth, "--truth");
    if (!a.door_model.empty()) {
      if (a.truth != "eq3") throw InputError("--door-model: give either --door-model or --truth, not both");
      c.door_model = std::make_shared<const office::Truth>(
          office::read_door_model(a.door_model, office::default_building(), c.requests.length));
    }
    c.request_timing = a.request_timing;
    c.robots = a.robots;
    c.params = parse_params(a.opts);
    validate(c);
    // Fail before the work, not after it: the file is written once, at the end.
    const std::filesystem::path dir = std::filesystem::path(a.output).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
      throw InputError("-o: " + a.output + ": folder " + dir.string() + " does not exist");

    const auto t0 = std::chrono::steady_clock::now();
    int last_tenth = 0;
    auto progress = [&](int done, int total) {
      const int tenth = done * 10 / total;
      if (a.quiet || tenth == last_tenth) return;
      last_tenth = tenth;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "simulate: " << done << "/" << total << " runs done (" << static_cast<int>(s) << " s)\n";
    };
    const std::vector<IntervalRecord> records = simulate(c, progress);
    write_jsonl(a.output, c, records);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const SimulationSummary sum = summarise(records);
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.1f", wall);
    std::ostringstream os;
    os << "simulate: " << c.trials << " trials x " << c.algorithms.size() << " algorithms x " << c.intervals
       << " intervals = " << sum.records << " records in " << secs << " s on " << c.threads
       << " threads; schedules rejected by the checker: " << sum.rejected
       << ", solves without a schedule: " << sum.no_schedule << "; wrote " << a.output;
    std::cerr << os.str() << '\n';
    *code = sum.rejected == 0 && sum.no_schedule == 0 ? 0 : 1;
  });
}

}  // namespace exsched::sim
