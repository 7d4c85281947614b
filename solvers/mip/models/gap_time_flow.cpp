// The time-flow formulation of the gap model: the start of a visit carried
// by the arc it leaves on.
#include "exsched/mip/gap_model.hpp"

#include <algorithm>
#include <vector>

namespace exsched::mip {

double GapModel::time_flow_latest(const Arc& a) const {
  const Node& u = nodes_[static_cast<std::size_t>(a.from)];
  // Leaving for the end: also in time to get there (l_i may allow a later
  // start only through a shortcut visit). Leaving for visit j: in time to
  // start j by its latest start l_j (l_i is the latest over all of i's
  // successors, so this is tighter per arc).
  if (a.to == kEnd) return std::min(u.l, p_->robots[0].t_end - separation(a.from, kEnd));
  return std::min(u.l, nodes_[static_cast<std::size_t>(a.to)].l - separation(a.from, a.to));
}

void GapModel::add_time_flow_rows() {
  const Robot& r = p_->robots[0];
  std::vector<Entry> row;
  // The start of i is carried by the arc it leaves on, inside i's window:
  // e_i x_ij <= w_ij <= hi_ij x_ij. The model holds v_ij = w_ij - e_i x_ij,
  // so the lower half is the column bound v_ij >= 0 (one row per arc, not
  // two; the same relaxation).
  for (const Arc& a : arcs_) {
    tick(1);
    if (a.w_col < 0) continue;
    const double room = time_flow_latest(a) - nodes_[static_cast<std::size_t>(a.from)].e;
    if (room == 0.0) continue;  // v_ij is fixed at 0 by its bounds
    mip_.lp.add_row(-kInf, 0.0, {{a.w_col, 1.0}, {a.col, -room}}, name("vup", a.from, a.to));
  }
  // Arrival at j (from the start or from a visit) is no later than j's start:
  //   sum_i (v_ij + (e_i + s_ij) x_ij) + sum_(s,j) (T0 + s_sj) x_sj <= sum_k (v_jk + e_j x_jk).
  for (int j = 0; j < static_cast<int>(nodes_.size()); ++j) {
    tick(in_arcs_[static_cast<std::size_t>(j)].size() + out_arcs_[static_cast<std::size_t>(j)].size());
    row.clear();
    for (int id : in_arcs_[static_cast<std::size_t>(j)]) {
      const Arc& a = arcs_[static_cast<std::size_t>(id)];
      const double s = separation(a.from, j);
      if (a.from < 0) {
        row.push_back({a.col, r.t_begin + s});
      } else {
        row.push_back({a.w_col, 1.0});
        row.push_back({a.col, nodes_[static_cast<std::size_t>(a.from)].e + s});
      }
    }
    const double ej = nodes_[static_cast<std::size_t>(j)].e;
    for (int id : out_arcs_[static_cast<std::size_t>(j)]) {
      const Arc& a = arcs_[static_cast<std::size_t>(id)];
      row.push_back({a.w_col, -1.0});
      row.push_back({a.col, -ej});
    }
    mip_.lp.add_row(-kInf, 0.0, row, name("arrive", j));
  }
}

}  // namespace exsched::mip
