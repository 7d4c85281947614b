#pragma once
// Retiming as an interface: keep a route's order, choose its start times.
// The pipeline calls a Retimer on every gap backend's returned tours (option
// `retime`, all gaps of a solve at once) and on the requests (option
// `request-timing`); the registry hands it the implementations (the Ipopt
// route timing of solvers/timing), so the core and the pipeline never link a
// nonlinear solver themselves.
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"
#include "exsched/solvers/request_scheduling.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

struct RetimeOutcome {
  /// The route to use: the retimed one when `replaced`, else the given one.
  Route route;
  /// True only when the new times are checker-valid and strictly better on the
  /// reward the problem's first objective sums.
  bool replaced = false;
  /// The solver gave up on every start (no convergence, a NaN, restoration
  /// failure, a limit): `route` is the given one.
  bool fell_back = false;
  double gain = 0.0;  // reward after - reward before (0 unless replaced)
  std::map<std::string, double> stats;  // runs, failures, iterations ...
  std::string message;                  // why it fell back or was not applicable
};

/// One route to retime: `route` on `problem` (one robot, problem->robots[0]),
/// `windows` overriding the windows of the visits it names (e.g. the
/// restricted request windows), empty: the visits' own. All three must
/// outlive the call.
struct RetimeJob {
  const Problem* problem = nullptr;
  const Route* route = nullptr;
  std::span<const TimedVisit> windows;
};

struct RetimeBatch {
  std::vector<RetimeOutcome> routes;    // one per job, in order
  std::map<std::string, double> stats;  // of the batch as a whole (solver calls, iterations ...)
};

/// A named retiming implementation. `run(jobs, deadline)` keeps the order of
/// each job's route, moves its visits' starts inside their windows and
/// maximises the reward of its problem's first objective (optional visits
/// for optional_reward, required ones for required_reward, all for
/// total_reward; not applicable to the other objectives). The jobs are
/// independent: several at once only let the implementation share its work
/// (one solver call for all). Never throws for valid routes.
struct Retimer {
  std::string name;
  std::string description;  // one line
  std::function<RetimeBatch(std::span<const RetimeJob>, const Deadline*)> run;
};

}  // namespace exsched
