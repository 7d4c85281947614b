#pragma once
// `exsched solve INSTANCE --write-model F.mps`: the model our MIP backends
// solve for this problem, in MPS, for any outside solver.
#include <string>

#include "exsched/problem/problem.hpp"

namespace exsched {

/// Writes to `path`: for a problem without required visits, the gap
/// orienteering model that `mip`, `cbc` and `glpk` solve; otherwise the
/// request-scheduling model of its required visits in their full windows
/// (the pipeline's step 2 before any window restriction). Returns a one-line
/// description ("gap orienteering model: 412 columns, 230 rows"). Throws
/// InputError naming the path when the problem has no such model or the file
/// cannot be written. `formulation` is the gap model's start-time
/// formulation as the backends' option names it: time-flow (also for auto,
/// as cbc and glpk build it), or big-m (also for budget: the budget
/// formulation needs our subtour separation and has no MPS form); anything
/// else is an InputError. `window_split` is
/// the backends' option of that name (0: off).
std::string write_model_mps(const Problem& p, const std::string& path, const std::string& formulation = "auto",
                            double window_split = 0.0);


}  // namespace exsched
