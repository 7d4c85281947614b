#include "exsched/runner/cli.hpp"

#include <filesystem>

#include "exsched/problem/types.hpp"

#include "exsched/runner/checks.hpp"
#include "exsched/runner/report.hpp"
#include "exsched/runner/run.hpp"

namespace exsched::runner {

namespace {

// File-system failures on user paths are input errors (one line, exit 2), not internal ones.
template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError(std::string("bench: ") + e.what());
  }
}

}  // namespace

void add_bench(CLI::App& app, int& exit_code) {
  auto* bench = app.add_subcommand("bench", "run benchmark suites, merge and report their results (docs/bench.md)");
  bench->require_subcommand(1, 1);
  int* code = &exit_code;

  static RunOptions ro;
  static std::string shard = "1/1", data;
  auto* run = bench->add_subcommand("run", "run a suite: one child process per job, one JSON line per finished job");
  run->add_option("SUITE", ro.suite_path, "suite file (JSON, see docs/bench.md)")->required();
  run->add_option("-o,--output", ro.results_path, "results file (JSON Lines; finished jobs are skipped)")->required();
  run->add_option("--jobs,-j", ro.jobs, "jobs run in parallel")->capture_default_str()->check(CLI::Range(1, 1024));
  run->add_option("--shard", shard, "run only the slice K/N of the job list (index % N == K-1)")->capture_default_str();
  run->add_option("--data", data, "data folder (default: $EXSCHED_DATA, else ../shared/instances beside the source)");
  run->add_flag("--allow-commands", ro.allow_commands,
                "run a suite whose backends name a `command` (programs of the suite's author, run with your rights)");
  run->add_flag("--list", ro.list_only, "print the shard's job list (index, job id, family, instance, backend, seed, done) and exit");
  run->callback([code] {
    ro.shard = parse_shard(shard);
    if (!data.empty()) ro.data_dir = data;
    guarded([&] { *code = run_suite(ro); });
  });

  static std::vector<std::string> inputs;
  static std::string merged;
  auto* mg = bench->add_subcommand("merge", "join results files (shards) into one, one record per job");
  mg->add_option("INPUTS", inputs, "results files")->required();
  mg->add_option("-o,--output", merged, "merged results file")->required();
  mg->callback([code] {
    guarded([&] { merge(inputs, merged); });
    *code = 0;
  });

  static ReportOptions rep;
  auto* rp = bench->add_subcommand("report", "print per-family tables of a results file; optionally write markdown/CSV");
  rp->add_option("RESULTS", rep.input, "results file (JSON Lines)")->required();
  rp->add_option("--markdown", rep.markdown_path, "also write the tables as markdown to this file");
  rp->add_option("--csv", rep.csv_path, "also write the rows as CSV to this file");
  rp->add_option("--time-shift", rep.time_shift_s, "shift of the shifted geometric mean time, seconds")
      ->capture_default_str()->check(cli_checks::non_negative());
  rp->add_option("--note", rep.note, "a line put under the markdown title (e.g. the command that made the results)");
  rp->add_option("--view", rep.view.view,
                 "families (default: per-family summary), per-instance, optw, speedup, gaps, anytime or limits "
                 "(docs/bench.md)")
      ->capture_default_str();
  rp->add_option("--baseline", rep.view.baseline,
                 "speedup: the label the others are compared with; gaps: the label whose shortfall is closed");
  rp->add_option("--latency", rep.view.latency, "a cell's latency over its repeats: median or min")->capture_default_str();
  rp->add_option("--family", rep.view.family, "only this family (views other than families)");
  rp->callback([code] { guarded([&] { *code = report(rep); }); });
}

}  // namespace exsched::runner
