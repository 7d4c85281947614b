#pragma once
// Section 5.1, step 2: schedule a set of visits "as early as possible" — all
// of them, each inside its own window, minimising the sum of their start times
// (the paper's soft constraint 2), from the robot's start at t_begin and able
// to reach its end site by t_end. Used for the requests by the pipeline and,
// with 4 to 7 exploration tasks added, by the `random` baseline (Section 6.2).
#include <span>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"
#include "exsched/solvers/request_scheduling.hpp"

namespace exsched {

/// Exact depth-first branch-and-bound over visiting orders. For a fixed order
/// the earliest-start propagation (start = max(open, free + travel)) is optimal,
/// because every later start is non-decreasing in every earlier one. Pruning:
/// a visit that can no longer start in its window or no longer reach the end;
/// a lower bound (partial sum + each remaining visit's earliest possible start,
/// valid without the triangle inequality); and, for up to 24 visits, dominance
/// between partial orders with the same visited set and last visit.
/// Two visits of one mutex group cannot both be scheduled: infeasible.
/// A team (more than one robot) goes to schedule_earliest_team.
EarliestResult schedule_earliest(const Problem& p, std::span<const TimedVisit> visits,
                                 const EarliestOptions& options = {});

/// The same search for a team: every visit is done by exactly one robot, and
/// each node branches on a robot and a visit (the visit appended to that
/// robot's order, at its earliest start there). Robots with the same start,
/// end and interval are interchangeable: only the first unused one of such a
/// class is offered (symmetry breaking), and visits are appended in
/// non-decreasing order of their starts (every schedule is still reached,
/// once per interleaving of equal starts only). The lower bound adds, per
/// remaining visit, its earliest possible start over all robots and not
/// before the last start appended; no dominance memo.
/// The result's `route` is grouped by robot (EarliestResult::robot).
EarliestResult schedule_earliest_team(const Problem& p, std::span<const TimedVisit> visits,
                                      const EarliestOptions& options = {});

/// The checks both searches make first: a visit listed twice (error) or two
/// visits of one mutex group (infeasible) fill `r` and return false.
bool check_visit_set(const Problem& p, std::span<const VisitId> ids, EarliestResult& r);

}  // namespace exsched
