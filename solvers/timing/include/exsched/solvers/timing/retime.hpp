#pragma once
// Route timing applied to a Problem's route (solvers/core's Retimer): the
// visits' windows, the interval of operation, durations and travel become
// route_timing's steps; the checker decides whether the new times replace
// the old ones. docs/timing.md.
#include <span>

#include "exsched/solvers/retiming.hpp"
#include "exsched/solvers/timing/route_timing.hpp"

namespace exsched::timing {

struct RetimeSettings {
  RouteTimingOptions timing;
  double smoothing = 0.25;  // half-width (minutes) of the kink smoothing of piecewise-linear rewards
};

/// Retimes `route` on `p` (see Retimer::run): the first visit starts no
/// earlier than t_begin + travel from the robot's start, the last ends in
/// time to reach the end site by t_end; rewards of the visits the first
/// objective counts are PiecewiseCurve's of their Reward. The result replaces
/// the route only when check(p, new) is valid and its first objective is
/// strictly better than check(p, old)'s. Ipopt's CPU limit per solve is the
/// smaller of settings' and a quarter of what `deadline` has left. The
/// outcome's stats are retime_routes' (batch and route) for this one route.
RetimeOutcome retime_route(const Problem& p, const Route& route, std::span<const TimedVisit> windows,
                           const RetimeSettings& settings = {}, const Deadline* deadline = nullptr);

/// Several routes, each as retime_route times it, with one Ipopt solve for
/// all of them (time_routes); the batch's stats are `retime_runs` (Ipopt
/// solves) and `retime_iterations`, each route's `retime_starts` and
/// `retime_failures`. The CPU limit as in retime_route, for the one solve.
RetimeBatch retime_routes(std::span<const RetimeJob> jobs, const RetimeSettings& settings = {},
                          const Deadline* deadline = nullptr);

/// The Retimer "ipopt" of the registry (default settings): retime_routes.
Retimer ipopt_retimer();

}  // namespace exsched::timing
