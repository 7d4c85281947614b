#pragma once
// The reference solvers on exactly our models, through their own APIs:
// GLPK (glp_simplex for LPs, glp_intopt for MIPs) and CBC (CbcMain1).
// Both run single-threaded with their output silenced.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exsched/mip/lp_model.hpp"
#include "exsched/mip/mip_model.hpp"

namespace exsched::mip {

struct ReferenceOptions {
  double time_limit_s = kInf;
  double relative_gap = 1e-9;
  std::int64_t node_limit = -1;
  std::optional<std::vector<double>> incumbent;  // a feasible start, when known
};

/// GLPK's primal simplex on an LP (presolve off). Only status, objective and x are set.
MipResult glpk_solve_lp(const LpModel& lp);
/// GLPK's branch-and-cut: glp_simplex on the relaxation, then glp_intopt
/// (presolver off, so that the start reaches its heuristic callback).
MipResult glpk_solve_mip(const MipModel& model, const ReferenceOptions& options);
/// CBC (CbcMain1) with one thread; the time limit is a wall-clock deadline from
/// the call, enforced inside its LP solves by event handlers.
MipResult cbc_solve_mip(const MipModel& model, const ReferenceOptions& options);

}  // namespace exsched::mip
