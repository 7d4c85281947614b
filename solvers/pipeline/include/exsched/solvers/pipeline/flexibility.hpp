#pragma once
// Section 5.1: restrict every request's window (Eq. 1), and when the requests
// cannot all be done in their restricted windows, raise the flexibility f of
// Eq. 2 by a step until they can.
#include <string>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/restrict.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

/// A required visit's window clipped to what the interval of operation allows:
/// [max(open, t_begin + travel(start, from)), min(close, t_end - duration - travel(to, end))];
/// for a team, the smallest window holding every robot's one. A team's
/// flexibility f is feasible when the team can serve the restricted windows
/// (schedule_earliest_team: each request by one robot).
Window effective_window(const Problem& p, VisitId v);

struct FlexibilityParams {
  RestrictParams restrict;  // minlength, resolution
  double flex_step = 0.1;   // f is raised by this much at a time (the paper's delta)
  /// Safety cap on the number of f values tried before falling back to the
  /// effective windows themselves.
  int max_steps = 100000;
};

struct RestrictedRequests {
  /// optimal: the requests fit their restricted windows `windows` (f found);
  /// infeasible: not even the unrestricted windows fit; node_limit /
  /// time_limit: a feasibility test was cut short.
  Status status = Status::error;
  std::vector<TimedVisit> windows;  // one per required visit, in visit order
  double f = 0.0;                   // the final flexibility
  int f_values_tried = 0;
  bool fell_back_to_full = false;  // Eq. 2 never fitted; the effective windows were used
  std::int64_t nodes = 0;          // feasibility-search nodes, all tests together
  std::string message;
};

/// f = 0, flex_step, 2 flex_step, ...: the first value at which the required
/// visits are jointly feasible in their Eq. 2 windows (tested with
/// schedule_earliest in first-feasible mode). Values of f at which no window
/// changes are skipped (Eq2Search::best reports where the argmax changes), so
/// the result equals the plain loop's. When Eq. 2's windows stop changing
/// before they fit (rewards of zero on part of a window keep Eq. 2 from ever
/// taking the whole window), the effective windows are tried last.
RestrictedRequests restrict_requests(const Problem& p, const FlexibilityParams& params,
                                     const EarliestOptions& search);

}  // namespace exsched
