#pragma once
// Executing one interval's schedule in the simulated world (Section 6.1): the
// robot observes every door it passes, travelling or exploring, drawn from the
// truth at that minute, and a delivery succeeds when the door is open.
#include <random>
#include <span>

#include "exsched/problem/office/building.hpp"
#include "exsched/problem/office/door_model.hpp"
#include "exsched/problem/office/door_learner.hpp"
#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"

namespace exsched::sim {

struct Execution {
  int travel = 0;                   // doors passed on the way between places
  int explore = 0;                  // doors passed traversing a hallway as an exploration task
  int deliver = 0;                  // request doors seen at the delivery
  int tasks = 0;                    // optional visits (exploration tasks) in the schedule
  int deliveries = 0;               // required visits executed
  int delivered = 0;                // ... to an open door
  double expected_delivered = 0.0;  // sum of the true probability at each delivery's start
};

/// Executes `s` on `p` (built by make_interval_problem with the interval's
/// minute 0 at `t0`; `s` must pass check(p, s)):
/// - every required visit v (a delivery at a door, visit index < number of
///   requests) succeeds iff delivery_uniforms[v] < truth.p_open(door, start - t0);
/// - every door in doors_passed(b, p, s) is observed at its time - t0 and
///   stored in `learner`: a delivery's own door shows the delivery's outcome
///   (the door is open exactly when the message is delivered); every other
///   pass draws open with probability truth.p_open from `observations`, one
///   uniform per pass in the order doors_passed lists them.
/// `delivery_uniforms` needs one value in [0, 1) per required visit, indexed
/// by visit (InputError when too short).
Execution execute_interval(const office::Building& b, const Problem& p, const Schedule& s, Time t0,
                           const office::Truth& truth, std::span<const double> delivery_uniforms,
                           std::mt19937_64& observations, office::DoorLearner& learner);

}  // namespace exsched::sim
