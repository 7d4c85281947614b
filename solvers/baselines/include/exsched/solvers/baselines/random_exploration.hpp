#pragma once
// The paper's random exploration baseline (Section 6.2): restrict the requests'
// windows (Eqs. 1-2), draw 4 to 7 exploration tasks at random, and schedule
// them together with the requests as early as possible (minimum sum of all
// start times). When no such schedule exists, the requests alone. A team
// draws the same 4 to 7 tasks in all and schedules them with the requests by
// the team search, which gives each to the robot that lets the sum of start
// times be least (a task is done by one robot; a robot may get none). The
// factory is make_random_exploration(), named in the registry.
#include <cstdint>
#include <random>
#include <vector>

#include "exsched/problem/problem.hpp"

namespace exsched {

/// Uniform integer in [0, n) from a 64-bit engine by rejection (portable:
/// std::uniform_int_distribution differs between standard libraries).
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n);

/// Draws k uniform in [min_tasks, max_tasks], then takes optional visits in a
/// uniformly random order (Fisher-Yates with uniform_below), skipping any whose
/// mutex group is already taken (by a required visit or an earlier pick) and
/// any that cannot fit on its own in any robot's interval of operation, until k are
/// taken or none is left. Same engine state -> same choice.
std::vector<VisitId> draw_random_tasks(const Problem& p, std::mt19937_64& rng, int min_tasks, int max_tasks);

}  // namespace exsched
