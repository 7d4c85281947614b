// The gap orienteering MIP: building it from a Problem (the effective
// windows, the window split, the rows of each formulation and the
// translation between schedules and column vectors are in the gap_*.cpp
// beside this file). The formulation is in gap_model.hpp.
#include "exsched/mip/gap_model.hpp"

#include <algorithm>
#include <cmath>

#include "models/gap_model_detail.hpp"

namespace exsched::mip {

using detail::kTimeEps;

namespace {
// Branching priorities: visits first (they decide the objective), then arcs.
constexpr int kVisitPriority = 2;
constexpr int kArcPriority = 1;

std::string make_name(const char* prefix, int a, int b = -1000) {
  std::string s(prefix);
  auto part = [&s](int v) {
    s.push_back('_');
    if (v == GapModel::kStart) s.append("s");
    else if (v == GapModel::kEnd) s.append("e");
    else s.append(std::to_string(v));
  };
  part(a);
  if (b != -1000) part(b);
  return s;
}
}  // namespace

std::string GapModel::name(const char* prefix, int a, int b) const {
  return names_ ? make_name(prefix, a, b) : std::string();
}

std::string GapModel::unsupported_reason(const Problem& p) {
  if (p.robots.empty()) return "the gap MIP needs a robot";
  for (const Robot& other : p.robots)
    if (other.start != p.robots[0].start || other.end != p.robots[0].end || other.t_begin != p.robots[0].t_begin ||
        other.t_end != p.robots[0].t_end)
      return "the gap MIP models a team of identical robots only (one flow of m units): robot '" + other.name +
             "' differs from '" + p.robots[0].name + "' in its start, end or interval";
  if (p.has_required())
    return "the gap MIP takes optional visits only (the pipeline splits a problem with requests into gaps)";
  const Robot& r = p.robots[0];
  if (!std::isfinite(r.t_begin) || !std::isfinite(r.t_end)) return "the robot's interval must be finite";
  for (const Objective& o : p.objectives)
    if (o.kind == ObjectiveKind::travel_time)
      return "objective '" + o.name + "' (travel time) is not modelled; the gap MIP maximises reward";
  return {};
}

double GapModel::compute_separation(int from, int to) const {
  const Robot& r = p_->robots[0];
  double s = 0.0;
  SiteId a = r.start, b = r.end;
  if (from >= 0) {
    const Visit& v = p_->visit(nodes_[static_cast<std::size_t>(from)].visit);
    s += v.duration;
    a = v.to;
  }
  if (to >= 0) b = p_->visit(nodes_[static_cast<std::size_t>(to)].visit).from;
  return s + p_->t(a, b);
}

GapModel::GapModel(const Problem& caller, GapFormulation f, bool names, double window_split, BuildStop stop)
    : p_(&caller), caller_(&caller), formulation_(f), names_(names), stop_(std::move(stop)) {
  tick(0);
  split_windows(caller, window_split);
  const Problem& p = *p_;
  const Robot& r = p.robots[0];  // every robot's (identical: unsupported_reason)
  robots_ = static_cast<int>(p.robots.size());
  const double m = robots_;
  mip_.name = p.name.empty() ? "gap" : p.name;
  mip_.objective_scale = -1.0;  // maximise reward = minimise its negation
  node_of_visit_.assign(p.visits.size(), -1);

  compute_windows();
  const int k = static_cast<int>(nodes_.size());
  sep_stride_ = static_cast<std::size_t>(k) + 1;
  // Row by row into reserved storage (row a + 1, column b; 0 on the
  // diagonal): zero-filling it first would touch every page between two
  // looks at the clock.
  sep_.clear();
  sep_.reserve(sep_stride_ * sep_stride_);
  for (int a = kStart; a < k; ++a, tick(static_cast<std::uint64_t>(k)))
    for (int b = 0; b <= k; ++b) sep_.push_back(a == b ? 0.0 : compute_separation(a, b == k ? kEnd : b));
  triangle_ = separations_obey_triangle();
  // Whether some window is narrower than the interval allows.
  bool windows = false;
  for (const Node& nd : nodes_) {
    const Visit& v = p.visit(nd.visit);
    windows = windows || v.window_open > r.t_begin + p.t(r.start, v.from) + kTimeEps ||
              v.window_close < r.t_end - v.duration - p.t(v.to, r.end) - kTimeEps;
  }
  if (f == GapFormulation::budget_or_time_flow)
    f = budget_is_exact(windows) ? GapFormulation::budget : GapFormulation::time_flow;
  if (f == GapFormulation::budget && !budget_is_exact(windows)) f = GapFormulation::big_m;
  formulation_ = f;
  for (int i = 0; i < k; ++i) {
    Node& nd = nodes_[static_cast<std::size_t>(i)];
    nd.y_col = mip_.add_col(-nd.reward, 0.0, 1.0, true, name("y", i), kVisitPriority);
  }
  out_arcs_.assign(static_cast<std::size_t>(k), {});
  in_arcs_.assign(static_cast<std::size_t>(k), {});
  auto add_arc = [&](int a, int b) {
    // The direct arc carries the robots that stay home (0..m); every other
    // arc is used at most once (a visit is made at most once).
    const double ub = a == kStart && b == kEnd ? m : 1.0;
    const int col = mip_.add_col(0.0, 0.0, ub, true, name("x", a, b), kArcPriority);
    const int id = static_cast<int>(arcs_.size());
    arcs_.push_back({a, b, col});
    if (a >= 0) out_arcs_[static_cast<std::size_t>(a)].push_back(id);
    else start_arcs_.push_back(id);
    if (b >= 0) in_arcs_[static_cast<std::size_t>(b)].push_back(id);
    else end_arcs_.push_back(id);
    return id;
  };
  if (!infeasible_) direct_arc_ = add_arc(kStart, kEnd);
  for (int i = 0; i < k; ++i) add_arc(kStart, i);
  for (int i = 0; i < k; ++i) {
    tick(static_cast<std::uint64_t>(k));
    const Node& a = nodes_[static_cast<std::size_t>(i)];
    const int ga = p.visit(a.visit).mutex;
    for (int j = 0; j < k; ++j) {
      if (i == j) continue;
      const Node& b = nodes_[static_cast<std::size_t>(j)];
      const int gb = p.visit(b.visit).mutex;
      if ((ga >= 0 && ga == gb) || a.e + separation(i, j) > b.l + kTimeEps) {
        ++arcs_eliminated_;
        continue;
      }
      add_arc(i, j);
    }
  }
  for (int i = 0; i < k; ++i) add_arc(i, kEnd);
  if (f == GapFormulation::big_m) {
    for (int i = 0; i < k; ++i) {
      Node& nd = nodes_[static_cast<std::size_t>(i)];
      nd.t_col = mip_.add_col(0.0, nd.e, nd.l, false, name("t", i));
    }
  } else if (f == GapFormulation::time_flow) {
    // v_ij = w_ij - e_i x_ij in [0, hi_ij - e_i] (see add_time_flow_rows).
    for (Arc& a : arcs_)
      if (a.from >= 0)
        a.w_col = mip_.add_col(0.0, 0.0, std::max(0.0, time_flow_latest(a) - nodes_[static_cast<std::size_t>(a.from)].e), false,
                               name("v", a.from, a.to));
  }

  for (int i = 0; i < k; ++i, tick(1)) add_reward_segments(i);

  // Leave the start once, reach the end once (m times for a team).
  std::vector<Entry> row;
  // (The direct arc start -> end is in both lists.)
  for (int a : start_arcs_) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
  mip_.lp.add_row(m, m, row, "leave_start");
  row.clear();
  for (int a : end_arcs_) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
  mip_.lp.add_row(m, m, row, "reach_end");
  // Flow through each visit equals its visit variable.
  for (int i = 0; i < k; ++i) {
    tick(in_arcs_[static_cast<std::size_t>(i)].size() + out_arcs_[static_cast<std::size_t>(i)].size());
    const int y = nodes_[static_cast<std::size_t>(i)].y_col;
    row.assign({{y, -1.0}});
    for (int a : in_arcs_[static_cast<std::size_t>(i)]) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
    mip_.lp.add_row(0.0, 0.0, row, name("in", i));
    row.assign({{y, -1.0}});
    for (int a : out_arcs_[static_cast<std::size_t>(i)]) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
    mip_.lp.add_row(0.0, 0.0, row, name("out", i));
  }
  if (f == GapFormulation::time_flow) add_time_flow_rows();
  add_big_m_rows(windows);
  // The time budget, the classic orienteering knapsack: the separations
  // along the route (durations and travel) fit the interval. Implied by the
  // time variables at integral points, but much stronger in the relaxation.
  // A team shares m intervals (weaker: one robot may use more than its own).
  row.clear();
  for (const Arc& a : arcs_) {
    const double s = separation(a.from, a.to);
    if (s > 0.0) row.push_back({a.col, s});
  }
  if (!row.empty()) mip_.lp.add_row(-kInf, m * (r.t_end - r.t_begin), row, "budget");
  // At most one visit per mutex group.
  std::vector<std::pair<int, int>> groups;  // (group, node)
  for (int i = 0; i < k; ++i) {
    const int g = p.visit(nodes_[static_cast<std::size_t>(i)].visit).mutex;
    if (g >= 0) groups.push_back({g, i});
  }
  std::sort(groups.begin(), groups.end());
  for (std::size_t a = 0; a < groups.size();) {
    std::size_t b = a;
    row.clear();
    while (b < groups.size() && groups[b].first == groups[a].first)
      row.push_back({nodes_[static_cast<std::size_t>(groups[b++].second)].y_col, 1.0});
    if (row.size() >= 2) mip_.lp.add_row(-kInf, 1.0, row, "mutex_" + std::to_string(groups[a].first));
    a = b;
  }
  stop_ = nullptr;
}

}  // namespace exsched::mip
