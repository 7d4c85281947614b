#pragma once
// Our branch-and-bound on LP relaxations (docs/mip.md, "The branch-and-bound").
//
//  - Node selection: best bound, with depth-first plunging (after a node is
//    branched, one child is solved next on the same LP basis, no refactor).
//  - Branching: among the fractional integer columns of the highest priority,
//    the most fractional one until pseudocosts are reliable (every candidate
//    observed `reliability` times in each direction), then the pseudocost
//    product score.
//  - Children are warm-started from the parent's optimal basis.
//  - Cuts: model-specific separators, called on every fractional LP solution
//    at the root (many rounds) and in the tree (few rounds), and on every
//    integral one (so a separator can also enforce constraints lazily);
//    Gomory mixed-integer cuts from the optimal tableau in the root rounds.
//  - A primal start (SolveOptions::incumbent or a fast heuristic) and a
//    model-specific rounding heuristic give incumbents.
//  - Limits: time, nodes, relative gap; a stopped run returns its incumbent
//    and its proven bound.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exsched/mip/lp_solver.hpp"
#include "exsched/mip/mip_model.hpp"

namespace exsched::mip {

/// A cut lb <= sum value * x[index] <= ub, valid for every integer solution.
struct Cut {
  std::vector<Entry> entries;
  double lb = -kInf;
  double ub = kInf;
  /// Violation of the cut by x (0 when satisfied).
  double violation(const std::vector<double>& x) const;
};

/// A separator: given an LP solution (column values), appends cuts it
/// violates. Contract: when x is integral on the integer columns and
/// violates a constraint the separator stands for, it must return at least
/// one cut (that is how lazily enforced constraints stay exact).
class CutSeparator {
 public:
  virtual ~CutSeparator() = default;
  virtual std::string name() const = 0;
  virtual void separate(const std::vector<double>& x, std::vector<Cut>& out) = 0;
};

/// A primal heuristic: from an LP solution, a full column vector that is
/// feasible for the MIP, or nothing. The branch-and-bound verifies it.
class PrimalHeuristic {
 public:
  virtual ~PrimalHeuristic() = default;
  virtual std::optional<std::vector<double>> run(const std::vector<double>& lp_x) = 0;
};

struct BnbOptions {
  double time_limit_s = kInf;       // wall clock, whole solve
  std::int64_t node_limit = -1;     // -1 none
  double relative_gap = 1e-9;       // stop when (incumbent - bound) <= gap * max(1, |incumbent|)
  double integrality_tol = 1e-6;    // |x - round(x)| below this is integral
  double feasibility_tol = 1e-6;    // row/bound violation accepted for an incumbent (at least twice lp.primal_tol is used)
  int reliability = 4;              // pseudocost observations per direction before trusting them
  bool priorities = true;           // branch on the highest MipModel::priority first (false: all columns alike)
  int root_cut_rounds = 40;         // separation rounds at the root
  int root_restarts = 0;            // after the root's reduced-cost fixing fixed columns, run its
                                    // cut loop (and fixing) again, at most this many times
  int node_cut_rounds = 1;          // separation rounds in tree nodes
  int node_cut_depth = 3;           // separate in nodes up to this depth (and integral points always)
  int gomory_cuts = 0;              // Gomory mixed-integer cuts per root round, from the tableau (0: off)
  int mir_cuts = 50;                // c-MIR cuts per round, from aggregations of the LP's rows (0: off)...
  bool mir_in_tree = true;          // ...at the root, and in the tree nodes that separate (with the root's bounds: global cuts)
  int heuristic_frequency = 20;     // run the primal heuristic every this many nodes (and at the root)
  bool plunge = true;               // depth-first plunging
  double backtrack_quotient = 0.0;  // after a dive: the most recent open node when its bound is within this share
                                    // of (incumbent - best bound) above the best bound (0: best bound)
  bool reduced_cost_fixing = true;  // fix columns whose reduced cost exceeds the gap
  bool lp_cutoff = true;            // node LPs stop once their dual bound prunes them (LpStatus::cutoff)
  bool drop_implied_rows = true;    // after the root's fixing: drop the rows its bounds imply...
  double drop_implied_rows_share = 0.25;  // ...when at least this share of the LP's rows goes
  int strong_branching_candidates = 0;  // reliability branching: unreliable candidates tried per node (0: off)
  int strong_branching_iterations = 25; // dual iterations per trial
  int strong_branching_depth = 10;      // only in nodes up to this depth
  std::uint64_t seed = 1;           // LP perturbation
  // LP tolerances and factorisation. The primal tolerance is 1e-6 (the LP
  // layer's default is 1e-7): on the OPTW time-flow models many dual
  // iterations at 1e-7 only removed infeasibilities between 1e-7 and 1e-6
  // (round-off on times of order 1e3), and 1e-6 is the
  // feasibility tolerance of CPLEX and Gurobi. docs/mip.md has the figures.
  LpOptions lp{.primal_tol = 1e-6};
  /// Progress sink, called at most once per `log_interval_s` with one line.
  std::function<void(const std::string&)> progress;
  double log_interval_s = 1.0;
};

struct BnbStats {
  std::int64_t nodes = 0;
  std::int64_t lp_iterations = 0;
  std::int64_t strong_branching_iterations = 0;  // of those, in strong-branching trials
  std::int64_t primal_iterations = 0;   // of those, by the primal simplex (the cleanup after the dual)
  std::int64_t queue_nodes = 0;          // nodes taken from the queue (their LP starts from the stored parent basis)
  std::int64_t queue_node_iterations = 0;   // of lp_iterations, in those nodes' first LP
  std::int64_t plunge_node_iterations = 0;  // of lp_iterations, in the first LP of the nodes solved on the basis in the LP
  std::int64_t cut_iterations = 0;           // of lp_iterations, in the re-solves after cuts (root and tree)
  std::int64_t cuts = 0;
  std::int64_t gomory_cuts = 0;     // of those, Gomory mixed-integer cuts (root)
  std::int64_t mir_cuts = 0;        // of those, c-MIR cuts (root)
  std::map<std::string, std::int64_t> separator_cuts;  // of those, per CutSeparator::name()
  std::int64_t improvements = 0;
  std::int64_t lp_cutoffs = 0;       // LPs stopped by the objective cutoff (nodes pruned, strong-branching sides fixed)
  std::int64_t branch_gains = 0;     // child LPs whose value rose over the parent's (pseudocost observations > 0)
  int max_depth = 0;
  std::int64_t fixed_at_root = 0;   // columns fixed for good by reduced costs at the root
  std::int64_t root_restarts = 0;   // root cut loops run again after fixing (BnbOptions::root_restarts)
  std::int64_t root_rows = 0;       // rows of the LP the tree starts from (the model's left, and the root's cuts)
  std::int64_t root_nonzeros = 0;   // their nonzeros
  std::int64_t rows_dropped_at_root = 0;  // rows those fixings made redundant (drop_implied_rows)
  double root_bound = -kInf;        // after the root cut loop, minimisation form
  double root_time_s = 0.0;
  std::int64_t root_iterations = 0;  // of lp_iterations, until the root's cut loop ended
  /// (elapsed s, incumbent objective in minimisation form) at each improvement.
  std::vector<std::pair<double, double>> trajectory;
};

/// Minimises `model`. separators and heuristic may be empty / null.
/// `incumbent`, when given and feasible, is the primal start.
MipResult branch_and_bound(const MipModel& model, const BnbOptions& options,
                           const std::vector<CutSeparator*>& separators,
                           PrimalHeuristic* heuristic,
                           const std::optional<std::vector<double>>& incumbent,
                           BnbStats* stats = nullptr);

/// True when x satisfies every bound and row of `model` within tol and is
/// integral on the integer columns within int_tol.
bool is_mip_feasible(const MipModel& model, const std::vector<double>& x, double tol, double int_tol);

}  // namespace exsched::mip
