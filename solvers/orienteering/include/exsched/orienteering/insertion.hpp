#pragma once
// The insertion step of Vansteenwegen et al. (2009, Section 4.1): every
// unscheduled visit is tried at every position of every tour in O(1) (the
// MaxShift test of tour.hpp); the one with the highest
//   ratio = gain^2 / Shift
// is inserted, and the step repeats until no visit fits. `gain` is the
// visit's reward at its actual start; with time-dependent rewards it also
// counts what the later visits gain or lose by moving (tour.hpp).
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "exsched/orienteering/segment.hpp"
#include "exsched/orienteering/solution.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched::orienteering {

/// Shift below this counts as this (rounded-down travel times break the
/// triangle inequality, so an insertion can even save time).
inline constexpr Time kMinShift = 1e-6;

inline double insertion_ratio(double gain, Time shift) {
  return gain * gain / (shift > kMinShift ? shift : kMinShift);
}

struct Insertion {
  bool found = false;
  std::size_t tour = 0;
  std::size_t pos = 0;
  Node visit = -1;
  int chain = -1;  // index into Chains when a whole chain is inserted (visit is then its first)
  double gain = 0.0;
  Time shift = 0.0;
  double ratio = 0.0;
};

/// The best place for `v` (highest ratio over tours and positions), ignoring
/// whether `v` may be added: callers check Solution::can_add. With
/// `shift_at_least_duration`, the ratio's Shift counts as at least the visit's
/// own duration (see InsertOptions).
Insertion best_insertion(const Solution& s, Node v, bool shift_at_least_duration = false);

/// Candidate chains for the insertion step: runs of 2..max_length usable
/// traversals (from != to) in which each one starts where the one before it
/// ends, no two in the same mutex group, whose windows can be met in a row
/// (Segment::ok) and which some robot can do alone. The good office tours are
/// such chains of hallways, each poor alone (a detour to it and back), which a
/// greedy that inserts one visit at a time cannot assemble. Built once per
/// solve; point visits never chain (so an OPTW file has none). They are kept
/// in order of the bound best_reward^2 / duration (highest first), the order
/// in which the bounded insertion step tries them.
class Chains {
 public:
  Chains() = default;
  Chains(const GapData& d, std::size_t max_length);

  std::size_t size() const { return seg_.size(); }
  bool empty() const { return seg_.empty(); }
  std::span<const Node> chain(std::size_t i) const {
    return {nodes_.data() + begin_[i], nodes_.data() + begin_[i + 1]};
  }
  /// The chain as one run (windows, duration, travel inside it).
  const Segment& segment(std::size_t i) const { return seg_[i]; }
  /// Sum of the members' best rewards and of their durations.
  double best_reward(std::size_t i) const { return reward_[i]; }
  Time duration(std::size_t i) const { return duration_[i]; }

 private:
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> begin_{0};
  std::vector<Segment> seg_;
  std::vector<double> reward_;
  std::vector<Time> duration_;
};

struct InsertOptions {
  /// Each candidate's ratio is multiplied by a uniform factor in [1 - noise, 1]
  /// (0: the deterministic step of the paper). Needs `rng` when > 0.
  double noise = 0.0;
  std::mt19937_64* rng = nullptr;
  /// Visits this step may not insert (per visit, non-zero = excluded), e.g.
  /// the ones a perturbation just removed; nullptr: none.
  const std::vector<char>* tabu = nullptr;
  /// The ratio divides by max(Shift, duration of the visit) instead of
  /// max(Shift, kMinShift). A traversal on the robot's current path adds no
  /// time (Shift 0), so with kMinShift its ratio is unbounded and every such
  /// traversal goes in first, pinning the tour to the direct path; counted at
  /// its own duration it competes with the others by reward^2 per minute.
  /// Visits whose Shift already exceeds their duration (every OPTW insertion
  /// whose travel obeys the triangle inequality) are not affected. Equal
  /// ratios, which the floor makes common (hallways of equal length and
  /// doors), are broken uniformly at random when `rng` is set, else the
  /// smaller Shift wins. (`noise` is meant for the step without the floor.)
  bool shift_at_least_duration = false;
  /// A visit that fits nowhere (or may not be added) is not tried again in the
  /// rest of this step. When travel obeys the triangle inequality, an
  /// insertion only delays the visits after it and so never makes room for
  /// another visit: the step inserts the same visits, faster. Otherwise (rounded-down
  /// distances, traversals shorter than the travel between their ends) it can
  /// miss an insertion that a full pass would find.
  bool skip_misfits = false;
  /// Also consider inserting each of these chains as one unit (nullptr or
  /// empty: visits one at a time only, the paper's step). A chain's ratio is
  /// gain^2 / Shift with gain the chain's reward and, with the duration
  /// floor, Shift at least the chain's total duration: the chain competes as
  /// one visit would.
  const Chains* chains = nullptr;
  /// The usable visits in the order the bounded step tries them (as
  /// bounded_order(); the same for every step of a solve, so a caller may
  /// compute it once); nullptr: computed by each call.
  const std::vector<Node>* order = nullptr;
};

/// The usable visits by decreasing reward^2 / duration (stable): the order in
/// which the step with the duration floor and constant rewards tries them.
std::vector<Node> bounded_order(const GapData& d);

/// Inserts visits until none fits (or `deadline` expires); returns how many.
std::size_t insert_greedy(Solution& s, const Deadline& deadline, const InsertOptions& opt = {});

}  // namespace exsched::orienteering
