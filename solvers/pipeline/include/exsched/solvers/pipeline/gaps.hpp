#pragma once
// Section 5.2: with the requests fixed, the intervals of exploration between
// them ("gaps"), each made its own Problem of optional visits only.
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

/// Interval of exploration k: from the end of request k-1 (its `to` site at
/// start + duration; for k = 0 the robot's start at t_begin) to the start of
/// request k (its `from` site at its start; for the last gap the robot's end at t_end).
struct Gap {
  SiteId from{};
  Time t_begin = 0.0;
  SiteId to{};
  Time t_end = 0.0;
  std::size_t robot = 0;  // whose gap (index in Problem::robots)
  std::size_t index = 0;  // team_gaps: its place among that robot's gaps (k above)
};

/// The n + 1 gaps around n requests given in visiting order, of robot `robot`.
std::vector<Gap> gaps_between(const Problem& p, const std::vector<ScheduledVisit>& requests, std::size_t robot = 0);

/// A team's gaps: every robot's gaps around its own requests (requests[r]:
/// robot r's, in visiting order), all in the order they begin (ties: the
/// lower robot index; one robot: gaps_between's order). The pipeline fills
/// them in this order, so every robot's early gaps come before anyone's late ones.
std::vector<Gap> team_gaps(const Problem& p, const std::vector<std::vector<ScheduledVisit>>& requests);

/// What earlier gaps (and the requests) have used up.
struct UsedVisits {
  std::vector<char> visit;  // per parent visit
  std::set<int> mutex;      // groups already taken
  explicit UsedVisits(const Problem& p);
  void take(const Problem& p, VisitId v);
};

struct GapProblem {
  Problem problem;              // sub-problem: optional visits only
  std::vector<VisitId> parent;  // sub visit index -> parent visit id
};

/// One gap as a Problem: the parent's sites, the SAME shared travel matrix
/// (no copy), the gap's robot over the gap, objectives [optional_reward
/// "exploration_reward"], and the parent's optional visits that are not used
/// yet, not in a used mutex group, and that could fit the gap on their own
/// (the others would only ever be excluded by any gap backend).
GapProblem make_gap_problem(const Problem& p, const Gap& gap, const UsedVisits& used);

/// Every gap of an interval as the pipeline forms it with its default options
/// (Eqs. 1-2 with the default minlength, flex-step and resolution; the requests
/// as early as possible by the exact order search), for the tools that solve
/// the gaps one by one outside the pipeline (benchmarks).
struct IntervalGaps {
  Status status = Status::optimal;   // not optimal: steps 1-2 failed, `message` says why, no gaps
  std::string message;
  std::vector<ScheduledVisit> requests;  // the scheduled requests, in visiting order
  std::vector<std::size_t> robot;        // a team's robot per request (EarliestResult::robot)
  std::vector<Gap> gaps;             // requests.size() + robots gaps, in team_gaps' order
  std::vector<GapProblem> problems;  // problems[k] is gaps[k] (possibly without visits)
};

/// Visits that a gap's schedule took (parent ids), so that later gaps do not
/// offer them (or their mutex groups) again.
using GapFill = std::function<std::vector<VisitId>(const GapProblem&)>;

/// Builds the gaps in time order. Without `fill`, only the requests count as
/// used (every gap sees every other optional visit); with it, each gap is
/// built after `fill` has been called on the ones before it, as the pipeline
/// does with its gap backend's schedules.
IntervalGaps interval_gaps(const Problem& p, const GapFill& fill = {});

}  // namespace exsched
