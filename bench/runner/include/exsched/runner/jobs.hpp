#pragma once
// Expanding a suite into its deterministic, ordered job list.
//
// Order: instance sources in suite order; files of a source sorted by path;
// grid points of a generator with the last (sorted) key varying fastest, then
// its seeds; for each instance the backends in suite order, then their seeds.
// A job's `index` is its position in that full list, whatever the shard.
// Shard K/N holds the jobs with index % N == K-1 (round robin, so that every
// shard gets a similar mix of instances and backends).
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/runner/suite.hpp"

namespace exsched::runner {

/// A best known value (known.csv): `proven` when it is the optimum.
struct KnownValue {
  double value = 0.0;
  bool proven = false;
};

struct Instance {
  std::string id;       // "optw/solomon/c101" (files: path below the data folder, no
                        // extension) or "optw-random/visits=20,seed=1" (generated);
                        // "/widen=F" after a file's widened windows, "/m=M" for a team of M > 1
  std::string family;
  std::string path;     // the file the child reads (generated: the cache file)
  std::string format;   // auto|json|optw|tsptw
  std::string hash;     // content hash of the file's bytes (and of "robots=M" for a team)
  std::size_t robots = 1;  // > 1: the child gets `--robots M` (a team of M copies of the file's robot)
  std::optional<KnownValue> known;
};

/// The instance as the child sees it: the file read in its format, made a
/// team of `robots` copies when robots > 1. Throws InputError.
Problem load_instance(const Instance& inst);

/// The key of a known value: the instance name ("c101", a generated id) with
/// "/m=M" appended for a team of M > 1 robots.
std::string known_key(const std::string& name, std::size_t robots);

struct Job {
  std::size_t index = 0;                   // position in the suite's full job list
  std::string id;                          // see job_id()
  std::shared_ptr<const Instance> instance;
  const BackendEntry* backend = nullptr;   // points into the Suite
  std::uint64_t seed = 1;
  std::size_t repeat = 1;                  // 1..backend->repeats
  Limits limits;
};

struct Shard {
  std::size_t k = 1;  // 1-based
  std::size_t n = 1;
  bool contains(std::size_t index) const { return index % n == k - 1; }
};
/// "K/N" with 1 <= K <= N; throws InputError.
Shard parse_shard(const std::string& text);

struct ExpandContext {
  std::optional<std::string> data_dir;     // nullopt: absent, file sources are skipped
  std::string cache_dir;                   // generated instances go here (<hash>.json)
  Shard shard;
  /// Problems by path, for the supports() filter of "all" backends.
  std::function<std::shared_ptr<const Problem>(const Instance&)> load;
  std::function<void(const std::string&)> note;  // one-line messages (skipped sources ...)
};

/// id = hex64(FNV-1a of a canonical text of: instance content hash, format,
/// backend name, command, options, seed, time limit, memory limit, node limit,
/// the repeat when it is 2 or more and the warm-up solves when there are any:
/// a job without them keeps the id it had before they existed).
std::string job_id(const Instance& inst, const BackendEntry& b, std::uint64_t seed, const Limits& l,
                   std::size_t repeat = 1);

/// The shard's jobs, in index order. Jobs of backends expanded from "all"
/// whose supports() rejects the instance are dropped (one note per backend).
std::vector<Job> expand(const Suite& suite, const ExpandContext& ctx);

/// Reads a known-value CSV: a header with at least `instance` and `value`
/// (optional `proven`: yes/no; optional `robots`: the team size, 1 when the
/// column is absent; other columns ignored), then one line per instance (per
/// instance and team size). Fields may be double-quoted ("a,b"; "" is a quote). Key: the
/// instance file's stem ("c101") or a generated instance's id
/// ("office-gaps/seed=1/gap=0"), as known_key() makes it. Every bad line is an InputError
/// "PATH:LINE: ..." naming it: missing columns, a value that is not a
/// number, proven other than yes/no, robots not in 1..64, an instance (with
/// its team size) listed twice.
std::map<std::string, KnownValue> read_known(const std::string& path);

}  // namespace exsched::runner
