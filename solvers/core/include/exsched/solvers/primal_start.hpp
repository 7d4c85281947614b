#pragma once
// The primal start an exact gap backend shares with the others (`mip`,
// `cbc`, `glpk`, `dp`): a registry gap heuristic run first, quiet and seeded,
// whose schedule is the first incumbent. One options struct, one table, one
// runner, so that the three options mean the same in every exact backend.
#include <optional>
#include <string>

#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/options.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

struct PrimalStart {
  // (A constructor, not a default member initialiser: GCC 12 at -O3 warns,
  // falsely, that the string of an aggregate nested in another may be used
  // uninitialized.)
  PrimalStart() : heuristic("ils") {}
  std::string heuristic;          // a registry heuristic (Collaborators::heuristics), or none; default ils
  double max_time_s = 1.0;        // seconds at most; also capped at 5% of the solve's limit
  long long idle = 20;            // it stops after this many iterations without a better solution
};

/// primal-start, primal-start-time, primal-start-idle; the choices of
/// primal-start are `none` and the heuristics of `c`.
OptionTable<PrimalStart> primal_start_table(const Collaborators& c);

/// The options of a heuristic run inside an exact backend: quiet, seeded,
/// with a time limit and the idle-iteration stop.
SolveOptions heuristic_options(std::uint64_t seed, double time_limit_s, long long idle);

/// Runs the primal start on `p` with the seed of `opt` for at most
/// min(max_time_s, 5% of opt's limit). Nothing when it is `none`, unknown or
/// finds no schedule (then a warning at opt's log level, naming `who`).
std::optional<Result> run_primal_start(const PrimalStart& ps, const Collaborators& c, const Problem& p,
                                       const SolveOptions& opt, const std::string& who);

}  // namespace exsched
