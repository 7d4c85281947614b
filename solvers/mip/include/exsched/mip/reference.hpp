#pragma once
// The reference solvers on exactly our models, through their C APIs:
// GLPK (glp_simplex for LPs, glp_intopt for MIPs) and CBC (Cbc_C_Interface).
// Both run single-threaded with their output silenced.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exsched/mip/lp_model.hpp"
#include "exsched/mip/mip_model.hpp"

namespace exsched::mip {

/// How a MIP solve ended (ours and the references share it).
enum class MipStatus {
  optimal,     // proven optimal (within the relative gap)
  infeasible,  // proven infeasible
  unbounded,   // the relaxation is unbounded
  time_limit,  // stopped by the time limit; x is the incumbent when has_solution
  node_limit,  // stopped by the node limit; x is the incumbent when has_solution
  error,       // the solver failed; message says why
};
const char* to_string(MipStatus s);

struct MipResult {
  MipStatus status = MipStatus::error;
  bool has_solution = false;
  std::vector<double> x;           // the incumbent
  double objective = 0.0;          // of the incumbent, in the model's (minimisation) form
  double bound = -kInf;            // proven lower bound, minimisation form
  std::int64_t nodes = 0;
  std::int64_t lp_iterations = 0;
  std::string message;
};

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
/// CBC (Cbc_solve) with one thread.
MipResult cbc_solve_mip(const MipModel& model, const ReferenceOptions& options);

}  // namespace exsched::mip
