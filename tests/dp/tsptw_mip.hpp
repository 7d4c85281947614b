#pragma once
// A TSPTW as a MIP, for the reference solvers only (no backend models the
// TSPTW: the MIP backends maximise reward). Arcs x_ij (binary) from the
// start (node 0) and the visits (1..n) to the visits and the end (n+1);
// every visit entered and left once; start times T_i inside the windows,
// T_0 = t_begin, T_end <= t_end; T_j >= T_i + duration_i + travel_ij when
// x_ij = 1 (big-M with M_ij from the bounds of T_i and T_j, which also
// rules out subtours while every step takes time); minimise the travel of
// the arcs. Arcs that no start times allow are left out. Travel is
// p.t(to of i, from of j): no triangle inequality is used.
#include <algorithm>
#include <vector>

#include "exsched/mip/mip_model.hpp"
#include "exsched/problem/problem.hpp"

namespace exsched::dp::testing {

struct TsptwMip {
  bool empty_window = false;  // a visit's window and the interval do not meet: no route
  mip::MipModel model;
  std::vector<std::vector<int>> arc;  // arc[i][j]: column of x_ij, -1 when left out
};

inline TsptwMip tsptw_mip(const Problem& p) {
  using mip::Entry;
  const auto n = static_cast<int>(p.visits.size());
  const Robot& r = p.robots.at(0);
  TsptwMip m;
  m.model.name = "tsptw";
  // Node data: 0 the start, 1..n the visits, n+1 the end.
  std::vector<double> lo(static_cast<std::size_t>(n + 2)), hi(lo.size()), dur(lo.size(), 0.0);
  std::vector<SiteId> in(lo.size()), out(lo.size());
  lo[0] = hi[0] = r.t_begin;
  out[0] = r.start;
  for (int k = 1; k <= n; ++k) {
    const Visit& v = p.visits[static_cast<std::size_t>(k - 1)];
    const auto uk = static_cast<std::size_t>(k);
    lo[uk] = std::max(v.window_open, r.t_begin);
    hi[uk] = std::min(v.window_close, r.t_end);
    dur[uk] = v.duration;
    in[uk] = v.from;
    out[uk] = v.to;
  }
  const auto ue = static_cast<std::size_t>(n + 1);
  lo[ue] = r.t_begin;
  hi[ue] = r.t_end;
  in[ue] = r.end;
  std::vector<int> T(lo.size());
  for (std::size_t k = 0; k < lo.size(); ++k) {
    m.empty_window = m.empty_window || hi[k] < lo[k];
    T[k] = m.model.add_col(0.0, lo[k], std::max(lo[k], hi[k]), false);
  }
  m.arc.assign(lo.size(), std::vector<int>(lo.size(), -1));
  for (int i = 0; i <= n; ++i)
    for (int j = 1; j <= n + 1; ++j) {
      if (i == j || (i == 0 && j == n + 1 && n > 0)) continue;
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      const double c = p.t(out[ui], in[uj]);
      if (lo[ui] + dur[ui] + c > hi[uj] + 1e-9) continue;  // no start times allow it
      const int x = m.model.add_col(c, 0.0, 1.0, true);
      m.arc[ui][uj] = x;
      // T_j - T_i - M x_ij >= dur_i + c - M
      const double big = std::max(0.0, hi[ui] + dur[ui] + c - lo[uj]);
      m.model.lp.add_row(dur[ui] + c - big, mip::kInf,
                         {Entry{T[uj], 1.0}, Entry{T[ui], -1.0}, Entry{x, -big}});
    }
  for (int k = 0; k <= n + 1; ++k) {
    std::vector<Entry> into, from;
    for (int i = 0; i <= n + 1; ++i) {
      if (m.arc[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] >= 0)
        into.push_back({m.arc[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)], 1.0});
      if (m.arc[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] >= 0)
        from.push_back({m.arc[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)], 1.0});
    }
    if (k > 0) m.model.lp.add_row(1.0, 1.0, into);    // entered once (the end too)
    if (k <= n) m.model.lp.add_row(1.0, 1.0, from);   // left once (the start too)
  }
  return m;
}

}  // namespace exsched::dp::testing
