#pragma once
// Retiming as an interface: keep a route's order, choose its start times.
// The pipeline calls a Retimer on every gap backend's returned tour (option
// `retime`) and on the requests (option `request-timing`); the registry hands
// it the implementations (the Ipopt route timing of solvers/timing), so the
// core and the pipeline never link a nonlinear solver themselves.
#include <functional>
#include <map>
#include <span>
#include <string>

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

/// A named retiming implementation. `run(p, route, windows, deadline)` keeps
/// the order of `route` (one robot, p.robots[0]), moves its visits' starts
/// inside their windows — `windows` overrides the windows of the visits it
/// names (e.g. the restricted request windows), empty: the visits' own — and
/// maximises the reward of the problem's first objective (optional visits for
/// optional_reward, required ones for required_reward, all for total_reward;
/// not applicable to the other objectives). Never throws for a valid route.
struct Retimer {
  std::string name;
  std::string description;  // one line
  std::function<RetimeOutcome(const Problem&, const Route&, std::span<const TimedVisit>, const Deadline*)> run;
};

}  // namespace exsched
