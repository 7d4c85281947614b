#include "exsched/runner/transform.hpp"

#include <algorithm>
#include <cmath>

#include "exsched/problem/types.hpp"

namespace exsched::runner {

Problem widen_windows(Problem p, double factor, const std::string& where) {
  if (!(factor >= 1.0) || !std::isfinite(factor))
    throw InputError(where + ": widen_windows: expected a factor >= 1, got " + std::to_string(factor));
  Time lo = kInfTime, hi = -kInfTime;
  for (const Robot& r : p.robots) lo = std::min(lo, r.t_begin), hi = std::max(hi, r.t_end);
  for (Visit& v : p.visits) {
    Time o = v.window_open, c = v.window_close;
    if (std::isfinite(o) && std::isfinite(c)) {
      const Time mid = 0.5 * (o + c), half = 0.5 * (c - o) * factor;
      o = mid - half;
      c = mid + half;
    }
    o = std::max(o, lo);
    c = std::min(c, hi);
    if (o <= c) v.window_open = o, v.window_close = c;  // else: outside every interval, left as it was
  }
  validate(p, where);
  return p;
}

}  // namespace exsched::runner
