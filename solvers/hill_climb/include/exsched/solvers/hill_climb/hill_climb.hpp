#pragma once
// Algorithm 1 of the paper (Section 5.2.2): greedy hill-climbing on the task
// graph of one interval of exploration (a Problem without required visits).
//
// From the robot's start at t_begin, every step gives each optional visit
// ("task") the marginal reward
//     R(task) / (D(last, task) + wait + dur(task))
// and appends the best one; it stops when no marginal is > 0. A task gets -inf
// when it is on the path, is in the mutex group of a task on the path, or
// cannot be done and still reach the end site by t_end (line 6).
//   * R(task) is the task's AVERAGE reward over the gap [t_begin, t_end]
//     (Section 5.2.1); with `reward_at_start` it is reward(start) instead (the
//     paper's future work, Section 7).
//   * Time windows (our extension, so that OPTW files run directly): the task
//     starts at max(arrival, window_open); it is excluded when that is after
//     window_close. The waiting time is part of the cost in the denominator,
//     since waiting uses the gap's time exactly as travel does.
//   * A task of zero cost (same site, no wait, zero duration) with R > 0 has
//     marginal +inf: it is free, so it is taken (the lowest index first);
//     with R <= 0 its marginal is 0 and it is never taken.
//   * Ties: the lowest visit index wins (marginals are compared as
//     doubles, strictly, in index order).
//   * Teams (our extension): one task graph per robot (its own start, end
//     and interval, so its own exclusions and gap averages). Every step takes,
//     over all robots, each robot's best next task as above, and extends the
//     robot whose best marginal is the largest (ties: the lowest robot
//     index); the task and its mutex group leave every robot's graph. The
//     loop ends when no robot has a marginal > 0. One robot: Algorithm 1.
#include <optional>
#include <string>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

/// Why a task's marginal reward is -inf (or `none` when it is finite/+inf).
enum class Exclusion : unsigned char {
  none,
  on_path,        // already scheduled
  mutex,          // a task of its mutex group is on the path
  window_closed,  // it would start after its window closes
  no_time,        // it could not reach the end site by t_end afterwards
};
const char* to_string(Exclusion e);

struct HillClimbOptions {
  bool reward_at_start = false;  // R = reward(start) instead of the gap average
};

struct TaskMarginal {
  VisitId task{};
  double value = 0.0;  // -inf when excluded
  Exclusion reason = Exclusion::none;
};

/// One iteration of the loop (lines 5-18) for one robot: where it is, every
/// task's marginal in visit order, and the task appended (none: this robot was
/// not extended). A team's step has one entry per robot still open, in robot
/// order; `chosen` is set on the extended robot's entry only.
struct HillClimbStep {
  SiteId at{};
  Time time = 0.0;
  std::vector<TaskMarginal> marginals;
  std::optional<VisitId> chosen;
  std::size_t robot = 0;  // index in Problem::robots
};

struct HillClimbOutcome {
  std::vector<Route> routes;  // per robot: tasks in order, each at its start time
  double reward = 0.0;     // sum of reward(start) over the routes
  int steps = 0;           // iterations of the loop
  bool timed_out = false;  // the deadline stopped it; the route is still valid
};

/// Runs Algorithm 1 on `gap` (its robots' start/end/interval; its optional
/// visits are the tasks; required visits are ignored). `trace`, when given,
/// receives every step. `deadline`, when given, is checked once per step.
HillClimbOutcome hill_climb(const Problem& gap, const HillClimbOptions& options = {},
                            std::vector<HillClimbStep>* trace = nullptr, const Deadline* deadline = nullptr);

/// "step 1 at L1 t=0: T12 0.4, T21 0.2, T31 -inf (no time), ... -> T12"; a
/// team's entries name the robot ("step 1 robot2 at L1 ...").
std::string format_step(const Problem& gap, const HillClimbStep& step, int number);

}  // namespace exsched
