#pragma once
// The insertion step of Vansteenwegen et al. (2009, Section 4.1): every
// unscheduled visit is tried at every position of every tour in O(1) (the
// MaxShift test of tour.hpp); the one with the highest
//   ratio = gain^2 / Shift
// is inserted, and the step repeats until no visit fits. `gain` is the
// visit's reward at its actual start; with time-dependent rewards it also
// counts what the later visits gain or lose by moving (tour.hpp).
#include <cstddef>
#include <random>
#include <vector>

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
  double gain = 0.0;
  Time shift = 0.0;
  double ratio = 0.0;
};

/// The best place for `v` (highest ratio over tours and positions), ignoring
/// whether `v` may be added: callers check Solution::can_add. With
/// `shift_at_least_duration`, the ratio's Shift counts as at least the visit's
/// own duration (see InsertOptions).
Insertion best_insertion(const Solution& s, Node v, bool shift_at_least_duration = false);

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
};

/// Inserts visits until none fits (or `deadline` expires); returns how many.
std::size_t insert_greedy(Solution& s, const Deadline& deadline, const InsertOptions& opt = {});

}  // namespace exsched::orienteering
