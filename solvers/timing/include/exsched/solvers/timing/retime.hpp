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
/// strictly better than check(p, old)'s. Ipopt's CPU limit per start is the
/// smaller of settings' and a quarter of what `deadline` has left.
RetimeOutcome retime_route(const Problem& p, const Route& route, std::span<const TimedVisit> windows,
                           const RetimeSettings& settings = {}, const Deadline* deadline = nullptr);

/// The Retimer "ipopt" of the registry (default settings).
Retimer ipopt_retimer();

}  // namespace exsched::timing
