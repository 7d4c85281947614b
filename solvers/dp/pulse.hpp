#pragma once
// The pulse algorithm of the `dp` backend (option algorithm=pulse,
// docs/dp.md; after Duque, Lozano & Medaglia 2015, "Solving the orienteering
// problem with time windows via the pulse framework"): a depth-first search
// over elementary routes from the start, pruned by the effective windows,
// by bounds (the completion bound and a table of elementary bounds per visit
// and start time computed first by the pulse itself, from the latest time
// step back; probes of the search from the start between its steps), by
// rollback (the last two visits swapped reach the current one strictly
// earlier) and by the incumbent. Constant rewards only.
#include "labeling.hpp"

namespace exsched::dp {

struct PulseLimits {
  const Deadline* clock = nullptr;
  long long node_limit = -1;   // pulses over the whole solve (-1: none)
  long long* nodes = nullptr;  // pulses so far (updated)
  int bound_steps = 0;         // time steps of the bounding table (0: no table)
  double bound_share = 0.0;    // share of the remaining time the bounding phase may use
  long long entry_pulses = 0;  // pulses one entry of the table may take (more: the entry is only bounded)
  double probe_ratio = 0.0;  // probes between the steps: pulses of one as a share of the bounding's (0: none)
};

struct PulseResult {
  PassEnd end = PassEnd::done;
  double bound = kNone;  // on a cut: max over the open branches' potentials (else kNone)
  long long pruned_bound = 0, pruned_rollback = 0, pruned_window = 0;
  long long bounding_pulses = 0;  // in the entries' pulses (not the probes')
  long long probes = 0, probe_pulses = 0;
  int table_entries = 0;  // entries of the bounding table that were computed
  double bounding_time_s = 0.0;
};

/// The exact search; better elementary routes replace the incumbent on the
/// way. Precondition: !in.time_dependent.
PulseResult pulse_search(const Instance& in, const CompletionBound& cb, Incumbent& inc, double relative_gap,
                         const PulseLimits& lim);

}  // namespace exsched::dp
