#pragma once
// The two simplex loops on a SimplexState. Both use the state's work bounds
// and work costs; the driver (lp_solver.cpp) chooses phases and bounds.
#include "lp/simplex_state.hpp"

namespace exsched::mip::detail {

/// Dual simplex from a dual feasible basis (reduced costs sign-correct for the
/// nonbasic statuses, up to dual_tol). Pricing by dual steepest edge, the
/// bound-flipping ratio test with Harris' two passes, cost shifting for the
/// small dual infeasibilities Harris admits.
/// done: primal feasible (optimal for the work costs); infeasible: a row
/// whose infeasibility no nonbasic variable can reduce (a dual ray).
RunResult run_dual(SimplexState& s);

/// Primal simplex. phase1: minimises the sum of bound violations of the
/// basic variables (composite phase 1); done means primal feasible, infeasible
/// means a positive minimum. Otherwise phase 2 from a primal feasible basis:
/// done = optimal for the work costs, unbounded = a ray of decreasing cost.
/// Dantzig pricing, Harris ratio test, bound flips of the entering variable.
RunResult run_primal(SimplexState& s, bool phase1);

/// Dual steepest-edge weights after basis position r is replaced by the
/// column whose B^-1 a_q is `alpha` (Forrest and Goldfarb 1992); rho is
/// row r of B^-1, tau scratch. Called by both loops before the pivot, so the
/// weights stay exact whichever simplex changed the basis. Devex (when
/// chosen) only grows the weights.
void update_edge_weights(SimplexState& s, std::size_t r, const std::vector<double>& alpha,
                         const std::vector<double>& rho, std::vector<double>& tau);

}  // namespace exsched::mip::detail
