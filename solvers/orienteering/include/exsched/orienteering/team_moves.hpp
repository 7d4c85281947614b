#pragma once
// Time-saving moves of several visits at once, between two tours and within
// one, for `sails` (local_search.hpp runs them after 2-opt, swap and relocate):
//   trade         - positions [i, i+a) of tour r1 and [j, j+b) of tour r2
//                   change places, 0 <= a, b <= max_len, not both 0. This is
//                   relocate between tours (b = 0 or a = 0; a segment of
//                   2..max_len consecutive visits moves as one), swap between
//                   tours (a = b = 1) and the CROSS exchange of two segments
//                   (Taillard et al. 1997);
//   two_opt_star  - the tails of two tours change places (2-opt*, Potvin &
//                   Rousseau 1995): r1[0, i) + r2[j, end) and r2[0, j) + r1[i, end);
//   segment_swap  - two disjoint segments of 1..max_len visits of one tour
//                   change places (not both of length 1: swap_pair does that),
//                   the move for one robot on wide windows, where many orders
//                   are feasible and single-visit moves stall.
// Like the moves of local_search.hpp, each is first improvement: a candidate
// counts when the total travel of the tours drops by more than kTravelGain;
// it is screened in O(1) with Segment and Tour::fits (every window and each
// robot's end time), then confirmed by an exact Tour::evaluate of every
// changed tour (feasible, reward not lower in total: with time-dependent
// rewards the moved visits start at other times). A move keeps the set of
// scheduled visits, so the mutex groups stay exclusive. Tours may belong to
// robots with different start and end sites and intervals.
#include <cstddef>

#include "exsched/orienteering/solution.hpp"

namespace exsched::orienteering {

/// Each applies the first improving move it finds and says whether it did.
bool trade(Solution& s, std::size_t r1, std::size_t r2, std::size_t max_len);
bool two_opt_star(Solution& s, std::size_t r1, std::size_t r2);
bool segment_swap(Solution& s, std::size_t r, std::size_t max_len);

}  // namespace exsched::orienteering
