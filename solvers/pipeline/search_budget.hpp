#pragma once
// What the one-robot and the team order searches (earliest.cpp,
// earliest_team.cpp) share: the time tolerance, the node and time budget, how a search reports
// its outcome, and the check of the visit indices.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "exsched/solvers/pipeline/earliest.hpp"

namespace exsched::detail {

// Times and sums of times are rounded doubles; comparisons allow this much.
inline constexpr double kEps = 1e-9;

struct SearchBudget {
  const EarliestOptions& opt;
  std::int64_t nodes = 0;
  Status stopped = Status::optimal;  // optimal: not stopped

  // Counts a node; true when the node limit or (every 256 nodes) the deadline stops the search.
  bool stop_now() {
    ++nodes;
    if (opt.node_limit >= 0 && nodes > opt.node_limit) {
      stopped = Status::node_limit;
      return true;
    }
    if (opt.deadline && (nodes & 255) == 0 && opt.deadline->expired()) {
      stopped = Status::time_limit;
      return true;
    }
    return false;
  }

  // r's status and message: stopped by a limit, else found (optimal, or
  // feasible in first-feasible mode), else infeasible because `why`.
  void finish(EarliestResult& r, bool found, const std::string& why) const {
    r.nodes = nodes;
    if (stopped != Status::optimal) {
      r.status = stopped;
      r.message = std::string("search stopped by the ") + (stopped == Status::node_limit ? "node limit" : "time limit") +
                  " after " + std::to_string(nodes) + " nodes";
    } else if (found) {
      r.status = opt.first_feasible ? Status::feasible : Status::optimal;
    } else {
      r.status = Status::infeasible;
      r.message = why;
    }
  }
};

// An error result when a visit index is out of range.
inline std::optional<EarliestResult> bad_index(const Problem& p, std::span<const TimedVisit> visits) {
  for (const TimedVisit& tv : visits)
    if (static_cast<int>(tv.visit) < 0 || idx(tv.visit) >= p.visits.size()) {
      EarliestResult r;
      r.message = "visit index " + std::to_string(static_cast<int>(tv.visit)) + " out of range";
      return r;
    }
  return std::nullopt;
}

}  // namespace exsched::detail
