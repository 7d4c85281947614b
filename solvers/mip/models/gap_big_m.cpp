// The big-M formulation's time rows of the gap model: time along the arcs,
// and the arrival bounds aggregated over a visit's arcs.
#include "exsched/mip/gap_model.hpp"

#include <vector>

#include "models/gap_model_detail.hpp"

namespace exsched::mip {

using detail::kTimeEps;

void GapModel::add_big_m_rows(bool windows) {
  const GapFormulation f = formulation_;
  const Robot& r = p_->robots[0];
  const int k = static_cast<int>(nodes_.size());
  std::vector<Entry> row;
  // Time along the arcs between visits, with the tightest big-M. The arcs
  // from the start and to the end are covered by the bounds e_i and l_i when
  // those come from direct travel; a shortcut visit (a traversal shorter than
  // the travel between its ends) makes e_i earlier or l_i later than the
  // direct arc allows, and then the arc gets its own lifted bound:
  //   t_i >= e_i + (t0 + s_si - e_i) x_si,   t_i <= l_i - (l_i + s_ie - t1) x_ie.
  for (const Arc& a : arcs_) {
    tick(1);
    if (f != GapFormulation::big_m || (a.from < 0 && a.to < 0)) continue;
    if (a.from < 0 || a.to < 0) {
      const int i = a.from < 0 ? a.to : a.from;
      const Node& nd = nodes_[static_cast<std::size_t>(i)];
      if (a.from < 0) {
        const double lift = r.t_begin + separation(kStart, i) - nd.e;
        if (lift > kTimeEps) mip_.lp.add_row(nd.e, kInf, {{nd.t_col, 1.0}, {a.col, -lift}}, name("from_start", i));
      } else {
        const double lift = nd.l + separation(i, kEnd) - r.t_end;
        if (lift > kTimeEps) mip_.lp.add_row(-kInf, nd.l, {{nd.t_col, 1.0}, {a.col, lift}}, name("to_end", i));
      }
      continue;
    }
    const Node& u = nodes_[static_cast<std::size_t>(a.from)];
    const Node& v = nodes_[static_cast<std::size_t>(a.to)];
    const double s = separation(a.from, a.to);
    const double big_m = u.l + s - v.e;
    if (big_m <= 0.0) continue;  // t_v >= t_u + s holds for every t in the boxes
    // t_v - t_u - M x_uv >= s - M
    mip_.lp.add_row(s - big_m, kInf, {{v.t_col, 1.0}, {u.t_col, -1.0}, {a.col, -big_m}},
                    name("time", a.from, a.to));
  }
  // Arrival bounds aggregated over the arcs into (out of) a visit: at most
  // one of them is used, and it bounds the start from below (above):
  //   t_j >= e_j + sum_i (e_i + s_ij - e_j)^+ x_ij,   t_i <= l_i - sum_j (l_i + s_ij - l_j)^+ x_ij.
  // Valid at every integral point; in the relaxation they tie the times to
  // the arcs. Added when some window is narrower than the interval allows
  // (without windows they cost LP time and move no bound).
  if (f == GapFormulation::big_m && windows) {
    for (int j = 0; j < k; ++j) {
      const Node& v = nodes_[static_cast<std::size_t>(j)];
      row.assign({{v.t_col, 1.0}});
      for (int id : in_arcs_[static_cast<std::size_t>(j)]) {
        const Arc& a = arcs_[static_cast<std::size_t>(id)];
        if (a.from < 0) continue;
        const double lift = nodes_[static_cast<std::size_t>(a.from)].e + separation(a.from, j) - v.e;
        if (lift > kTimeEps) row.push_back({a.col, -lift});
      }
      if (row.size() > 1) mip_.lp.add_row(v.e, kInf, row, name("early", j));
      row.assign({{v.t_col, 1.0}});
      for (int id : out_arcs_[static_cast<std::size_t>(j)]) {
        const Arc& a = arcs_[static_cast<std::size_t>(id)];
        if (a.to < 0) continue;
        const double lift = v.l + separation(j, a.to) - nodes_[static_cast<std::size_t>(a.to)].l;
        if (lift > kTimeEps) row.push_back({a.col, lift});
      }
      if (row.size() > 1) mip_.lp.add_row(-kInf, v.l, row, name("late", j));
    }
  }
}

}  // namespace exsched::mip
