#pragma once
// A benchmark suite: which instances, which backends, which seeds, which
// limits. Read from JSON (schema in docs/bench.md); every error is an
// InputError whose one-line message names the file and the field.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "exsched/solvers/options.hpp"

namespace exsched::runner {

/// Per-job limits. The child gets `--time-limit time_limit_s`; the watchdog
/// SIGKILLs it at time_limit_s + grace_s. memory_mb 0 means no limit.
struct Limits {
  double time_limit_s = 0.0;
  double memory_mb = 4096.0;
  double grace_s = 2.0;
  std::int64_t node_limit = -1;  // passed as --node-limit when >= 0
};

/// One entry of "instances": either files (patterns relative to the data
/// folder) or a generator family with a parameter grid and seeds.
struct InstanceSource {
  std::string where;                  // "instances[2]", for messages
  std::string family;                 // empty: generator name / parent folder name
  std::vector<std::string> patterns;  // file sources
  std::string format = "auto";        // file sources: auto|json|optw|tsptw
  std::string generator;              // generator sources: "office" | "optw-random"
  /// Parameter grid, keys sorted; every value list non-empty. The Cartesian
  /// product is taken with the last key varying fastest.
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> grid;
  std::vector<std::uint64_t> seeds;   // generator sources: instance seeds
  /// "office-gaps": the gaps of each office interval are the instances.
  bool per_gap = false;
  /// "robots": team sizes; each file or generated instance gives one
  /// instance per m (a team of m copies of its robot, `--robots m`). Empty:
  /// the instance as it is. Values in 1..kMaxRobots, distinct, in suite order.
  std::vector<std::size_t> robots;
  /// "widen_windows" (file sources): every visit window widened by this
  /// factor (>= 1) around its centre, clipped to the robots' interval; 0: off.
  double widen_windows = 0.0;
  bool is_generator() const { return !generator.empty(); }
};

/// One entry of "backends".
struct BackendEntry {
  std::string where;                  // "backends[1]"
  std::string name;                   // registry name passed as --backend
  std::string label;                  // unique in the suite; the report's row name
  Params options;                     // passed as --opt K=V
  /// Exec prefix replacing this exsched binary (argv[0] first); the runner
  /// appends `solve INSTANCE --backend NAME ...`. Empty: /proc/self/exe.
  /// With a command the name is not checked against this build's registry.
  std::vector<std::string> command;
  std::vector<std::uint64_t> seeds;   // solver seeds (the suite's unless overridden)
  /// Identical runs of each (instance, seed): repeats of a latency
  /// measurement (the report takes their median or minimum). Default 1.
  std::size_t repeats = 1;
  /// Warm-up solves in the child before the measured one (`exsched solve
  /// --warmup N`): the latency of a solve in a warm process. Default 0.
  int warmup = 0;
  Limits limits;                      // the suite's unless overridden
  bool from_all = false;              // expanded from "backends": "all"
};

struct Suite {
  std::string source;                 // the file, for messages
  std::string name;
  std::vector<InstanceSource> instances;
  /// Known-value CSVs: relative to the data folder, or to the suite file's
  /// folder when they start with "./" or "../".
  std::vector<std::string> known;
  std::vector<BackendEntry> backends;
};

/// Parses and validates a suite: unknown fields, wrong types, empty lists,
/// duplicate labels, backends unknown to the registry (unless "command" is
/// given) and invalid backend options are errors.
Suite parse_suite(const nlohmann::json& j, const std::string& source);
Suite read_suite(const std::string& path);

/// The label of a backend with options: name[k=v,...] (keys sorted).
std::string default_label(const std::string& name, const Params& options);

}  // namespace exsched::runner
