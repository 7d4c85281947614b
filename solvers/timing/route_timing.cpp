// Route timing: bounds along the chain, the grid DP, and the multi-start
// Ipopt solve with repair, polish and the never-worse rule.
#include "exsched/solvers/timing/route_timing.hpp"

#include <algorithm>
#include <cmath>

#include "ipopt_nlp.hpp"

namespace exsched::timing {

bool propagate_bounds(std::vector<TimedStep>& s) {
  for (std::size_t i = 1; i < s.size(); ++i) s[i].lo = std::max(s[i].lo, s[i - 1].lo + s[i - 1].sep);
  for (std::size_t i = s.size(); i-- > 1;) s[i - 1].hi = std::min(s[i - 1].hi, s[i].hi - s[i - 1].sep);
  for (const TimedStep& t : s)
    if (!(t.lo <= t.hi)) return false;
  return true;
}

double route_value(std::span<const TimedStep> steps, std::span<const Time> starts) {
  double v = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i].reward) v += steps[i].reward->exact(starts[i]);
  return v;
}

bool route_feasible(std::span<const TimedStep> steps, std::span<const Time> starts, double tol) {
  if (starts.size() != steps.size()) return false;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!std::isfinite(starts[i]) || starts[i] < steps[i].lo - tol || starts[i] > steps[i].hi + tol) return false;
    if (i + 1 < steps.size() && starts[i + 1] < starts[i] + steps[i].sep - tol) return false;
  }
  return true;
}

GridDpResult grid_dp(std::span<const TimedStep> steps, double step) {
  GridDpResult out;
  const std::size_t n = steps.size();
  if (n == 0) {
    out.value = 0.0;
    return out;
  }
  std::vector<std::vector<Time>> grid(n);
  for (std::size_t i = 0; i < n; ++i) {
    const TimedStep& s = steps[i];
    if (!(s.lo <= s.hi) || !std::isfinite(s.lo) || !std::isfinite(s.hi)) return out;
    for (std::size_t k = 0;; ++k) {
      const Time t = s.lo + static_cast<double>(k) * step;
      if (t >= s.hi - 1e-12) break;
      grid[i].push_back(t);
    }
    grid[i].push_back(s.hi);
  }
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  // value[i][k]: best reward of steps i.. with step i at grid[i][k];
  // next[i][k]: the grid index of step i + 1 on that best path.
  std::vector<std::vector<double>> value(n);
  std::vector<std::vector<std::size_t>> next(n);
  for (std::size_t i = n; i-- > 0;) {
    const std::vector<Time>& g = grid[i];
    value[i].assign(g.size(), kNone);
    next[i].assign(g.size(), 0);
    std::vector<double> suffix;    // suffix max of value[i + 1]
    std::vector<std::size_t> arg;  // where it is attained
    if (i + 1 < n) {
      const std::vector<double>& v = value[i + 1];
      suffix.assign(v.size(), kNone);
      arg.assign(v.size(), 0);
      for (std::size_t k = v.size(); k-- > 0;) {
        const bool take = k + 1 == v.size() || v[k] >= suffix[k + 1];
        suffix[k] = take ? v[k] : suffix[k + 1];
        arg[k] = take ? k : arg[k + 1];
      }
    }
    std::size_t j = 0;
    for (std::size_t k = 0; k < g.size(); ++k) {
      const double r = steps[i].reward ? steps[i].reward->exact(g[k]) : 0.0;
      if (i + 1 == n) {
        value[i][k] = r;
        continue;
      }
      const std::vector<Time>& h = grid[i + 1];
      while (j < h.size() && h[j] < g[k] + steps[i].sep - 1e-12) ++j;
      if (j == h.size() || suffix[j] == kNone) continue;
      value[i][k] = r + suffix[j];
      next[i][k] = arg[j];
    }
  }
  std::size_t k = 0;
  for (std::size_t q = 0; q < value[0].size(); ++q)
    if (value[0][q] > value[0][k]) k = q;
  if (value[0][k] == kNone) return out;
  out.value = value[0][k];
  for (std::size_t i = 0; i < n; ++i) {
    out.starts.push_back(grid[i][k]);
    if (i + 1 < n) k = next[i][k];
  }
  return out;
}

namespace {

// Forward pass: every start at least its bound and its predecessor's end;
// with propagated bounds this never exceeds hi.
void repair(std::span<const TimedStep> s, std::vector<Time>& x) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    double t = std::max(x[i], s[i].lo);
    if (i > 0) t = std::max(t, x[i - 1] + s[i - 1].sep);
    x[i] = std::min(t, s[i].hi);
  }
}

// The objective is separable: moving one start to a kink of its own curve
// (exact maxima of a piecewise-linear reward sit at kinks) changes only its
// own term; the move keeps both neighbours' separations.
void polish(std::span<const TimedStep> s, std::vector<Time>& x, double radius) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s[i].reward) continue;
    double a = std::max(s[i].lo, x[i] - radius);
    double b = std::min(s[i].hi, x[i] + radius);
    if (i > 0) a = std::max(a, x[i - 1] + s[i - 1].sep);
    if (i + 1 < s.size()) b = std::min(b, x[i + 1] - s[i].sep);
    double best = s[i].reward->exact(x[i]);
    for (const Time k : s[i].reward->kinks())
      if (k >= a && k <= b)
        if (const double v = s[i].reward->exact(k); v > best) best = v, x[i] = k;
  }
}

bool same(const std::vector<Time>& a, const std::vector<Time>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-9) return false;
  return true;
}

constexpr double kPinned = 1e-9;  // minutes

// One job on its way through time_routes: the propagated steps, the given
// times, the starts to solve from and the best found so far.
struct Prepared {
  std::vector<TimedStep> steps;
  std::vector<std::vector<Time>> starts;
  double best = -std::numeric_limits<double>::infinity();
  std::vector<Time> best_x;
  RouteTimingResult out;
};

// Bounds, the never-applicable cases, the starts. False: nothing to solve.
bool prepare(const RouteTimingJob& job, const RouteTimingOptions& o, Prepared& p) {
  RouteTimingResult& out = p.out;
  std::vector<TimedStep>& s = p.steps;
  s.assign(job.steps.begin(), job.steps.end());
  std::vector<Time> x0(job.given.begin(), job.given.end());
  bool fits = propagate_bounds(s);
  // Windows that propagation left a rounding error wide (1e-15 minutes) are
  // a fixed start: an interior point method would crawl in them.
  bool pinned = false;
  for (TimedStep& t : s)
    if (t.lo < t.hi && t.hi - t.lo <= kPinned) t.hi = t.lo, pinned = true;
  if (pinned) fits = propagate_bounds(s);
  if (x0.empty() && fits)
    for (const TimedStep& t : s) x0.push_back(t.lo);
  out.starts = x0;
  out.given_value = out.value = x0.size() == s.size() ? route_value(s, x0) : 0.0;
  if (s.empty()) return false;
  if (!fits || x0.size() != s.size()) {
    out.message = "no start times fit the windows";
    return false;
  }
  bool varies = false, slack = false;
  for (const TimedStep& t : s) {
    if (!std::isfinite(t.lo) || !std::isfinite(t.hi)) {
      out.message = "unbounded window";
      return false;
    }
    varies = varies || (t.reward && !t.reward->is_constant());
    slack = slack || t.lo < t.hi;
  }
  if (!varies) {
    out.message = "constant rewards";
    return false;
  }
  if (!slack) {
    out.message = "no slack: every start is fixed by the windows";
    return false;
  }
  auto add = [&](std::vector<Time> x) {
    for (const auto& y : p.starts)
      if (same(x, y)) return;
    p.starts.push_back(std::move(x));
  };
  if (route_feasible(s, x0, 1e-6)) add(x0);
  std::vector<Time> lo, hi;
  double widest = 0.0;
  for (const TimedStep& t : s) lo.push_back(t.lo), hi.push_back(t.hi), widest = std::max(widest, t.hi - t.lo);
  add(lo);
  add(hi);
  if (widest > 0.0 && o.grid_points > 0)
    if (GridDpResult dp = grid_dp(s, widest / o.grid_points); !dp.starts.empty()) add(std::move(dp.starts));
  return true;
}

// One converged point of `p`'s NLP: repaired, polished, kept when best.
void take(Prepared& p, std::vector<Time> x, const RouteTimingOptions& o) {
  repair(p.steps, x);
  if (o.polish) polish(p.steps, x, 0.5);
  const double v = route_value(p.steps, x);
  if (std::isfinite(v) && route_feasible(p.steps, x) && v > p.best) p.best = v, p.best_x = std::move(x);
}

void finish(Prepared& p) {
  RouteTimingResult& out = p.out;
  if (p.best_x.empty()) {
    out.fell_back = true;
    if (out.message.empty()) out.message = "ipopt: no feasible result";
    return;
  }
  if (p.best > out.given_value + 1e-9 * std::max(1.0, std::abs(out.given_value))) {
    out.improved = true;
    out.value = p.best;
    out.starts = std::move(p.best_x);
  }
}

}  // namespace

RouteTimingBatch time_routes(std::span<const RouteTimingJob> jobs, const RouteTimingOptions& o) {
  std::vector<Prepared> prep(jobs.size());
  std::vector<IpoptBlock> blocks;
  std::vector<std::size_t> owner;  // blocks[b] is a start of prep[owner[b]]
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (prepare(jobs[k], o, prep[k]))
      for (const std::vector<Time>& x : prep[k].starts) {
        blocks.push_back({prep[k].steps, x});
        owner.push_back(k);
        ++prep[k].out.starts_solved;
      }
  RouteTimingBatch batch;
  if (!blocks.empty()) {
    // Every start of every route in one solve.
    IpoptRun r = solve_stacked(blocks, o);
    ++batch.solves;
    batch.iterations += r.iterations;
    for (std::size_t k = 0; k < prep.size(); ++k)
      if (!prep[k].starts.empty()) ++prep[k].out.runs, prep[k].out.iterations += r.iterations;
    if (r.converged) {
      for (std::size_t b = 0; b < blocks.size(); ++b) take(prep[owner[b]], std::move(r.x[b]), o);
    } else if (blocks.size() == 1 || r.status == "maximum_cpu_time_exceeded") {
      // Nothing to isolate, or no time left to: every start failed.
      for (std::size_t b = 0; b < blocks.size(); ++b) ++prep[owner[b]].out.failures;
      for (Prepared& p : prep)
        if (!p.starts.empty()) p.out.message = "ipopt: " + r.status;
    } else {
      // A failure of the stacked solve may come from one start: each alone.
      for (std::size_t b = 0; b < blocks.size(); ++b) {
        Prepared& p = prep[owner[b]];
        IpoptRun one = solve_stacked(std::span(&blocks[b], 1), o);
        ++batch.solves, ++p.out.runs;
        batch.iterations += one.iterations, p.out.iterations += one.iterations;
        if (one.converged) {
          take(p, std::move(one.x.front()), o);
        } else {
          ++p.out.failures;
          p.out.message = "ipopt: " + one.status;
        }
      }
    }
  }
  for (Prepared& p : prep) {
    if (!p.starts.empty()) finish(p);
    batch.routes.push_back(std::move(p.out));
  }
  return batch;
}

RouteTimingResult time_route(std::span<const TimedStep> steps, std::span<const Time> given,
                             const RouteTimingOptions& options) {
  const RouteTimingJob job{steps, given};
  return std::move(time_routes(std::span(&job, 1), options).routes.front());
}

}  // namespace exsched::timing
