#pragma once
// The one backend interface. A backend takes a Problem and returns a Result;
// it never prints (it logs through exsched::log) and never reads files.
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"
#include "exsched/solvers/options.hpp"

namespace exsched {

/// How a solve ended. Values are only ever appended.
enum class Status {
  optimal,      // schedule proven optimal (also when the relative-gap limit is met)
  feasible,     // a valid schedule, no optimality proof (every heuristic ends here)
  infeasible,   // proven that no schedule satisfies the hard constraints
  time_limit,   // stopped by the time limit; schedule is the incumbent if any
  unsupported,  // the backend does not handle this problem; message says why
  error,        // the backend failed; message says why; no schedule
  node_limit,   // stopped by the node or iteration limit; incumbent if any
};
const char* to_string(Status s);
std::optional<Status> status_from_string(std::string_view s);
enum class LogLevel { quiet, warning, info, debug };

struct SolveOptions {
  double time_limit_s = std::numeric_limits<double>::infinity();  // wall clock, whole solve
  std::uint64_t seed = 1;              // every random choice derives from it
  std::int64_t node_limit = -1;        // exact backends: B&B nodes; -1 none
  double relative_gap = 1e-9;          // exact backends stop when (bound-inc)/|inc| <= this
  LogLevel log_level = LogLevel::warning;
  std::optional<Schedule> incumbent;   // a valid schedule to start from (primal start)
  Params params;                       // backend-specific key=value, see Solver::options()
};

/// Time remaining before a deadline, for backends that split their budget.
class Deadline {
 public:
  explicit Deadline(double seconds);
  double remaining_s() const;
  bool expired() const { return remaining_s() <= 0.0; }
  double elapsed_s() const;

 private:
  std::chrono::steady_clock::time_point start_;
  double limit_s_;
};

struct Result {
  Status status = Status::error;
  std::string backend;
  Schedule schedule;                   // meaningful when has_schedule()
  std::vector<double> objective;       // the backend's own evaluation, per Problem::objectives
  std::optional<double> bound;         // proven bound on objective[bound_objective]
  int bound_objective = -1;
  std::map<std::string, double> stats; // counters: nodes, lp_iterations, improvements, gaps ...
  /// Anytime curve: (elapsed seconds, value of the primary optimised objective)
  /// each time the incumbent improved.
  std::vector<std::pair<double, double>> trajectory;
  double wall_time_s = 0.0;
  std::string message;                 // why unsupported / error / infeasible, or notes
};

/// True when `r.schedule` holds a schedule the checker should accept
/// (optimal, feasible, or a limit status with an incumbent).
bool has_schedule(const Result& r);

/// The Result of a solve that ends without a schedule (a bad option:
/// `error`; `unsupported`; `infeasible`): status, backend, message and the
/// wall time since `clock` started. Every backend returns these this way.
Result no_schedule(const std::string& backend, Status status, std::string message, const Deadline& clock);

struct Support {
  bool ok = true;
  std::string reason;  // when !ok
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  /// Backend-specific options (name, description, default, range).
  virtual std::vector<OptionSpec> options() const { return {}; }
  virtual Support supports(const Problem& p) const;
  /// Never throws for a valid Problem and validated options: failures are a Status.
  virtual Result solve(const Problem& p, const SolveOptions& opt) = 0;
};

}  // namespace exsched
