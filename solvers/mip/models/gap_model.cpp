// The gap orienteering MIP: building it from a Problem, and translating
// between schedules and column vectors. The formulation is in gap_model.hpp.
#include "exsched/mip/gap_model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "models/label_setting.hpp"

namespace exsched::mip {

namespace {
// Times are sums of rounded doubles; comparisons allow this much.
constexpr double kTimeEps = 1e-9;
// Branching priorities: visits first (they decide the objective), then arcs.
constexpr int kVisitPriority = 2;
constexpr int kArcPriority = 1;
// window-split: at most this many copies of one visit (a tiny share would
// otherwise make the model quadratic in thousands of copies).
constexpr int kMaxCopies = 20;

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
  if (p.robots.size() != 1) return "the gap MIP models exactly one robot";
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

void GapModel::split_windows(const Problem& p, double share) {
  const Robot& r = p.robots[0];
  const double width_max = share * (r.t_end - r.t_begin);
  if (!(width_max > 0.0)) return;
  int next_group = 0;
  for (const Visit& v : p.visits) next_group = std::max(next_group, v.mutex + 1);
  auto split = std::make_unique<Problem>(p);
  split->visits.clear();
  copies_.assign(p.visits.size(), {});
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    // Clipped to the interval only: bounds from travel could cut off a
    // shortcut's starts (see the label setting below).
    const double lo = std::max(v.window_open, r.t_begin), hi = std::min(v.window_close, r.t_end);
    const double pieces = v.reward.is_constant() && !v.required && hi > lo ? std::ceil((hi - lo) / width_max - 1e-9) : 1.0;
    const int n = static_cast<int>(std::min(pieces, static_cast<double>(kMaxCopies)));
    const int group = n > 1 && v.mutex < 0 ? next_group++ : v.mutex;
    if (n > 1) ++visits_split_;
    for (int q = 0; q < n; ++q) {
      Visit c = v;
      if (n > 1) {
        c.name.push_back('#');
        c.name.append(std::to_string(q));
        c.window_open = lo + (hi - lo) * q / n;
        c.window_close = q + 1 == n ? hi : lo + (hi - lo) * (q + 1) / n;
        c.mutex = group;
      }
      copies_[i].push_back(static_cast<int>(split->visits.size()));
      original_.push_back(visit_id(i));
      split->visits.push_back(std::move(c));
    }
  }
  if (visits_split_ == 0) {
    copies_.clear();
    original_.clear();
    return;
  }
  split_ = std::move(split);
  p_ = split_.get();
}

GapModel::GapModel(const Problem& caller, GapFormulation f, bool names, double window_split)
    : p_(&caller), caller_(&caller), formulation_(f), names_(names) {
  split_windows(caller, window_split);
  const Problem& p = *p_;
  const Robot& r = p.robots[0];
  mip_.name = p.name.empty() ? "gap" : p.name;
  mip_.objective_scale = -1.0;  // maximise reward = minimise its negation
  node_of_visit_.assign(p.visits.size(), -1);

  // Visits that fit the interval, with their effective window [e, l]. e is
  // a lower bound on any start of the visit, l an upper bound: the earliest
  // arrival and the latest departure over every path of visits, by label
  // setting over the visits (O(n^2)). When travel obeys the triangle
  // inequality through visits this is the direct travel from the start (to
  // the end); a traversal shorter than the travel between its ends is a
  // shortcut, and bounds from direct travel alone would cut off feasible
  // schedules (and could call a feasible gap infeasible).
  // A visit without reward is only worth modelling as such a shortcut.
  auto shortcut = [&](const Visit& v) { return v.duration < p.t(v.from, v.to) - kTimeEps; };
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    if (!v.reward.is_constant() || v.reward.at(0.0) > 0.0 || shortcut(v)) cand.push_back(i);
  }
  const std::size_t c = cand.size();
  auto sep = [&](std::size_t a, std::size_t b) {  // visit a then visit b (indices into cand)
    return p.visits[cand[a]].duration + p.t(p.visits[cand[a]].to, p.visits[cand[b]].from);
  };
  std::vector<double> e(c), l(c);
  for (std::size_t a = 0; a < c; ++a) {
    const Visit& v = p.visits[cand[a]];
    e[a] = std::max(v.window_open, r.t_begin + p.t(r.start, v.from));
    l[a] = std::min(v.window_close, r.t_end - v.duration - p.t(v.to, r.end));
  }
  // Forward, earliest first; a visit that cannot start in its window is no
  // way through.
  detail::label_setting(e, std::less<double>(), [&](std::size_t u) {
    if (e[u] > p.visits[cand[u]].window_close + kTimeEps) return;
    for (std::size_t b = 0; b < c; ++b)
      e[b] = std::min(e[b], std::max(p.visits[cand[b]].window_open, e[u] + sep(u, b)));
  });
  // Backward, latest first, through the visits some path can hold.
  detail::label_setting(l, std::greater<double>(), [&](std::size_t u) {
    if (e[u] > l[u] + kTimeEps) return;
    for (std::size_t a = 0; a < c; ++a)
      l[a] = std::max(l[a], std::min(p.visits[cand[a]].window_close, l[u] - sep(a, u)));
  });
  // The end is reachable directly or through some visit.
  double arrive_end = r.t_begin + p.t(r.start, r.end);
  for (std::size_t a = 0; a < c; ++a)
    if (e[a] <= l[a] + kTimeEps)
      arrive_end = std::min(arrive_end, e[a] + p.visits[cand[a]].duration + p.t(p.visits[cand[a]].to, r.end));
  if (arrive_end > r.t_end + kTimeEps) infeasible_ = true;
  for (std::size_t a = 0; a < c; ++a) {
    const std::size_t i = cand[a];
    const Visit& v = p.visits[i];
    if (e[a] > l[a] + kTimeEps) continue;
    const double reward = v.reward.is_constant() ? v.reward.at(e[a]) : v.reward.max_on(e[a], std::max(e[a], l[a]));
    if (reward <= 0.0 && !shortcut(v)) continue;
    node_of_visit_[i] = static_cast<int>(nodes_.size());
    nodes_.push_back({visit_id(i), reward, e[a], std::max(e[a], l[a]), -1, -1, {}});
  }
  const int k = static_cast<int>(nodes_.size());
  sep_stride_ = static_cast<std::size_t>(k) + 1;
  sep_.assign(sep_stride_ * sep_stride_, 0.0);
  for (int a = kStart; a < k; ++a)
    for (int b = 0; b <= k; ++b) {
      if (a == b) continue;
      sep_[static_cast<std::size_t>(a + 1) * sep_stride_ + static_cast<std::size_t>(b)] = compute_separation(a, b == k ? kEnd : b);
    }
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
    const int col = mip_.add_col(0.0, 0.0, 1.0, true, name("x", a, b), kArcPriority);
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

  for (int i = 0; i < k; ++i) add_reward_segments(i);

  // Leave the start once, reach the end once.
  std::vector<Entry> row;
  // (The direct arc start -> end is in both lists.)
  for (int a : start_arcs_) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
  mip_.lp.add_row(1.0, 1.0, row, "leave_start");
  row.clear();
  for (int a : end_arcs_) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
  mip_.lp.add_row(1.0, 1.0, row, "reach_end");
  // Flow through each visit equals its visit variable.
  for (int i = 0; i < k; ++i) {
    const int y = nodes_[static_cast<std::size_t>(i)].y_col;
    row.assign({{y, -1.0}});
    for (int a : in_arcs_[static_cast<std::size_t>(i)]) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
    mip_.lp.add_row(0.0, 0.0, row, name("in", i));
    row.assign({{y, -1.0}});
    for (int a : out_arcs_[static_cast<std::size_t>(i)]) row.push_back({arcs_[static_cast<std::size_t>(a)].col, 1.0});
    mip_.lp.add_row(0.0, 0.0, row, name("out", i));
  }
  if (f == GapFormulation::time_flow) add_time_flow_rows();
  // Time along the arcs between visits, with the tightest big-M. The arcs
  // from the start and to the end are covered by the bounds e_i and l_i when
  // those come from direct travel; a shortcut visit (a traversal shorter than
  // the travel between its ends) makes e_i earlier or l_i later than the
  // direct arc allows, and then the arc gets its own lifted bound:
  //   t_i >= e_i + (t0 + s_si - e_i) x_si,   t_i <= l_i - (l_i + s_ie - t1) x_ie.
  for (const Arc& a : arcs_) {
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
  // The time budget, the classic orienteering knapsack: the separations
  // along the route (durations and travel) fit the interval. Implied by the
  // time variables at integral points, but much stronger in the relaxation.
  row.clear();
  for (const Arc& a : arcs_) {
    const double s = separation(a.from, a.to);
    if (s > 0.0) row.push_back({a.col, s});
  }
  if (!row.empty()) mip_.lp.add_row(-kInf, r.t_end - r.t_begin, row, "budget");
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
}

bool GapModel::budget_is_exact(bool windows) const {
  // Without binding windows a route is feasible exactly when its separations
  // fit the budget, provided they obey the triangle inequality
  // s_ab + s_bc >= s_ac (start a, visits b, end c): then no visit waits, and
  // every prefix (suffix) of the route is at least the direct separation
  // from the start (to the end), which is what e_i and l_i ask.
  if (windows || !triangle_) return false;
  for (const Node& nd : nodes_)
    if (!p_->visit(nd.visit).reward.is_constant()) return false;
  return true;
}

bool GapModel::separations_obey_triangle() const {
  // Rows of sep_: a in start, 0..k-1 (row a + 1); columns c in 0..k-1, end (k).
  const std::size_t k = nodes_.size(), w = sep_stride_;
  for (std::size_t ra = 0; ra <= k; ++ra) {
    const double* from_a = sep_.data() + ra * w;
    for (std::size_t b = 0; b < k; ++b) {
      if (ra == b + 1) continue;
      const double ab = from_a[b];
      const double* from_b = sep_.data() + (b + 1) * w;
      for (std::size_t c = 0; c <= k; ++c)
        if (ab + from_b[c] < from_a[c] - kTimeEps && c != b && c + 1 != ra) return false;
    }
  }
  return true;
}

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
    if (a.w_col < 0) continue;
    const double room = time_flow_latest(a) - nodes_[static_cast<std::size_t>(a.from)].e;
    if (room == 0.0) continue;  // v_ij is fixed at 0 by its bounds
    mip_.lp.add_row(-kInf, 0.0, {{a.w_col, 1.0}, {a.col, -room}}, name("vup", a.from, a.to));
  }
  // Arrival at j (from the start or from a visit) is no later than j's start:
  //   sum_i (v_ij + (e_i + s_ij) x_ij) + sum_(s,j) (T0 + s_sj) x_sj <= sum_k (v_jk + e_j x_jk).
  for (int j = 0; j < static_cast<int>(nodes_.size()); ++j) {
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

std::optional<std::vector<double>> GapModel::encode(const Schedule& s) const {
  if (!split_) return encode_model(s);
  if (s.routes.size() != 1) return std::nullopt;
  // Each visit to the copy whose sub-window holds its start (clamped to the
  // copies' span: the checker allows starts a tolerance outside a window,
  // and encode_model re-times the route anyway).
  Schedule m = s;
  for (ScheduledVisit& sv : m.routes[0].visits) {
    if (idx(sv.visit) >= copies_.size()) return std::nullopt;
    const std::vector<int>& cs = copies_[idx(sv.visit)];
    int pick = cs.back();
    for (int c : cs)
      if (sv.start <= p_->visits[static_cast<std::size_t>(c)].window_close + kTimeEps) {
        pick = c;
        break;
      }
    sv.visit = visit_id(static_cast<std::size_t>(pick));
  }
  return encode_model(m);
}

std::optional<std::vector<double>> GapModel::encode_model(const Schedule& s) const {
  if (infeasible_ || s.routes.size() != 1) return std::nullopt;
  const Robot& r = p_->robots[0];
  std::vector<int> seq;
  std::vector<double> given;  // the schedule's start of each kept visit
  for (const ScheduledVisit& sv : s.routes[0].visits) {
    if (idx(sv.visit) >= node_of_visit_.size()) return std::nullopt;
    const int nd = node_of_visit_[idx(sv.visit)];
    if (nd >= 0) seq.push_back(nd), given.push_back(sv.start);
  }
  // Earliest starts along the kept visits (dropping visits may only make
  // arrivals earlier when travel obeys the triangle inequality; check it).
  std::vector<double> x(static_cast<std::size_t>(mip_.lp.num_cols()), 0.0);
  for (const Node& nd : nodes_)
    if (nd.t_col >= 0) x[static_cast<std::size_t>(nd.t_col)] = nd.e;
  double t = r.t_begin;
  int prev = kStart;
  auto arc_of = [&](int a, int b) -> const Arc* {
    const auto& list = a >= 0 ? out_arcs_[static_cast<std::size_t>(a)] : start_arcs_;
    for (int id : list)
      if (arcs_[static_cast<std::size_t>(id)].to == b) return &arcs_[static_cast<std::size_t>(id)];
    return nullptr;
  };
  // Marks arc prev -> next used; time_flow carries prev's start on it.
  auto use = [&](int a, int b, double start_of_a) -> bool {
    const Arc* arc = arc_of(a, b);
    if (!arc) return false;
    x[static_cast<std::size_t>(arc->col)] = 1.0;
    if (arc->w_col >= 0) x[static_cast<std::size_t>(arc->w_col)] = start_of_a - nodes_[static_cast<std::size_t>(a)].e;
    return true;
  };
  std::vector<char> seen(nodes_.size(), 0);
  for (std::size_t q = 0; q < seq.size(); ++q) {
    const int nd = seq[q];
    const Node& n = nodes_[static_cast<std::size_t>(nd)];
    if (seen[static_cast<std::size_t>(nd)]) return std::nullopt;
    seen[static_cast<std::size_t>(nd)] = 1;
    double start = std::max(n.e, (prev == kStart ? r.t_begin : t) + separation(prev, nd));
    if (start > n.l + kTimeEps) return std::nullopt;
    // A visit with a time-dependent reward keeps the schedule's (later) start.
    if (!n.segments.empty() && given[q] > start && given[q] <= n.l) start = given[q];
    if (!use(prev, nd, t)) return std::nullopt;
    x[static_cast<std::size_t>(n.y_col)] = 1.0;
    if (!n.segments.empty()) {
      const Segment* on = &n.segments.back();
      for (const Segment& sg : n.segments)
        if (start <= sg.t1 + kTimeEps) {
          on = &sg;
          break;
        }
      x[static_cast<std::size_t>(on->z_col)] = 1.0;
      x[static_cast<std::size_t>(on->u_col)] = std::clamp(start, on->t0, on->t1);
    }
    if (n.t_col >= 0) x[static_cast<std::size_t>(n.t_col)] = std::min(start, n.l);
    t = std::min(start, n.l);
    prev = nd;
  }
  if (!use(prev, kEnd, t)) return std::nullopt;
  return x;
}

std::optional<Schedule> GapModel::decode(const std::vector<double>& x) const {
  if (infeasible_) return std::nullopt;
  const Robot& r = p_->robots[0];
  // The route: the arcs at 1 from the start.
  std::vector<char> seen(nodes_.size(), 0);
  std::vector<int> route;
  for (int at = kStart;;) {
    const auto& list = at >= 0 ? out_arcs_[static_cast<std::size_t>(at)] : start_arcs_;
    int next = kEnd;
    for (int id : list)
      if (x[static_cast<std::size_t>(arcs_[static_cast<std::size_t>(id)].col)] > 0.5) next = arcs_[static_cast<std::size_t>(id)].to;
    if (next == kEnd) break;
    if (seen[static_cast<std::size_t>(next)]) return std::nullopt;
    seen[static_cast<std::size_t>(next)] = 1;
    route.push_back(next);
    at = next;
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (!seen[i] && x[static_cast<std::size_t>(nodes_[i].y_col)] > 0.5) return std::nullopt;
  // The latest start of each visit that still lets the rest of the route
  // make its windows and the end (backward). A visit with a time-dependent
  // reward starts at the solution's time when that is later than its
  // earliest start, capped by this latest start: the LP satisfies its rows
  // only within its tolerance, and a start 1e-7 late must not make the
  // route miss the end.
  std::vector<Time> latest(route.size());
  Time next_latest = r.t_end;
  SiteId next_site = r.end;
  // On the caller's visits (a copy's window lies inside its visit's): the
  // earliest starts along the route.
  const Problem& cp = *caller_;
  for (std::size_t q = route.size(); q-- > 0;) {
    const Visit& v = cp.visit(original(nodes_[static_cast<std::size_t>(route[q])].visit));
    latest[q] = std::min(v.window_close, next_latest - cp.t(v.to, next_site) - v.duration);
    next_latest = latest[q];
    next_site = v.from;
  }
  Schedule s;
  s.routes.resize(1);
  Time free_at = r.t_begin;
  SiteId here = r.start;
  for (std::size_t q = 0; q < route.size(); ++q) {
    const Node& nd = nodes_[static_cast<std::size_t>(route[q])];
    const Visit& v = cp.visit(original(nd.visit));
    // The checker's own rule: start no earlier than the window and the arrival.
    Time start = std::max(v.window_open, free_at + cp.t(here, v.from));
    if (start > latest[q] + kTimeEps) return std::nullopt;
    if (!nd.segments.empty()) start = std::max(start, std::min(start_value(route[q], x), latest[q]));
    s.routes[0].visits.push_back({original(nd.visit), start});
    free_at = start + v.duration;
    here = v.to;
  }
  if (free_at + cp.t(here, r.end) > r.t_end + kTimeEps) return std::nullopt;
  return s;
}

double GapModel::reward_of(const std::vector<double>& x) const {
  // Evaluated on the decoded schedule, as the checker does.
  if (const auto sched = decode(x)) {
    double sum = 0.0;
    for (const ScheduledVisit& sv : sched->routes[0].visits) sum += caller_->visit(sv.visit).reward.at(sv.start);
    return sum;
  }
  double sum = 0.0;
  for (const Node& nd : nodes_)
    if (x[static_cast<std::size_t>(nd.y_col)] > 0.5) sum += nd.reward;
  return sum;
}

}  // namespace exsched::mip
