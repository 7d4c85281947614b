#pragma once
// Non-decreasing piecewise-linear functions of time, the values of the
// time-dependent labels (docs/dp.md, "Time-dependent rewards"). A function is
// a list of points (t strictly increasing): -infinity before the first t,
// linear between points, constant after the last. F(t) of a label is the
// best reward of its partial route with its last visit started at or before
// t, so F never decreases.
#include <vector>

#include "exsched/problem/reward.hpp"

namespace exsched::dp::pwl {

struct Pt {
  double t, v;
};

/// F(t); -infinity before the first point. f non-empty.
double value_at(const Pt* f, int n, double t);

/// H(t) = max over s in [lo, t], s <= hi, s >= f's first t + d, of
/// F(s - d) + r(s): the extension by a step of d time units to a visit whose
/// start window is [lo, hi] and whose reward is r (waiting allowed, so the
/// start s is free in the window). Appends H's points to `out` and returns
/// how many (0: no start fits). F is f (n points, n > 0); f == nullptr means
/// F = 0 from `start_t` on (the empty route), then d is unused.
int extend(const Pt* f, int n, double start_t, double d, double lo, double hi, const Reward& r,
           std::vector<Pt>& out);

/// A(t) >= B(t) for every t (A starts no later than B and is nowhere below it).
bool dominates(const Pt* a, int na, const Pt* b, int nb);

/// The first s with H(s) >= level (H's level is reached at some point;
/// H continuous where it is finite).
double first_reach(const Pt* h, int n, double level);

}  // namespace exsched::dp::pwl
