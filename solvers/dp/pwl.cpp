// Non-decreasing piecewise-linear functions (pwl.hpp): the extension of a
// label's value function by one visit (shift, add the visit's reward, prefix
// maximum), pointwise dominance and the start that reaches a value.
#include "pwl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace exsched::dp::pwl {

namespace {

constexpr double kTimeEps = 1e-12;
constexpr double kValueEps = 1e-9;

// Appends (t, v) to the function that starts at out[first], dropping a
// middle point collinear with its neighbours.
void push(std::vector<Pt>& out, std::size_t first, double t, double v) {
  const std::size_t n = out.size() - first;
  if (n >= 1 && t <= out.back().t + kTimeEps) {  // same time: keep the larger value
    out.back().v = std::max(out.back().v, v);
    return;
  }
  if (n >= 2) {
    const Pt& a = out[out.size() - 2];
    const Pt& b = out.back();
    const double s1 = (b.v - a.v) / (b.t - a.t), s2 = (v - b.v) / (t - b.t);
    if (std::abs(s1 - s2) <= 1e-12 * std::max(1.0, std::abs(s1))) {
      out.back() = {t, v};
      return;
    }
  }
  out.push_back({t, v});
}

}  // namespace

double value_at(const Pt* f, int n, double t) {
  if (t < f[0].t - kTimeEps) return -std::numeric_limits<double>::infinity();
  if (n == 1 || t <= f[0].t) return f[0].v;
  if (t >= f[n - 1].t) return f[n - 1].v;
  const Pt* it = std::upper_bound(f, f + n, t, [](double x, const Pt& q) { return x < q.t; });
  const Pt& b = *it;
  const Pt& a = *(it - 1);
  return a.v + (t - a.t) / (b.t - a.t) * (b.v - a.v);
}

int extend(const Pt* f, int n, double start_t, double d, double lo, double hi, const Reward& r,
           std::vector<Pt>& out) {
  const double base = f ? f[0].t + d : start_t;
  lo = std::max(lo, base);
  if (lo > hi + 1e-9) return 0;
  hi = std::max(hi, lo);
  // Every time where F(. - d) or r changes slope, within [lo, hi].
  thread_local std::vector<double> times;
  times.clear();
  times.push_back(lo);
  const auto& rp = r.points();
  std::size_t ri = 0;
  int fi = 0;
  while (true) {
    double next = hi;
    while (f && fi < n && f[fi].t + d <= lo) ++fi;
    while (ri < rp.size() && rp[ri].t <= lo) ++ri;
    if (f && fi < n) next = std::min(next, f[fi].t + d);
    if (!r.is_constant() && ri < rp.size()) next = std::min(next, rp[ri].t);
    if (next >= hi) break;
    if (next > times.back() + kTimeEps) times.push_back(next);
    if (f && fi < n && f[fi].t + d <= next) ++fi;
    if (ri < rp.size() && rp[ri].t <= next) ++ri;
  }
  if (hi > times.back() + kTimeEps) times.push_back(hi);
  auto g = [&](double t) {
    const double base_v = f ? value_at(f, n, std::max(t - d, f[0].t)) : 0.0;
    return base_v + r.at(t);
  };
  // The prefix maximum of g, linear between the times.
  const std::size_t first = out.size();
  double t1 = times[0], g1 = g(t1), m = g1;
  out.push_back({t1, g1});
  for (std::size_t k = 1; k < times.size(); ++k) {
    const double t2 = times[k], g2 = g(t2);
    if (g2 > m + kValueEps * 1e-3) {
      // H is flat at m until g rises above it: at t1, or where g crosses m inside the piece.
      const double tc = g1 < m ? t1 + (m - g1) / (g2 - g1) * (t2 - t1) : t1;
      push(out, first, tc, m);
      push(out, first, t2, g2);
      m = g2;
    }
    t1 = t2, g1 = g2;
  }
  return static_cast<int>(out.size() - first);
}

bool dominates(const Pt* a, int na, const Pt* b, int nb) {
  if (a[0].t > b[0].t + kTimeEps) return false;
  if (a[na - 1].v < b[nb - 1].v - kValueEps) return false;
  if (value_at(a, na, b[0].t) >= b[nb - 1].v - kValueEps) return true;
  // Both linear between the union of their points and constant after: compare there.
  int i = 0;
  while (i < na && a[i].t < b[0].t) ++i;
  int j = 0;
  while (i < na || j < nb) {
    const double t = (j >= nb || (i < na && a[i].t < b[j].t)) ? a[i++].t : b[j++].t;
    if (value_at(a, na, t) < value_at(b, nb, t) - kValueEps) return false;
  }
  return true;
}

double first_reach(const Pt* h, int n, double level) {
  if (h[0].v >= level - kValueEps) return h[0].t;
  for (int k = 1; k < n; ++k) {
    if (h[k].v < level - kValueEps) continue;
    const Pt& a = h[k - 1];
    const Pt& b = h[k];
    if (b.v <= a.v) return b.t;
    return std::clamp(a.t + (level - a.v) / (b.v - a.v) * (b.t - a.t), a.t, b.t);
  }
  return h[n - 1].t;
}

}  // namespace exsched::dp::pwl
