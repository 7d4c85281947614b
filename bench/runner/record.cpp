#include "exsched/runner/record.hpp"

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>

#include "exsched/commit.hpp"  // generated: EXSCHED_GIT_COMMIT
#include "exsched/problem/check.hpp"
#include "exsched/problem/formats.hpp"

#ifndef EXSCHED_VERSION
#define EXSCHED_VERSION "unknown"
#endif

namespace exsched::runner {

using ojson = nlohmann::ordered_json;

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      if (c != std::string::npos) return line.substr(line.find_first_not_of(" \t", c + 1));
    }
  return "unknown";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

ojson number_or_null(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

// Messages a C++ program prints when an allocation fails under RLIMIT_AS.
bool mentions_out_of_memory(const std::string& s) {
  return s.find("bad_alloc") != std::string::npos || s.find("out of memory") != std::string::npos ||
         s.find("Cannot allocate memory") != std::string::npos || s.find("Out of memory") != std::string::npos;
}

struct Solution {
  bool present = false;
  ojson json;
  std::string error;  // the file exists but is not a solution
};

Solution read_solution(const std::string& path) {
  Solution s;
  if (!std::filesystem::exists(path)) return s;
  try {
    std::ifstream in(path);
    s.json = ojson::parse(in);
    if (!s.json.is_object() || !s.json.contains("status") || !s.json["status"].is_string())
      s.error = "solution file has no \"status\"";
    else
      s.present = true;
  } catch (const std::exception& e) {
    s.error = std::string("solution file is not JSON: ") + e.what();
  }
  return s;
}

}  // namespace

Provenance this_machine(const std::string& suite_name) {
  Provenance p;
  p.suite = suite_name;
  p.version = EXSCHED_VERSION;
  p.commit = EXSCHED_GIT_COMMIT;
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) == 0) p.hostname = host;
  p.cpu = cpu_model();
  p.cores = std::thread::hardware_concurrency();
  return p;
}

double relative_gap(double value, double known, bool maximize) {
  if (known == 0.0) return value == 0.0 ? 0.0 : std::nan("");
  return (maximize ? known - value : value - known) / std::fabs(known);
}

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  if (last.size() > 300) last = last.substr(0, 297) + "...";
  return last;
}

ojson make_record(const Job& job, const ChildOutcome& out, const Problem* problem, const std::string& problem_error,
                  const std::string& solution_path, const std::string& stderr_path, const Provenance& prov) {
  const Instance& inst = *job.instance;
  const BackendEntry& b = *job.backend;
  const std::string err_line = last_line(stderr_path);
  const Solution sol = read_solution(solution_path);

  // The status: the child's own when it exited and wrote a solution; the
  // runner's verdict (error / time_limit / memory_limit) otherwise.
  std::string status, message;
  const bool oom_text = job.limits.memory_mb > 0 && mentions_out_of_memory(err_line);
  if (!out.exec_error.empty()) {
    status = "error";
    message = "cannot execute '" + (b.command.empty() ? std::string("exsched") : b.command.front()) +
              "': " + out.exec_error;
  } else if (out.killed == ChildOutcome::Killed::time) {
    status = "time_limit";
    message = "killed by the watchdog after " + ojson(std::round(out.wall_s * 100) / 100).dump() +
              " s (time limit " + ojson(job.limits.time_limit_s).dump() + " s + grace " +
              ojson(job.limits.grace_s).dump() + " s)";
  } else if (out.killed == ChildOutcome::Killed::memory) {
    status = "memory_limit";
    message = "killed by the watchdog: resident size above " + ojson(job.limits.memory_mb).dump() + " MB";
  } else if (out.signal != 0) {
    status = oom_text ? "memory_limit" : "error";
    message = "killed by signal " + std::to_string(out.signal) + " (" + ::strsignal(out.signal) + ")";
    if (out.signal == SIGKILL) message += ", not by the runner (the kernel's OOM killer?)";
    if (!err_line.empty()) message += ": " + err_line;
  } else if (sol.present) {
    status = sol.json["status"].get<std::string>();
    if (sol.json.contains("message") && sol.json["message"].is_string()) message = sol.json["message"];
    if (out.exit_code != 0 && !err_line.empty()) message += (message.empty() ? "" : "; ") + err_line;
    // A backend whose allocation failed under the runner's memory limit
    // (RLIMIT_AS) caught it and said so: the limit's verdict, not a failure.
    if (status == "error" && job.limits.memory_mb > 0 && mentions_out_of_memory(message)) {
      status = "memory_limit";
      message = "allocation failed under the memory limit of " + ojson(job.limits.memory_mb).dump() + " MB: " + message;
    }
  } else {
    status = oom_text ? "memory_limit" : "error";
    message = "exit code " + std::to_string(out.exit_code) + ": " +
              (!err_line.empty() ? err_line : sol.error.empty() ? std::string("no solution written") : sol.error);
  }

  ojson r;
  r["format"] = kRecordFormat;
  r["version"] = kRecordVersion;
  r["job"] = job.id;
  r["index"] = job.index;
  r["suite"] = prov.suite;
  r["instance"] = inst.id;
  r["instance_hash"] = inst.hash;
  r["instance_file"] = inst.path;
  r["family"] = inst.family;
  r["visits"] = problem ? ojson(problem->visits.size()) : ojson(nullptr);
  r["sites"] = problem ? ojson(problem->sites.size()) : ojson(nullptr);
  // Team size, only for teams (one-robot records keep their old fields).
  if (const std::size_t m = problem ? problem->robots.size() : inst.robots; m > 1) r["robots"] = m;
  r["backend"] = b.name;
  r["label"] = b.label;
  r["options"] = ojson::object();
  for (const auto& [k, v] : b.options) r["options"][k] = v;
  if (!b.command.empty()) r["command"] = b.command;
  r["seed"] = job.seed;
  r["repeat"] = job.repeat;
  if (b.warmup > 0) r["warmup"] = b.warmup;
  r["time_limit_s"] = job.limits.time_limit_s;
  r["memory_mb"] = job.limits.memory_mb;
  if (job.limits.node_limit >= 0) r["node_limit"] = job.limits.node_limit;
  r["status"] = status;
  r["message"] = message;

  // The independent re-check.
  ojson objective = ojson::object(), verdict = nullptr, senses = ojson::array();
  double gap = std::nan("");
  if (problem)
    for (const auto& o : problem->objectives) senses.push_back(sense_of(o.kind) == Sense::maximize ? "max" : "min");
  const bool has_schedule = sol.present && sol.json.contains("schedule") && !sol.json["schedule"].is_null();
  if (has_schedule && (status == sol.json["status"])) {
    verdict = ojson::object();
    if (!problem) {
      verdict["valid"] = false;
      verdict["violations"] = 1;
      verdict["first_violation"] = "the runner cannot read the instance: " + problem_error;
    } else {
      try {
        const Schedule s = schedule_from_json(*problem, nlohmann::json::parse(sol.json["schedule"].dump()),
                                              solution_path);
        const CheckReport rep = check(*problem, s);
        verdict["valid"] = rep.valid();
        verdict["violations"] = rep.violations.size();
        verdict["first_violation"] = rep.valid() ? ojson(nullptr) : ojson(rep.violations.front().message);
        if (rep.valid()) {
          for (std::size_t i = 0; i < problem->objectives.size() && i < rep.objective.size(); ++i)
            objective[problem->objectives[i].name] = number_or_null(rep.objective[i]);
          if (inst.known && !rep.objective.empty())
            gap = relative_gap(rep.objective[0], inst.known->value,
                               sense_of(problem->objectives[0].kind) == Sense::maximize);
        }
      } catch (const InputError& e) {
        verdict["valid"] = false;
        verdict["violations"] = 1;
        verdict["first_violation"] = std::string("unreadable schedule: ") + e.what();
      }
    }
    const auto& cj = sol.json.contains("check") ? sol.json["check"] : ojson(nullptr);
    verdict["child_valid"] = cj.is_object() && cj.contains("valid") ? cj["valid"] : ojson(nullptr);
  }
  r["objective"] = objective;
  r["senses"] = senses;
  r["bound"] = sol.present && sol.json.contains("bound") ? sol.json["bound"] : ojson(nullptr);
  r["bound_objective"] = sol.present && sol.json.contains("bound_objective") ? sol.json["bound_objective"] : ojson(nullptr);
  r["known"] = inst.known ? ojson(inst.known->value) : ojson(nullptr);
  r["known_proven"] = inst.known ? ojson(inst.known->proven) : ojson(nullptr);
  r["gap"] = number_or_null(gap);
  r["check"] = verdict;

  r["solve_time_s"] = sol.present && sol.json.contains("wall_time_s") ? sol.json["wall_time_s"] : ojson(nullptr);
  r["wall_time_s"] = out.wall_s;
  r["cpu_time_s"] = out.cpu_s;
  r["peak_memory_mb"] = out.peak_rss_mb;
  const ojson stats = sol.present && sol.json.contains("stats") && sol.json["stats"].is_object() ? sol.json["stats"]
                                                                                              : ojson::object();
  auto stat = [&](std::initializer_list<const char*> keys) -> ojson {
    for (const char* k : keys)
      if (stats.contains(k)) return stats[k];
    return nullptr;
  };
  r["nodes"] = stat({"nodes"});
  r["iterations"] = stat({"iterations", "lp_iterations"});
  r["stats"] = stats;
  r["trajectory"] = sol.present && sol.json.contains("trajectory") ? sol.json["trajectory"] : ojson::array();

  r["exit_code"] = out.signal == 0 && out.killed == ChildOutcome::Killed::no ? ojson(out.exit_code) : ojson(nullptr);
  r["signal"] = out.signal != 0 ? ojson(out.signal) : ojson(nullptr);
  r["killed"] = out.killed == ChildOutcome::Killed::time     ? ojson("time")
                : out.killed == ChildOutcome::Killed::memory ? ojson("memory")
                                                             : ojson(nullptr);
  r["stderr"] = err_line;
  r["exsched"] = {{"version", prov.version}, {"commit", prov.commit}};
  r["machine"] = {{"hostname", prov.hostname}, {"cpu", prov.cpu}, {"cores", prov.cores}};
  r["finished_at"] = utc_now();
  return r;
}

}  // namespace exsched::runner
