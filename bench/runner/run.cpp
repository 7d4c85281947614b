#include "exsched/runner/run.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <list>
#include <map>
#include <memory>
#include <set>

#include "exsched/problem/formats.hpp"
#include "exsched/runner/child.hpp"
#include "exsched/runner/jsonl.hpp"
#include "exsched/runner/progress.hpp"
#include "exsched/runner/record.hpp"

#ifndef EXSCHED_SOURCE_DIR
#define EXSCHED_SOURCE_DIR "."
#endif

namespace exsched::runner {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// A few recently read instances: jobs are ordered instance-major, so a small
/// cache serves all the backends and seeds of one instance.
class ProblemCache {
 public:
  std::shared_ptr<const Problem> get(const Instance& inst) {
    const std::string key = inst.path + '\n' + std::to_string(inst.robots);
    for (auto it = items_.begin(); it != items_.end(); ++it)
      if (it->first == key) {
        items_.splice(items_.begin(), items_, it);
        return items_.front().second;
      }
    auto p = std::make_shared<const Problem>(load_instance(inst));
    items_.emplace_front(key, p);
    if (items_.size() > 8) items_.pop_back();
    return p;
  }

 private:
  std::list<std::pair<std::string, std::shared_ptr<const Problem>>> items_;
};

struct Running {
  const Job* job = nullptr;
  std::unique_ptr<Child> child;
  std::string solution, err;
};

std::vector<std::string> child_argv(const Job& j, const std::string& solution) {
  const BackendEntry& b = *j.backend;
  std::vector<std::string> a = b.command.empty() ? std::vector<std::string>{"/proc/self/exe"} : b.command;
  a.insert(a.end(), {"solve", j.instance->path, "--backend", b.name, "--time-limit", num(j.limits.time_limit_s),
                     "--seed", std::to_string(j.seed), "--format", j.instance->format, "--log-level", "warning",
                     "-o", solution});
  if (j.instance->robots > 1) a.insert(a.end(), {"--robots", std::to_string(j.instance->robots)});
  if (j.limits.node_limit >= 0) a.insert(a.end(), {"--node-limit", std::to_string(j.limits.node_limit)});
  if (b.warmup > 0) a.insert(a.end(), {"--warmup", std::to_string(b.warmup)});
  for (const auto& [k, v] : b.options) a.insert(a.end(), {"--opt", k + "=" + v});
  return a;
}

std::string describe(const Job& j, const nlohmann::ordered_json& r) {
  std::string s = j.instance->id + " " + j.backend->label + " seed " + std::to_string(j.seed) + ": " +
                  r["status"].get<std::string>();
  for (const auto& [k, v] : r["objective"].items()) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "=%.6g", v.is_number() ? v.get<double>() : 0.0);
    s += " " + k + buf;
  }
  if (r["check"].is_object()) s += r["check"]["valid"].get<bool>() ? " [valid]" : " [REJECTED by the checker]";
  if (r["gap"].is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " gap %+.2f%%", 100.0 * r["gap"].get<double>());
    s += buf;
  }
  char t[32];
  std::snprintf(t, sizeof t, " %.3f s", r["wall_time_s"].get<double>());
  s += t;
  if (r["status"] == "error" || r["status"] == "memory_limit" || !r["killed"].is_null())
    s += " (" + r["message"].get<std::string>() + ")";
  return s;
}

bool is_failure(const nlohmann::ordered_json& r) {
  return r["status"] == "error" || r["status"] == "memory_limit" || !r["killed"].is_null() ||
         (r["check"].is_object() && !r["check"]["valid"].get<bool>());
}

void remove_quietly(const std::string& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

}  // namespace

std::optional<std::string> resolve_data_dir(const std::optional<std::string>& flag,
                                            const std::function<void(const std::string&)>& note) {
  if (flag) {
    if (!fs::is_directory(*flag)) throw InputError("--data: no such folder '" + *flag + "'");
    return fs::canonical(*flag).string();
  }
  if (const char* e = std::getenv("EXSCHED_DATA"); e && *e) {
    if (fs::is_directory(e)) return fs::canonical(e).string();
    note(std::string("bench: EXSCHED_DATA='") + e + "' is not a folder: sources in the data folder are skipped");
    return std::nullopt;
  }
  const fs::path def = fs::path(EXSCHED_SOURCE_DIR) / ".." / "shared" / "instances";
  if (fs::is_directory(def)) return fs::canonical(def).string();
  return std::nullopt;
}

std::vector<std::string> suite_commands(const Suite& suite) {
  std::vector<std::string> out;
  for (const BackendEntry& b : suite.backends) {
    if (b.command.empty()) continue;
    std::string line;
    for (const std::string& a : b.command) {
      const bool plain = !a.empty() && a.find_first_of(" \t\n'\"\\$`;&|<>()*?[]{}~#") == std::string::npos;
      std::string q = a;
      if (std::any_of(a.begin(), a.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; })) {
        q = nlohmann::json(a).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);  // one line: \n, \t escaped
      } else if (!plain) {
        q = "'";
        for (char ch : a) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
        q += "'";
      }
      line += (line.empty() ? "" : " ") + q;
    }
    if (std::find(out.begin(), out.end(), line) == out.end()) out.push_back(line);
  }
  return out;
}

int run_suite(const RunOptions& opt) {
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  auto say = [](const std::string& s) { std::cerr << s << '\n'; };
  const Suite suite = read_suite(opt.suite_path);
  // A suite is code: its command entries run programs with the user's rights.
  const std::vector<std::string> commands = suite_commands(suite);
  if (!commands.empty() && !opt.allow_commands && !opt.list_only) {
    const auto first = std::find_if(suite.backends.begin(), suite.backends.end(),
                                    [](const BackendEntry& b) { return !b.command.empty(); });
    throw InputError(opt.suite_path + ": " + first->where + ".command: the suite runs its own programs (" +
                     std::to_string(commands.size()) + " command(s), first: " + commands.front() +
                     "); read them, then pass --allow-commands to run it");
  }
  const auto data = resolve_data_dir(opt.data_dir, say);
  const fs::path results(opt.results_path);
  const fs::path dir = results.has_parent_path() ? results.parent_path() : fs::path(".");

  ProblemCache problems;
  ExpandContext ctx;
  ctx.data_dir = data;
  ctx.cache_dir = (dir / "instances").string();
  ctx.shard = opt.shard;
  ctx.load = [&](const Instance& i) { return problems.get(i); };
  ctx.note = [&](const std::string& s) { say("bench: " + s); };
  const std::vector<Job> jobs = expand(suite, ctx);

  if (opt.list_only) {
    std::set<std::string> done;
    if (fs::exists(results))
      for (const auto& l : read_jsonl(results.string(), [](const std::string&) {}))
        if (l.value.contains("job") && l.value["job"].is_string()) done.insert(l.value["job"].get<std::string>());
    std::cout << "index\tjob\tfamily\tinstance\tbackend\tseed\tdone\n";
    for (const auto& j : jobs)
      std::cout << j.index << '\t' << j.id << '\t' << j.instance->family << '\t' << j.instance->id << '\t'
                << j.backend->label << '\t' << j.seed << '\t' << (done.count(j.id) ? "yes" : "no") << '\n';
    return 0;
  }

  ResultsWriter writer(results.string(), [&](const std::string& s) { say("bench: " + s); });
  std::set<std::string> done, mine;
  for (const auto& l : writer.existing())
    if (l.value.contains("job") && l.value["job"].is_string()) done.insert(l.value["job"].get<std::string>());
  std::vector<const Job*> pending;
  for (const auto& j : jobs) {
    mine.insert(j.id);
    if (!done.count(j.id)) pending.push_back(&j);
  }
  std::size_t foreign = 0;
  for (const auto& id : done) foreign += mine.count(id) ? 0 : 1;
  say("bench: suite '" + suite.name + "' shard " + std::to_string(opt.shard.k) + "/" + std::to_string(opt.shard.n) +
      ": " + std::to_string(jobs.size()) + " jobs, " + std::to_string(jobs.size() - pending.size()) +
      " already in " + results.string() + ", " + std::to_string(pending.size()) + " to run with --jobs " +
      std::to_string(opt.jobs) + (data ? ", data " + *data : ", no data folder"));
  if (foreign > 0)
    say("bench: " + std::to_string(foreign) + " record(s) in " + results.string() +
        " are not jobs of this suite and shard; kept as they are");
  if (suite.backends.front().limits.memory_mb > 0 && built_with_asan())
    say("bench: AddressSanitizer build: RLIMIT_AS left unset, memory_mb enforced on the resident size only");

  for (const std::string& c : commands) say("bench: runs command: " + c);

  const fs::path work = fs::path(results.string() + ".work");
  fs::create_directories(work);
  for (const auto& e : fs::directory_iterator(work)) remove_quietly(e.path().string());  // a killed run's leftovers

  const Provenance prov = this_machine(suite.name);
  Progress progress(pending.size(), terminal);
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < pending.size() || !running.empty()) {
    while (running.size() < opt.jobs && next < pending.size()) {
      Running r;
      r.job = pending[next++];
      r.solution = (work / (r.job->id + ".json")).string();
      r.err = (work / (r.job->id + ".err")).string();
      remove_quietly(r.solution);
      ChildSpec spec;
      spec.argv = child_argv(*r.job, r.solution);
      spec.stderr_path = r.err;
      spec.kill_after_s = r.job->limits.time_limit_s + r.job->limits.grace_s;
      spec.memory_mb = r.job->limits.memory_mb;
      r.child = std::make_unique<Child>(spec);
      running.push_back(std::move(r));
    }
    bool any = false;
    for (auto it = running.begin(); it != running.end();) {
      if (!it->child->poll()) {
        ++it;
        continue;
      }
      any = true;
      std::shared_ptr<const Problem> p;
      std::string perr;
      try {
        p = problems.get(*it->job->instance);
      } catch (const InputError& e) {
        perr = e.what();
      }
      const auto rec = make_record(*it->job, it->child->outcome(), p.get(), perr, it->solution, it->err, prov);
      writer.append(rec);
      progress.finished(describe(*it->job, rec), is_failure(rec));
      remove_quietly(it->solution);
      remove_quietly(it->err);
      it = running.erase(it);
    }
    std::string names;
    for (const auto& r : running) names += (names.empty() ? "" : ", ") + r.job->instance->id + " " + r.job->backend->label;
    progress.tick(names);
    if (!any) {
      const timespec ts{0, 5'000'000};  // 5 ms: the watchdog's resolution
      ::nanosleep(&ts, nullptr);
    }
  }
  progress.done();
  std::error_code ec;
  fs::remove(work, ec);  // only when empty
  return 0;
}

}  // namespace exsched::runner
