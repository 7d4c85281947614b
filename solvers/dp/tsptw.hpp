#pragma once
// Exact minimum travel over routes that hold every visit (the TSPTW; Dumas,
// Desrosiers, Gelinas and Solomon 1995): forward dynamic programming over
// (visited set, last visit), one layer per number of visits, labels
// (completion time, travel so far) kept when no other label of the same set
// and last visit is both earlier and cheaper (docs/dp.md).
//
// Pruning, both exact for any travel matrix (no triangle inequality assumed):
//  - elimination: a label is dropped when an unvisited visit can no longer
//    start by its window's close, or the end can no longer be reached in
//    time, measured with shortest-path travel between sites (a lower bound on
//    any way there);
//  - bound: travel so far plus, for each unvisited visit, its cheapest
//    incoming step, plus the cheapest step into the end, must beat the
//    incumbent.
#include <cstdint>
#include <string>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched::dp {

/// Why `p` is not a problem for tsptw_solve ("" when it is): one robot, every
/// visit required, no mutex groups, a travel_time objective first, a finite
/// interval.
std::string tsptw_unsupported(const Problem& p);

struct TsptwLimits {
  const Deadline* clock = nullptr;
  double label_limit = 5e6;   // labels stored at once (about 40 + 8 * words bytes each)
  long long node_limit = -1;  // label extensions; -1: none
};

struct TsptwResult {
  /// optimal: `order` is a minimum-travel route (or the incumbent was, when
  /// `order` is empty and found_better is false); infeasible: no route
  /// holds every visit; time_limit / node_limit: stopped, `bound` is a
  /// valid lower bound on the optimum.
  Status status = Status::error;
  bool found_better = false;   // `order` beats the incumbent given
  std::vector<int> order;      // visit indices, in route order
  double travel = 0.0;         // of `order`
  double bound = 0.0;          // lower bound on the minimum travel
  long long created = 0, dominated = 0, eliminated = 0, pruned = 0, extensions = 0;
  long long peak = 0;          // labels stored at once
  int layers = 0;              // completed layers (visits per label)
  std::string message;
};

/// `incumbent`: the travel of a known route holding every visit (+inf: none).
TsptwResult tsptw_solve(const Problem& p, double incumbent, const TsptwLimits& limits);

/// The `dp` backend on a problem tsptw_unsupported accepts: the incumbent
/// (SolveOptions::incumbent when valid, else the first order the request
/// search finds within a tenth of the time left), then tsptw_solve; the
/// schedule at the earliest starts, the bound on the travel, the counters.
Result solve_tsptw_problem(const Problem& p, const SolveOptions& opt, double label_limit, const Collaborators& c,
                           const Deadline& clock);

}  // namespace exsched::dp
