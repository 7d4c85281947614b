#pragma once
// Local-search moves that the plain ILS lacks, for `sails`:
//   insert   - the ILS insertion step (insertion.hpp), reward up;
//   replace  - swap one scheduled visit for an unscheduled one worth more,
//              placed at its best position (mutex partners included), reward up;
//   2-opt    - reverse a run of visits within a tour (windows permitting);
//   swap     - exchange two visits of a tour;
//   relocate - move a chain of 1..max_chain visits elsewhere in its tour (Or-opt).
// The last three cut travel time without losing reward, which makes room for
// insertions. Each candidate of a time-saving move is tested in O(1) with
// Segment (segment.hpp) and Tour::fits; with time-dependent rewards an
// accepted candidate is confirmed by an exact Tour::evaluate. Moves are first
// improvement. After them come the moves of team_moves.hpp: segment swaps
// within a tour and, with several robots, trades of segments and 2-opt*
// between every two tours.
#include <cstddef>

#include "exsched/orienteering/insertion.hpp"
#include "exsched/orienteering/solution.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched::orienteering {

/// Travel has to drop by more than this for a time-saving move to count.
inline constexpr Time kTravelGain = 1e-7;

struct MoveCounts {
  double insert = 0, replace = 0, two_opt = 0, swap = 0, relocate = 0;
  double segment_swap = 0, trade = 0, two_opt_star = 0;
};

struct LocalSearchOptions {
  std::size_t max_chain = 3;  // longest chain `relocate` moves
  /// Longest segment of `trade` and `segment_swap` (team_moves.hpp); 1: one
  /// visit between tours, no segment swap; 0: neither.
  std::size_t segment_length = 3;
  bool between_tours = true;  // trade and 2-opt* between tours (several robots)
  bool replace = true;        // the replace move (false: insert and the time-saving moves only)
  InsertOptions repair;       // the first insertion step (e.g. noisy, after a perturbation)
  InsertOptions insert;       // the later insertion steps
};

/// Each applies the first improving move found in tour `r` and says whether it did.
bool two_opt(Solution& s, std::size_t r);
bool swap_pair(Solution& s, std::size_t r);
bool relocate(Solution& s, std::size_t r, std::size_t max_chain);
/// The first scheduled visit (over all tours) that some unscheduled visit beats
/// is replaced by the best such visit. Gives up when `deadline` expires.
bool replace(Solution& s, const Deadline& deadline);

/// The time-saving moves to a local optimum (2-opt, swap, relocate and
/// segment swap in each tour; trade and 2-opt* between tours); says whether
/// any applied.
bool save_travel(Solution& s, const Deadline& deadline, const LocalSearchOptions& opt, MoveCounts& counts);

/// Insert, then time-saving moves to a local optimum and insert again, then
/// replace; repeats until nothing improves or `deadline` expires.
void local_search(Solution& s, const Deadline& deadline, const LocalSearchOptions& opt,
                  MoveCounts& counts);

}  // namespace exsched::orienteering
