#pragma once
// One Ipopt solve of several route timing NLPs (route_timing.hpp) stacked
// into one: each block is one route from one start.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "exsched/solvers/timing/route_timing.hpp"

namespace exsched::timing {

/// One copy of a route's NLP: its (propagated) steps and the start.
struct IpoptBlock {
  std::span<const TimedStep> steps;
  std::span<const Time> x0;  // within the bounds, steps.size() entries
};

struct IpoptRun {
  std::vector<std::vector<Time>> x;  // Ipopt's final point, per block (meaningful when converged)
  bool converged = false;            // Solve_Succeeded or Solved_To_Acceptable_Level
  std::int64_t iterations = 0;
  std::string status;                // Ipopt's ApplicationReturnStatus, as text
};

/// One Ipopt solve of the blocks' NLPs side by side: the variables and
/// constraints of block b are its own, the objective is the sum over the
/// blocks. The problem is separable, so its optimum is every block's optimum;
/// Ipopt takes about as many iterations as the slowest block needs, and its
/// fixed cost per iteration is paid once for all of them. Solves are
/// serialised by a process-wide mutex: MUMPS, Ipopt's linear solver here, is
/// not thread-safe.
IpoptRun solve_stacked(std::span<const IpoptBlock> blocks, const RouteTimingOptions& o);

}  // namespace exsched::timing
