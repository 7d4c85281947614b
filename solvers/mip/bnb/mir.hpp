#pragma once
// Complemented mixed-integer rounding cuts (c-MIR; Marchand and Wolsey 2001,
// "Aggregation and mixed integer rounding to solve MIPs", Oper. Res. 49(3))
// from aggregations of the model's rows (docs/mip.md, "c-MIR cuts").
// Model-independent: they read the rows, the column bounds and the variable
// bounds (two-column rows z <= d x + d0 or z >= d x + d0 with x integer) of
// any MipModel. On the OPTW time-flow model the variable bounds are the rows
// v_ij <= (hi_ij - e_i) x_ij and the aggregations run along paths of arrival
// rows, the structure no combinatorial cut of ours addresses.
#include <vector>

#include "exsched/mip/branch_and_bound.hpp"
#include "exsched/mip/mip_model.hpp"

namespace exsched::mip::detail {

struct MirOptions {
  int max_cuts = 50;            // per call: the most efficacious first
  int max_aggregation = 5;      // rows added to a starting row, one per eliminated continuous column
  int max_deltas = 8;           // divisors tried per aggregated row (distinct |coefficients| of integer columns)
  double min_fraction = 0.05;   // fractional part of the scaled right-hand side, at least...
  double max_fraction = 0.999;  // ...and at most
  double max_dynamism = 1e6;    // largest / smallest |coefficient| of a kept cut
  double min_efficacy = 1e-4;   // violation / ||coefficients||_2 of a kept cut
};

/// A variable bound z <= d x + d0 (upper) or z >= d x + d0 (lower) of a
/// continuous column z, from a row with z and one integer column x only.
struct VarBound {
  int col = -1;  // the integer column x
  double d = 0.0, d0 = 0.0;
  bool upper = true;
};

/// The variable bounds of every column of `lp` (rows as `model`'s integrality
/// marks them); `vb_row`, when given, marks the rows they come from.
std::vector<std::vector<VarBound>> variable_bounds(const MipModel& model, const LpModel& lp, std::vector<char>* vb_row);

/// Appends to `out` the c-MIR cuts violated by x (column values) that the
/// aggregation heuristic finds in the rows of `lp` (the LP being solved: the
/// model's rows and the cuts added so far, which makes cuts of higher rank
/// possible), with the column bounds col_lb, col_ub (`lp`'s column bounds
/// are not read: in a tree node they are the node's). The cuts are valid for
/// every solution of `lp`'s rows inside those bounds, so they are global
/// when the bounds are (the branch-and-bound passes the root's).
void mir_cuts(const MipModel& model, const LpModel& lp, const std::vector<double>& col_lb,
              const std::vector<double>& col_ub, const std::vector<double>& x, const MirOptions& options,
              std::vector<Cut>& out);

}  // namespace exsched::mip::detail
