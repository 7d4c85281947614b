#pragma once
// Transforms a suite applies to the instances of a file source before the
// jobs run (the result is written as native JSON into the runner's
// generated-instance cache, like a generator's instance).
#include "exsched/problem/problem.hpp"

namespace exsched::runner {

/// "widen_windows": every visit window [o, c] becomes [m - F*h, m + F*h]
/// (m = (o + c)/2, h = (c - o)/2, F = `factor` >= 1), clipped to the robots'
/// interval [min t_begin, max t_end]. A window unbounded on a side is only
/// clipped. The result is validated; throws InputError prefixed by `where`.
Problem widen_windows(Problem p, double factor, const std::string& where);

}  // namespace exsched::runner
