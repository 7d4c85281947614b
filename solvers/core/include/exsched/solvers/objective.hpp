#pragma once
// The solvers' own evaluation of a schedule (Result::objective). The checker
// recomputes it independently; tests compare the two.
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"

namespace exsched {

/// One value per Problem::objectives, rewards taken at the scheduled starts.
std::vector<double> evaluate_objectives(const Problem& p, const Schedule& s);

}  // namespace exsched
