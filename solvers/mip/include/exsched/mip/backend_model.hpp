#pragma once
// The model an exact backend would build, for `exsched solve --write-model`:
// the backends own their options, so they read --opt values here, not the CLI.
#include <string>

#include "exsched/problem/problem.hpp"
#include "exsched/solvers/options.hpp"

namespace exsched {

/// write_model_mps (write_model.hpp) with the formulation and window split
/// that `backend` would build from `params` (its --opt values, read through
/// its own option table; cbc's model for a backend that is not mip, cbc or
/// glpk). Throws InputError as write_model_mps does.
std::string write_gap_backend_model(const Problem& p, const std::string& path, const std::string& backend,
                                    const Params& params);

}  // namespace exsched
