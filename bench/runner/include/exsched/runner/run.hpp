#pragma once
// `exsched bench run`: expands a suite, skips the jobs already in the results
// file, runs the rest in child processes (at most `jobs` at a time) and
// appends one record per finished job.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exsched/runner/jobs.hpp"
#include "exsched/runner/suite.hpp"

namespace exsched::runner {

struct RunOptions {
  std::string suite_path;
  std::string results_path;
  std::size_t jobs = 1;                  // parallel children
  Shard shard;
  std::optional<std::string> data_dir;   // --data; else $EXSCHED_DATA; else <source>/../shared/instances
  bool list_only = false;                // print the job list (stdout) and exit
  /// A suite whose backends name a `command` runs those programs with the
  /// user's rights: refused (InputError) unless this is set (--allow-commands).
  bool allow_commands = false;
};

/// The data folder: --data (must exist), else $EXSCHED_DATA, else the
/// repository's sibling ../shared/instances; nullopt when none exists.
std::optional<std::string> resolve_data_dir(const std::optional<std::string>& flag,
                                            const std::function<void(const std::string&)>& note);

/// The distinct `command` prefixes of a suite's backends, in suite order,
/// each as one line (arguments with spaces or quotes single-quoted).
std::vector<std::string> suite_commands(const Suite& suite);

/// Returns the exit code (0 when the sweep ran to the end, whatever the jobs' outcomes).
int run_suite(const RunOptions& opt);

}  // namespace exsched::runner
