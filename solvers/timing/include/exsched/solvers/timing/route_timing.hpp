#pragma once
// Route timing: the visits of one route in a fixed order, choose their start
// times to maximise the sum of time-dependent rewards. docs/timing.md.
//
//   max  sum_i f_i(s_i)
//   s.t. lo_i <= s_i <= hi_i                 (window; the first and last also
//                                            carry the interval's start/end)
//        s_{i+1} - s_i >= sep_i              (duration + travel to the next)
//
// Solved by Ipopt (C++ TNLP) from several starts; see time_route() and, for
// several routes in one solve, time_routes().
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "exsched/problem/types.hpp"
#include "exsched/solvers/timing/curve.hpp"

namespace exsched::timing {

struct TimedStep {
  Time lo = -kInfTime;      // earliest start
  Time hi = kInfTime;       // latest start
  Time sep = 0.0;           // the next step starts at least this long after this one (unused for the last)
  const Curve* reward = nullptr;  // nullptr: no reward (the visit still moves)
};

enum class Hessian { exact, limited_memory };

struct RouteTimingOptions {
  Hessian hessian = Hessian::exact;
  int max_iter = 100;              // Ipopt iterations per start
  double max_cpu_s = 1.0;          // Ipopt CPU seconds per start (callers pass the remaining deadline)
  double tol = 1e-8;               // Ipopt's tol (docs/timing.md)
  int grid_points = 48;            // coarse grid of the widest window, for the grid-DP start
  bool polish = true;              // after Ipopt, try the curves' kinks near each start
  /// Tests only: a value f_i returns NaN at (the failure path of an invalid number).
  bool inject_nan = false;
};

struct RouteTimingResult {
  std::vector<Time> starts;   // the best found (the given ones when nothing is better)
  double value = 0.0;         // sum of exact rewards at `starts`
  double given_value = 0.0;   // ... at the given starts
  bool improved = false;      // strictly better than the given starts
  bool fell_back = false;     // every Ipopt start failed: `starts` are the given ones
  int starts_solved = 0;      // starts given to Ipopt
  int failures = 0;           // ... whose solve did not converge (or met a NaN, a limit, restoration failure)
  int runs = 0;               // Ipopt solves this route took part in
  std::int64_t iterations = 0;  // their iterations (shared with the other routes of a batch)
  std::string message;        // the last failure's Ipopt status, or why nothing was done
};

/// Bounds tightened along the chain (lo forward, hi backward); false when no
/// start times fit (then nothing is timed).
bool propagate_bounds(std::vector<TimedStep>& steps);

/// The sum of exact rewards at `starts`.
double route_value(std::span<const TimedStep> steps, std::span<const Time> starts);

/// True when `starts` fit every bound and separation within `tol`.
bool route_feasible(std::span<const TimedStep> steps, std::span<const Time> starts, double tol = 1e-9);

/// Exact dynamic program for the fixed order over a grid: step i may start at
/// lo_i + k * step (k = 0, 1, ...) or at hi_i; best sum of exact rewards.
/// O(total grid points). `steps` must be propagated. Empty when infeasible.
struct GridDpResult {
  std::vector<Time> starts;
  double value = -std::numeric_limits<double>::infinity();
};
GridDpResult grid_dp(std::span<const TimedStep> steps, double step);

/// Ipopt from up to four starts — `given` (when feasible), the earliest, the
/// latest, and the grid DP's best point on a grid of grid_points over the
/// widest window — each followed by a feasibility repair (forward pass) and
/// the kink polish; the best exact value wins and replaces `given` only when
/// strictly better. Starts whose solve Ipopt does not report as converged
/// are discarded (counted in `failures`); when every start is discarded the
/// result is `given` with `fell_back`. Nothing is solved when the windows
/// leave no slack, the rewards are constant or no times fit. Never throws
/// for finite input. time_routes with one job.
RouteTimingResult time_route(std::span<const TimedStep> steps, std::span<const Time> given,
                             const RouteTimingOptions& options = {});

/// One route for time_routes: its steps and given start times (empty: the
/// earliest); both must outlive the call.
struct RouteTimingJob {
  std::span<const TimedStep> steps;
  std::span<const Time> given;
};

struct RouteTimingBatch {
  std::vector<RouteTimingResult> routes;  // one per job, in order
  int solves = 0;                         // Ipopt solves for the whole batch
  std::int64_t iterations = 0;            // their iterations
};

/// Routes timed as time_route times each, with every start of every route
/// in one Ipopt solve (the NLP is separable: stacked copies, one per start).
/// When that solve does not converge for a reason other than its CPU limit,
/// each start is solved alone, so one failing start costs only itself.
RouteTimingBatch time_routes(std::span<const RouteTimingJob> jobs, const RouteTimingOptions& options = {});

}  // namespace exsched::timing
