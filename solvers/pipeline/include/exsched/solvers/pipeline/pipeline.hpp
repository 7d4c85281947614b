#pragma once
// The Section 5 pipeline around a gap backend: restrict the requests' windows
// (Eqs. 1-2), schedule the requests as early as possible, then solve every
// interval of exploration with the gap backend and merge.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/options.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"

namespace exsched {

/// The pipeline named `name` around `gap` (nullptr: no exploration, the
/// requests only); its options are its own (restriction_table(),
/// request-solver over request_schedulers(c)) and the gap backend's.
std::unique_ptr<Solver> make_pipeline(const std::string& name, std::unique_ptr<Solver> gap, const Collaborators& c);

/// The restriction options (Eqs. 1-2), shared by the pipeline and the `random` baseline.
struct RestrictionOptions {
  double minlength = 2.0;    // minutes kept around a single best instant (Eq. 1); Eq. 2's unit of length
  double flex_step = 0.1;    // step by which Eq. 2's flexibility f is raised until the requests fit
  double resolution = 0.25;  // grid step (minutes) of the Eq. 2 endpoint search
};
/// Keys minlength, flex-step, resolution.
const OptionTable<RestrictionOptions>& restriction_table();
FlexibilityParams flexibility_params(const RestrictionOptions& o);

/// Step 2's implementations: the exact order search (schedule_earliest, the
/// default) first, then those `c` offers (the request MIP).
std::vector<RequestScheduler> request_schedulers(const Collaborators& c);
/// Adds the option request-solver (one of `schedulers`' names) bound to `field`.
template <class P>
void add_request_solver_option(OptionTable<P>& t, std::string P::*field,
                               const std::vector<RequestScheduler>& schedulers) {
  std::vector<std::string> names;
  std::string what;
  for (const RequestScheduler& r : schedulers) {
    names.push_back(r.name);
    what += (what.empty() ? "" : ", ") + r.name + " (" + r.description + ")";
  }
  t.text("request-solver", field, std::move(names), "how requests are scheduled as early as possible: " + what);
}
/// Runs the scheduler called `name` of `schedulers` (validated beforehand).
EarliestResult schedule_requests(const Problem& p, std::span<const TimedVisit> visits, const EarliestOptions& options,
                                 const std::vector<RequestScheduler>& schedulers, const std::string& name);

/// The seed handed to gap k's backend: SplitMix64 of (seed, k), so gaps draw
/// independent streams and the whole run still follows SolveOptions::seed.
std::uint64_t gap_seed(std::uint64_t seed, std::size_t gap);

}  // namespace exsched
