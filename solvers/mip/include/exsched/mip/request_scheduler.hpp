#pragma once
// The request-scheduling MIP behind the RequestScheduler interface: a drop-in
// for schedule_earliest() (solvers/pipeline), used for `--opt
// request-solver=mip` and by the `random` baseline to place its tasks with
// the requests.
#include <span>

#include <vector>

#include "exsched/mip/reference.hpp"
#include "exsched/solvers/request_scheduling.hpp"

namespace exsched {

enum class MipEngine {
  ours,  // our branch-and-bound
  cbc,   // the same model through CBC
  glpk,  // the same model through GLPK
};

/// Schedules every visit of `visits` inside its given window, minimising the
/// sum of start times (RequestModel). Same contract as schedule_earliest():
/// status optimal / feasible (first_feasible) / infeasible / node_limit /
/// time_limit / error; route in visiting order at earliest starts (a team:
/// grouped by robot, EarliestResult::robot, as schedule_earliest_team); nodes =
/// branch-and-bound nodes; orders = 0. When the travel times break the
/// triangle inequality on these visits the MIP would be stricter than the
/// problem, so the exact order search schedule_earliest() answers instead
/// (the message says so).
EarliestResult schedule_earliest_mip(const Problem& p, std::span<const TimedVisit> visits,
                                     const EarliestOptions& options = {},
                                     MipEngine engine = MipEngine::ours);

/// The request MIP as RequestScheduler entries (request-solver values mip,
/// cbc and glpk), for the registry to hand the pipeline and `random`.
std::vector<RequestScheduler> mip_request_schedulers();

/// Solves any MipModel with the chosen engine (no cuts, no heuristic).
mip::MipResult solve_with_engine(const mip::MipModel& model, MipEngine engine,
                                 const mip::ReferenceOptions& options);

}  // namespace exsched
