#pragma once
// Gomory mixed-integer cuts (GMI) from rows of the optimal simplex tableau
// (docs/mip.md, "Gomory mixed-integer cuts"). Model-independent: they come
// from the LP basis, not from the model's structure, and strengthen what the
// model's own separators leave (on the OPTW time-flow models, the time
// coupling rows that no combinatorial cut of ours addresses).
#include <vector>

#include "exsched/mip/branch_and_bound.hpp"
#include "exsched/mip/lp_solver.hpp"
#include "exsched/mip/mip_model.hpp"

namespace exsched::mip::detail {

struct GomoryOptions {
  int max_cuts = 50;            // per call: the basic integer columns farthest from integral first
  double min_fraction = 0.01;   // rows whose basic value is within this of an integer are skipped
  double max_dynamism = 1e6;    // largest / smallest |coefficient| of a kept cut
  double min_efficacy = 1e-5;   // violation / ||coefficients||_2 of a kept cut
  int max_support = -1;         // nonzeros of a kept cut; -1: half the columns, at least 100
};

/// Appends to `out` the GMI cuts of the rows of the current optimal basis of
/// `lp` whose basic variable is an integer column of `model` at a fractional
/// value. `lp` must hold the LP of `model` (same columns; rows may have been
/// added) just after an optimal solve, with column bounds that are valid for
/// every solution the cuts must keep (the branch-and-bound calls it at the
/// root only, where the bounds are global). Each cut is violated by the LP
/// solution, written on the columns only (row slacks substituted), and its
/// right-hand side is relaxed for the coefficients it drops.
void gomory_cuts(const MipModel& model, const LpSolver& lp, const GomoryOptions& options, std::vector<Cut>& out);

}  // namespace exsched::mip::detail
