#include "exsched/solvers/solver.hpp"

#include <iostream>
#include <mutex>
#include <new>

#include "exsched/solvers/log.hpp"

namespace exsched {

const char* to_string(Status s) {
  switch (s) {
    case Status::optimal: return "optimal";
    case Status::feasible: return "feasible";
    case Status::infeasible: return "infeasible";
    case Status::time_limit: return "time_limit";
    case Status::unsupported: return "unsupported";
    case Status::error: return "error";
    case Status::node_limit: return "node_limit";
  }
  return "?";
}

std::optional<Status> status_from_string(std::string_view s) {
  for (auto st : {Status::optimal, Status::feasible, Status::infeasible, Status::time_limit,
                  Status::unsupported, Status::error, Status::node_limit})
    if (s == to_string(st)) return st;
  return std::nullopt;
}

bool has_schedule(const Result& r) {
  switch (r.status) {
    case Status::optimal:
    case Status::feasible:
      return true;
    case Status::time_limit:
    case Status::node_limit:
      return !r.schedule.routes.empty();
    default:
      return false;
  }
}

Result no_schedule(const std::string& backend, Status status, std::string message) {
  Result r;
  r.status = status;
  r.backend = backend;
  r.message = std::move(message);
  return r;
}

Result Solver::solve(const Problem& p, const SolveOptions& opt) {
  const Deadline clock(opt.time_limit_s);
  Result r;
  try {
    validate_params(name(), options(), opt.params);
    if (const Support s = supports(p); !s.ok) {
      r = no_schedule(name(), Status::unsupported, s.reason);
    } else {
      r = solve_checked(p, opt, clock);
      if (has_schedule(r) && r.objective.size() != p.objectives.size())
        r = no_schedule(name(), Status::error,
                        "internal: the backend reported " + std::to_string(r.objective.size()) +
                            " objective values for " + std::to_string(p.objectives.size()) + " objectives");
    }
  } catch (const InputError& e) {
    r = no_schedule(name(), Status::error, e.what());
  } catch (const std::bad_alloc&) {
    r = no_schedule(name(), Status::error, "out of memory");
  } catch (const std::exception& e) {
    r = no_schedule(name(), Status::error, std::string("internal error: ") + e.what());
  }
  r.backend = name();
  r.wall_time_s = clock.elapsed_s();
  return r;
}

Support Solver::supports(const Problem&) const { return {}; }

Deadline::Deadline(double seconds) : start_(std::chrono::steady_clock::now()), limit_s_(seconds) {}
double Deadline::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}
double Deadline::remaining_s() const { return limit_s_ - elapsed_s(); }

namespace {
std::mutex g_log_mutex;
std::function<void(LogLevel, const std::string&)> g_sink;
const char* level_name(LogLevel l) {
  switch (l) {
    case LogLevel::quiet: return "quiet";
    case LogLevel::warning: return "warning";
    case LogLevel::info: return "info";
    case LogLevel::debug: return "debug";
  }
  return "?";
}
}  // namespace

void set_log_sink(std::function<void(LogLevel, const std::string&)> sink) {
  std::lock_guard lock(g_log_mutex);
  g_sink = std::move(sink);
}

void log(LogLevel threshold, LogLevel level, const std::string& message) {
  if (level == LogLevel::quiet || static_cast<int>(level) > static_cast<int>(threshold)) return;
  std::lock_guard lock(g_log_mutex);
  if (g_sink) {
    g_sink(level, message);
  } else {
    std::cerr << "[" << level_name(level) << "] " << message << '\n';
  }
}

}  // namespace exsched
