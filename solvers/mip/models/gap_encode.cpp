// Between schedules and the gap model's column vectors: encode (through the
// window-split copies when there are), decode, and the reward of a solution.
#include "exsched/mip/gap_model.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "models/gap_model_detail.hpp"

namespace exsched::mip {

using detail::kTimeEps;

std::optional<std::vector<double>> GapModel::encode(const Schedule& s) const {
  if (!split_) return encode_model(s);
  if (s.routes.size() != static_cast<std::size_t>(robots_)) return std::nullopt;
  // Each visit to the copy whose sub-window holds its start (clamped to the
  // copies' span: the checker allows starts a tolerance outside a window,
  // and encode_model re-times the route anyway).
  Schedule m = s;
  for (Route& route : m.routes)
  for (ScheduledVisit& sv : route.visits) {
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
  if (infeasible_ || s.routes.size() != static_cast<std::size_t>(robots_)) return std::nullopt;
  const Robot& r = p_->robots[0];
  std::vector<double> x(static_cast<std::size_t>(mip_.lp.num_cols()), 0.0);
  for (const Node& nd : nodes_)
    if (nd.t_col >= 0) x[static_cast<std::size_t>(nd.t_col)] = nd.e;
  auto arc_of = [&](int a, int b) -> const Arc* {
    const auto& list = a >= 0 ? out_arcs_[static_cast<std::size_t>(a)] : start_arcs_;
    for (int id : list)
      if (arcs_[static_cast<std::size_t>(id)].to == b) return &arcs_[static_cast<std::size_t>(id)];
    return nullptr;
  };
  // Marks arc prev -> next used (the direct arc once per robot that stays
  // home); time_flow carries prev's start on it.
  auto use = [&](int a, int b, double start_of_a) -> bool {
    const Arc* arc = arc_of(a, b);
    if (!arc) return false;
    x[static_cast<std::size_t>(arc->col)] += 1.0;
    if (arc->w_col >= 0) x[static_cast<std::size_t>(arc->w_col)] = start_of_a - nodes_[static_cast<std::size_t>(a)].e;
    return true;
  };
  std::vector<char> seen(nodes_.size(), 0);  // across the routes: a visit is made once
  for (const Route& route : s.routes) {
    std::vector<int> seq;
    std::vector<double> given;  // the schedule's start of each kept visit
    for (const ScheduledVisit& sv : route.visits) {
      if (idx(sv.visit) >= node_of_visit_.size()) return std::nullopt;
      const int nd = node_of_visit_[idx(sv.visit)];
      if (nd >= 0) seq.push_back(nd), given.push_back(sv.start);
    }
    // Earliest starts along the kept visits (dropping visits may only make
    // arrivals earlier when travel obeys the triangle inequality; check it).
    double t = r.t_begin;
    int prev = kStart;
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
  }
  return x;
}

std::optional<Schedule> GapModel::decode(const std::vector<double>& x) const {
  if (infeasible_) return std::nullopt;
  const Robot& r = p_->robots[0];
  // The routes: the arcs at 1 from the start, one path per arc leaving it
  // for a visit (in arc order); the robots left over stay home.
  std::vector<char> seen(nodes_.size(), 0);
  std::vector<std::vector<int>> paths;
  for (int first : start_arcs_) {
    const Arc& a0 = arcs_[static_cast<std::size_t>(first)];
    if (a0.to == kEnd || x[static_cast<std::size_t>(a0.col)] <= 0.5) continue;
    if (static_cast<int>(paths.size()) == robots_) return std::nullopt;
    std::vector<int>& route = paths.emplace_back();
    for (int next = a0.to; next != kEnd;) {
      if (seen[static_cast<std::size_t>(next)]) return std::nullopt;
      seen[static_cast<std::size_t>(next)] = 1;
      route.push_back(next);
      const int at = next;
      next = kEnd;
      for (int id : out_arcs_[static_cast<std::size_t>(at)])
        if (x[static_cast<std::size_t>(arcs_[static_cast<std::size_t>(id)].col)] > 0.5) next = arcs_[static_cast<std::size_t>(id)].to;
    }
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (!seen[i] && x[static_cast<std::size_t>(nodes_[i].y_col)] > 0.5) return std::nullopt;
  Schedule s;
  s.routes.resize(static_cast<std::size_t>(robots_));
  // On the caller's visits (a copy's window lies inside its visit's): the
  // earliest starts along the route.
  const Problem& cp = *caller_;
  for (std::size_t ri = 0; ri < paths.size(); ++ri) {
    const std::vector<int>& route = paths[ri];
    // The latest start of each visit that still lets the rest of the route
    // make its windows and the end (backward). A visit with a time-dependent
    // reward starts at the solution's time when that is later than its
    // earliest start, capped by this latest start: the LP satisfies its rows
    // only within its tolerance, and a start 1e-7 late must not make the
    // route miss the end.
    std::vector<Time> latest(route.size());
    Time next_latest = r.t_end;
    SiteId next_site = r.end;
    for (std::size_t q = route.size(); q-- > 0;) {
      const Visit& v = cp.visit(original(nodes_[static_cast<std::size_t>(route[q])].visit));
      latest[q] = std::min(v.window_close, next_latest - cp.t(v.to, next_site) - v.duration);
      next_latest = latest[q];
      next_site = v.from;
    }
    Time free_at = r.t_begin;
    SiteId here = r.start;
    for (std::size_t q = 0; q < route.size(); ++q) {
      const Node& nd = nodes_[static_cast<std::size_t>(route[q])];
      const Visit& v = cp.visit(original(nd.visit));
      // The checker's own rule: start no earlier than the window and the arrival.
      Time start = std::max(v.window_open, free_at + cp.t(here, v.from));
      if (start > latest[q] + kTimeEps) return std::nullopt;
      if (!nd.segments.empty()) start = std::max(start, std::min(start_value(route[q], x), latest[q]));
      s.routes[ri].visits.push_back({original(nd.visit), start});
      free_at = start + v.duration;
      here = v.to;
    }
    if (free_at + cp.t(here, r.end) > r.t_end + kTimeEps) return std::nullopt;
  }
  return s;
}

double GapModel::reward_of(const std::vector<double>& x) const {
  // Evaluated on the decoded schedule, as the checker does.
  if (const auto sched = decode(x)) {
    double sum = 0.0;
    for (const Route& route : sched->routes)
      for (const ScheduledVisit& sv : route.visits) sum += caller_->visit(sv.visit).reward.at(sv.start);
    return sum;
  }
  double sum = 0.0;
  for (const Node& nd : nodes_)
    if (x[static_cast<std::size_t>(nd.y_col)] > 0.5) sum += nd.reward;
  return sum;
}

}  // namespace exsched::mip
