#pragma once
// The orienteering benchmark suites (issue 4): the OPTW files against
// known.csv, and paper-scale office gaps. Each writes one CSV row per run and
// a Markdown summary computed from those rows.
#include <cstdint>
#include <string>
#include <vector>

#include "exsched/solvers/options.hpp"

namespace exsched::bench {

/// A backend as the suites name it: "name[@seconds][:key=value,...]" (a
/// registry gap backend, its own time limit instead of the suite's, and its
/// options); the whole text labels its results.
struct BackendRun {
  std::string label, name;
  double time_limit_s = -1.0;  // < 0: the suite's
  Params params;
};
/// Throws InputError on a malformed text or an unknown backend.
BackendRun parse_backend(const std::string& text);
/// `text` as one CSV field (quoted when it holds a comma or a quote).
std::string csv_field(const std::string& text);

struct OptwSuite {
  std::string dir;                    // ../shared/instances/optw
  std::vector<std::string> backends;  // gap backends, as parse_backend reads them
  int seeds = 10;                     // seeds 1..seeds
  double time_limit_s = 1.0;          // per run
  Params params;                      // passed to every backend (must be its options)
  std::vector<std::string> only;      // instance names; empty: all of known.csv
  std::string csv;                    // per-run rows
  std::string summary;                // Markdown
  std::string command;                // recorded in the summary
};
int run_optw(const OptwSuite& s);

struct OfficeSuite {
  int instances = 20;                 // office seeds first_seed .. first_seed + instances - 1
  std::uint64_t first_seed = 1;
  std::vector<std::string> backends;
  double time_limit_s = 1.0;          // per gap and backend
  int repeats = 5;                    // latency: the fastest of this many identical solves
  std::string reference = "sails";    // backend whose long run gives the best-found reference
  double reference_time_limit_s = 2.0;
  /// A CSV this suite wrote before (same instances): its `reference` and
  /// `reference_status` columns stand in for running `reference` again.
  std::string reference_csv;
  std::string csv;
  std::string summary;
  std::string command;
};
int run_office(const OfficeSuite& s);

}  // namespace exsched::bench
