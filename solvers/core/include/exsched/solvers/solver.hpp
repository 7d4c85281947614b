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
  std::int64_t node_limit = -1;        // exact backends: B&B nodes; heuristics: iterations; -1 none
  /// Heuristics with an improvement loop: stop after this many iterations in
  /// a row without a better incumbent (-1: the backend's own option decides).
  std::int64_t idle_limit = -1;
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

/// The Result of a solve that ends without a schedule (`unsupported`,
/// `infeasible`, `error`): status, backend and message; Solver::solve fills
/// the wall time.
Result no_schedule(const std::string& backend, Status status, std::string message);

struct Support {
  bool ok = true;
  std::string reason;  // when !ok
};

/// The backend contract. A caller runs `solve`, which is the same for every
/// backend: it starts the clock (everything the backend does, model building
/// and primal starts included, counts against SolveOptions::time_limit_s),
/// validates `params` against options() (a bad key or value: `error` with a
/// one-line message), checks supports() (`unsupported` with the reason), then
/// calls the backend's own solve_checked. It fills Result::backend and
/// Result::wall_time_s, turns an exception into `error` (never a crash), and
/// rejects a result whose objective vector does not match the problem.
/// Backends derive from Backend<Options> below, not from Solver directly.
class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  /// Backend-specific options (key, description, default, range).
  virtual const std::vector<OptionSpec>& options() const = 0;
  virtual Support supports(const Problem& p) const;
  /// Never throws: failures are a Status.
  Result solve(const Problem& p, const SolveOptions& opt);

 private:
  /// `opt.params` valid, `p` supported, `clock` running since solve() was called.
  virtual Result solve_checked(const Problem& p, const SolveOptions& opt, const Deadline& clock) = 0;
};

/// A backend with typed options: `table()` binds every field of `Options` to
/// its key, and `do_solve` receives the filled struct.
template <class Options>
class Backend : public Solver {
 public:
  const std::vector<OptionSpec>& options() const final { return table().specs(); }

 protected:
  virtual const OptionTable<Options>& table() const = 0;
  virtual Result do_solve(const Problem& p, const SolveOptions& opt, const Options& o, const Deadline& clock) = 0;

 private:
  Result solve_checked(const Problem& p, const SolveOptions& opt, const Deadline& clock) final {
    return do_solve(p, opt, table().values(opt.params), clock);
  }
};

/// The options of a backend that has none.
struct NoOptions {};

}  // namespace exsched
