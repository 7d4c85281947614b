// Time-dependent rewards in the gap model: one binary per linear piece of the
// reward on the visit's effective window (the formulation is in gap_model.hpp).
#include <algorithm>
#include <cmath>

#include "exsched/mip/gap_model.hpp"
#include "gap_model_detail.hpp"

namespace exsched::mip {

namespace {
using detail::kTimeEps;
constexpr int kSegmentPriority = 2;  // as visit variables: they decide the objective

}  // namespace

void GapModel::add_reward_segments(int i) {
  Node& nd = nodes_[static_cast<std::size_t>(i)];
  const Reward& rw = p_->visit(nd.visit).reward;
  if (rw.is_constant()) return;
  // Breakpoints of the reward inside [e, l], with the window's ends.
  std::vector<double> ts{nd.e};
  for (const Reward::Point& pt : rw.points())
    if (pt.t > nd.e + kTimeEps && pt.t < nd.l - kTimeEps) ts.push_back(pt.t);
  if (nd.l > nd.e + kTimeEps) ts.push_back(nd.l);
  bool flat = true;
  for (double t : ts) flat = flat && std::abs(rw.at(t) - rw.at(nd.e)) <= 1e-12;
  if (flat) {  // constant on this window after all: the y cost says it all
    nd.reward = rw.at(nd.e);
    mip_.lp.set_cost(nd.y_col, -nd.reward);
    return;
  }
  mip_.lp.set_cost(nd.y_col, 0.0);  // the pieces carry the reward
  std::vector<Entry> pick{{nd.y_col, -1.0}}, sum_u;
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const double t0 = ts[k], t1 = ts[k + 1];
    const double beta = (rw.at(t1) - rw.at(t0)) / (t1 - t0);
    const double alpha = rw.at(t0) - beta * t0;
    const int kk = static_cast<int>(k);
    Segment sg{t0, t1, alpha, beta, -1, -1};
    sg.z_col = mip_.add_col(-alpha, 0.0, 1.0, true, name("z", i, kk), kSegmentPriority);
    sg.u_col = mip_.add_col(-beta, 0.0, t1, false, name("u", i, kk));
    mip_.lp.add_row(0.0, kInf, {{sg.u_col, 1.0}, {sg.z_col, -t0}}, name("ulo", i, kk));
    mip_.lp.add_row(-kInf, 0.0, {{sg.u_col, 1.0}, {sg.z_col, -t1}}, name("uup", i, kk));
    pick.push_back({sg.z_col, 1.0});
    sum_u.push_back({sg.u_col, -1.0});
    nd.segments.push_back(sg);
  }
  mip_.lp.add_row(0.0, 0.0, pick, name("piece", i, 0));
  if (formulation_ == GapFormulation::big_m) {
    // t_i - sum_k u_ik in [e_i (1 - y_i), l_i (1 - y_i)]: equal when visited.
    std::vector<Entry> row = sum_u;
    row.push_back({nd.t_col, 1.0});
    row.push_back({nd.y_col, nd.l});
    mip_.lp.add_row(-kInf, nd.l, row, name("tup", i, 0));
    row.back() = {nd.y_col, nd.e};
    mip_.lp.add_row(nd.e, kInf, row, name("tlo", i, 0));
  } else {
    // The start carried on the out-arcs, sum_j (v_ij + e_i x_ij), is the
    // start on the chosen piece.
    std::vector<Entry> row = sum_u;
    for (int id : out_arcs_[static_cast<std::size_t>(i)]) {
      row.push_back({arcs_[static_cast<std::size_t>(id)].w_col, 1.0});
      row.push_back({arcs_[static_cast<std::size_t>(id)].col, nd.e});
    }
    mip_.lp.add_row(0.0, 0.0, row, name("tflow", i, 0));
  }
}

double GapModel::start_value(int i, const std::vector<double>& x) const {
  const Node& nd = nodes_[static_cast<std::size_t>(i)];
  if (nd.t_col >= 0) return x[static_cast<std::size_t>(nd.t_col)];
  double t = 0.0;
  for (int id : out_arcs_[static_cast<std::size_t>(i)]) {
    const Arc& a = arcs_[static_cast<std::size_t>(id)];
    t += x[static_cast<std::size_t>(a.w_col)] + nd.e * x[static_cast<std::size_t>(a.col)];
  }
  return t;
}

}  // namespace exsched::mip
