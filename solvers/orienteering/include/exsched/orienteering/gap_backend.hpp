#pragma once
// What the orienteering backends share around their search: which problems
// they take, the warm start, the anytime incumbent, and the Result.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exsched/orienteering/solution.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched::orienteering {

/// A gap: at least one robot, no required visits, and a reward objective
/// (optional_reward or total_reward) before any travel_time objective.
/// Objectives after the reward are not optimised.
Support gap_support(const Problem& p);

/// Replaces `s` by `schedule` when it is a valid start for these tours (known
/// visits, no repeats, mutexes and times respected); returns false and leaves
/// `s` as it was otherwise.
bool load_incumbent(Solution& s, const Schedule& schedule);

/// The start of every search: `current` (the empty tours) must be feasible,
/// i.e. each robot can reach its end site in time — else the infeasible
/// Result to return; then the caller's SolveOptions::incumbent is loaded into
/// it when it is a valid start (a warning names `backend` when it is not).
std::optional<Result> prepare_start(Solution& current, const SolveOptions& opt, const std::string& backend);

/// An upper bound on the reward: every usable visit at its best reward, but
/// only the best visit of each mutex group. A search that reaches it has
/// proved its solution optimal (small gaps often have room for all visits).
double reward_bound(const GapData& d);

/// The best solution seen so far and the anytime curve of Result::trajectory.
class Incumbent {
 public:
  Incumbent(const Solution& start, double value, const Deadline& clock);
  /// Keeps `s` when `v` beats the incumbent by more than kEps; says whether it did.
  bool offer(const Solution& s, double v);
  const Solution& best() const { return best_; }
  double value() const { return value_; }
  double time_to_best_s() const { return time_to_best_s_; }
  const std::vector<std::pair<double, double>>& trajectory() const { return trajectory_; }
  double improvements() const { return static_cast<double>(trajectory_.size()); }

 private:
  Solution best_;
  double value_;
  const Deadline* clock_;
  double time_to_best_s_ = 0.0;
  std::vector<std::pair<double, double>> trajectory_;
};

/// The checks at the top of every iteration of an anytime search, in this
/// order: the incumbent reached `bound` (reward_bound: optimal), the clock
/// ran out (time_limit), `iterations` reached SolveOptions::node_limit
/// (node_limit); nullopt: go on.
std::optional<Status> stop_reason(const Incumbent& inc, double bound, const Deadline& clock, long long iterations,
                                  const SolveOptions& opt);

/// A Result for `inc.best()`: schedule (timing.hpp), objective vector aligned
/// with Problem::objectives, trajectory, the counters in `stats` plus
/// time_to_best_s, visits and candidates (Solver::solve adds the wall time). With status
/// optimal, `bound` is the reward bound the incumbent reached.
Result make_result(const std::string& backend, const Problem& p, const Incumbent& inc, Status status,
                   std::map<std::string, double> stats, std::string message);

}  // namespace exsched::orienteering
