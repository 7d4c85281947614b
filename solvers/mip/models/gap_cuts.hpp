#pragma once
// What the separators and the rounding heuristic of the gap orienteering
// model (gap_*_cuts.cpp, gap_rounding.cpp) share: the violation and cut-count
// thresholds, and the earliest start of a visit after another.
#include <algorithm>
#include <cstddef>

#include "exsched/mip/gap_model.hpp"

namespace exsched::mip::detail {

// A connectivity cut is added when violated by more than this (fractional
// points); at integral points any violation is at least 1.
inline constexpr double kMinViolation = 1e-4;
inline constexpr std::size_t kMaxCutsPerRound = 60;

// Earliest start of `to` (a visit, or kEnd: the arrival at the end) after
// `from` started at t, waiting for to's window; kInf when to's latest start
// (the gap's end) is missed.
inline double next_start(const GapModel& g, int from, double t, int to) {
  const double s = t + g.separation(from, to);
  if (to == GapModel::kEnd) return s <= g.problem().robots[0].t_end + 1e-9 ? s : kInf;
  const GapModel::Node& n = g.nodes()[static_cast<std::size_t>(to)];
  const double start = std::max(n.e, s);
  return start <= n.l + 1e-9 ? start : kInf;
}

}  // namespace exsched::mip::detail
