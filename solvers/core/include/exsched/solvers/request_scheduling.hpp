#pragma once
// Section 5.1, step 2, as an interface: schedule a set of visits "as early as
// possible" -- all of them, each inside its own window, minimising the sum of
// their start times (the paper's soft constraint 2), from the robot's start
// at t_begin and able to reach its end site by t_end. The pipeline and the
// `random` baseline call a RequestScheduler; the registry hands them the
// implementations (the exact order search of solvers/pipeline, the request
// MIP of solvers/mip), so neither layer includes the other.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

/// One visit to schedule, with the start window to use (e.g. a restricted one).
struct TimedVisit {
  VisitId visit{};
  Time open = 0.0;
  Time close = 0.0;
};

struct EarliestOptions {
  std::int64_t node_limit = -1;        // search nodes; -1: none
  const Deadline* deadline = nullptr;  // checked every 256 nodes; nullptr: none
  bool first_feasible = false;         // stop at the first complete schedule (a feasibility test)
};

struct EarliestResult {
  /// optimal: the minimum sum of start times; feasible: first_feasible found one;
  /// infeasible: proven that no order fits; node_limit / time_limit: stopped,
  /// `route` is the best found (possibly empty); error: bad input (message).
  Status status = Status::error;
  std::vector<ScheduledVisit> route;  // in visiting order
  /// A team's robot (index in Problem::robots) of each entry of `route`, which
  /// is then grouped by robot (robot 0 first), each robot's visits in visiting
  /// order; empty for one robot.
  std::vector<std::size_t> robot;
  double start_sum = 0.0;
  std::int64_t nodes = 0;   // search nodes expanded
  std::int64_t orders = 0;  // complete orders reached
  std::string message;
};

/// `r.route` split into `robots` routes (one robot: the route itself).
inline std::vector<std::vector<ScheduledVisit>> routes_by_robot(const EarliestResult& r, std::size_t robots) {
  std::vector<std::vector<ScheduledVisit>> out(robots);
  for (std::size_t k = 0; k < r.route.size(); ++k) out[r.robot.empty() ? 0 : r.robot[k]].push_back(r.route[k]);
  return out;
}

/// A named implementation of step 2 (the values of the option request-solver).
struct RequestScheduler {
  std::string name;
  std::string description;  // one line
  std::function<EarliestResult(const Problem&, std::span<const TimedVisit>, const EarliestOptions&)> run;
};

}  // namespace exsched
