#pragma once
// The Section 5 pipeline around a gap backend: restrict the requests' windows
// (Eqs. 1-2), schedule the requests as early as possible, then solve every
// interval of exploration with the gap backend and merge. The factory is
// make_pipeline() in exsched/solvers/backends.hpp.
#include <cstdint>
#include <span>
#include <vector>

#include "exsched/solvers/options.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"

namespace exsched {

/// minlength, flex-step, resolution: shared by the pipeline and the `random` baseline.
std::vector<OptionSpec> restriction_option_specs();
/// The option request-solver: how step 2 schedules the requests (values:
/// exact, mip, cbc, glpk; validate_params rejects others). Shared by the
/// pipeline and the `random` baseline.
OptionSpec request_solver_option_spec();
/// The restriction options plus request-solver.
std::vector<OptionSpec> pipeline_option_specs();
/// Reads the restriction options (validated beforehand) into FlexibilityParams.
FlexibilityParams flexibility_params(const Params& params);
/// Schedules `visits` in their windows as early as possible with the engine
/// named by params' request-solver: `exact` is schedule_earliest() (the order
/// search), `mip`/`cbc`/`glpk` the request MIP (solvers/mip) through our
/// branch-and-bound, CBC or GLPK. Same result contract for all four.
EarliestResult schedule_requests(const Problem& p, std::span<const TimedVisit> visits,
                                 const EarliestOptions& options, const Params& params);

/// The seed handed to gap k's backend: SplitMix64 of (seed, k), so gaps draw
/// independent streams and the whole run still follows SolveOptions::seed.
std::uint64_t gap_seed(std::uint64_t seed, std::size_t gap);

}  // namespace exsched
