// Separators and the rounding heuristic of the gap orienteering model.
#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <numeric>
#include <set>

#include "exsched/mip/gap_model.hpp"
#include "models/label_setting.hpp"

namespace exsched::mip {

namespace {

constexpr double kFlowEps = 1e-9;
// A connectivity cut is added when violated by more than this (fractional
// points); at integral points any violation is at least 1.
constexpr double kMinViolation = 1e-4;
constexpr std::size_t kMaxCutsPerRound = 60;

// Earliest start of `to` (a visit, or kEnd: the arrival at the end) after
// `from` started at t, waiting for to's window; kInf when to's latest start
// (the gap's end) is missed.
double next_start(const GapModel& g, int from, double t, int to) {
  const double s = t + g.separation(from, to);
  if (to == GapModel::kEnd) return s <= g.problem().robots[0].t_end + 1e-9 ? s : kInf;
  const GapModel::Node& n = g.nodes()[static_cast<std::size_t>(to)];
  const double start = std::max(n.e, s);
  return start <= n.l + 1e-9 ? start : kInf;
}

// Graph indices for the max-flow: 0 = start, 1..k = visits, k+1 = end.
int gnode(int model_node, int k) {
  if (model_node == GapModel::kStart) return 0;
  if (model_node == GapModel::kEnd) return k + 1;
  return model_node + 1;
}

// Edmonds-Karp max-flow on a small dense residual matrix; returns the flow
// value and marks the nodes reachable from s in the final residual graph.
double max_flow(std::vector<double> cap, int n, int s, int t, std::vector<char>& reach) {
  double flow = 0.0;
  std::vector<int> parent(static_cast<std::size_t>(n));
  auto c = [&](int a, int b) -> double& { return cap[static_cast<std::size_t>(a) * static_cast<std::size_t>(n) + static_cast<std::size_t>(b)]; };
  for (;;) {
    std::fill(parent.begin(), parent.end(), -1);
    parent[static_cast<std::size_t>(s)] = s;
    std::deque<int> q{s};
    while (!q.empty() && parent[static_cast<std::size_t>(t)] < 0) {
      const int a = q.front();
      q.pop_front();
      for (int b = 0; b < n; ++b)
        if (parent[static_cast<std::size_t>(b)] < 0 && c(a, b) > kFlowEps) {
          parent[static_cast<std::size_t>(b)] = a;
          q.push_back(b);
        }
    }
    if (parent[static_cast<std::size_t>(t)] < 0) break;
    double push = kInf;
    for (int b = t; b != s; b = parent[static_cast<std::size_t>(b)]) push = std::min(push, c(parent[static_cast<std::size_t>(b)], b));
    for (int b = t; b != s; b = parent[static_cast<std::size_t>(b)]) {
      c(parent[static_cast<std::size_t>(b)], b) -= push;
      c(b, parent[static_cast<std::size_t>(b)]) += push;
    }
    flow += push;
  }
  reach.assign(static_cast<std::size_t>(n), 0);
  for (int a = 0; a < n; ++a) reach[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(a)] >= 0;
  return flow;
}

class SubtourSeparator final : public CutSeparator {
 public:
  explicit SubtourSeparator(const GapModel& g) : g_(g) {}
  std::string name() const override { return "subtour"; }

  void separate(const std::vector<double>& x, std::vector<Cut>& out) override {
    const int k = g_.num_visits_kept();
    const int n = k + 2;
    std::vector<double> cap(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);
    for (const GapModel::Arc& a : g_.arcs()) {
      const double v = x[static_cast<std::size_t>(a.col)];
      if (v > kFlowEps) cap[static_cast<std::size_t>(gnode(a.from, k)) * static_cast<std::size_t>(n) + static_cast<std::size_t>(gnode(a.to, k))] += v;
    }
    std::vector<int> order(static_cast<std::size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    const auto& nodes = g_.nodes();
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)].y_col)] >
             x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(b)].y_col)];
    });
    std::vector<char> covered(static_cast<std::size_t>(k), 0), reach;
    std::set<std::vector<int>> seen;
    std::size_t made = 0;
    for (int v : order) {
      const double yv = x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(v)].y_col)];
      if (yv <= kMinViolation || covered[static_cast<std::size_t>(v)] || made >= kMaxCutsPerRound) continue;
      const double f = max_flow(cap, n, 0, gnode(v, k), reach);
      if (f >= yv - kMinViolation) continue;
      // S = the sink side: every node the start cannot reach in the residual graph.
      std::vector<int> s_nodes;
      for (int i = 0; i < k; ++i)
        if (!reach[static_cast<std::size_t>(i + 1)]) s_nodes.push_back(i);
      const bool end_in_s = !reach[static_cast<std::size_t>(k + 1)];
      std::vector<int> key = s_nodes;
      key.push_back(v);
      if (!seen.insert(key).second) continue;
      std::vector<char> in_s(static_cast<std::size_t>(n), 0);
      for (int i : s_nodes) in_s[static_cast<std::size_t>(i + 1)] = 1;
      if (end_in_s) in_s[static_cast<std::size_t>(k + 1)] = 1;
      Cut c;
      for (const GapModel::Arc& a : g_.arcs())
        if (!in_s[static_cast<std::size_t>(gnode(a.from, k))] && in_s[static_cast<std::size_t>(gnode(a.to, k))])
          c.entries.push_back({a.col, 1.0});
      c.entries.push_back({nodes[static_cast<std::size_t>(v)].y_col, -1.0});
      c.lb = 0.0;  // x(delta-(S)) - y_v >= 0
      out.push_back(std::move(c));
      ++made;
      for (int i : s_nodes)
        if (x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(i)].y_col)] <= yv + 1e-9) covered[static_cast<std::size_t>(i)] = 1;
    }
  }

 private:
  const GapModel& g_;
};

// Earliest start of every visit reachable after starting visit `from` at its
// earliest time, through any chain of visits within their windows (a
// label-setting search; waiting keeps arrival times FIFO).
std::vector<double> earliest_after(const GapModel& g, int from) {
  const auto& nodes = g.nodes();
  const int k = static_cast<int>(nodes.size());
  std::vector<double> best(static_cast<std::size_t>(k), kInf);
  best[static_cast<std::size_t>(from)] = nodes[static_cast<std::size_t>(from)].e;
  detail::label_setting(best, std::less<double>(), [&](std::size_t u) {
    for (int v = 0; v < k; ++v) {
      const auto vu = static_cast<std::size_t>(v);
      const double t = std::max(nodes[vu].e, best[u] + g.separation(static_cast<int>(u), v));
      if (t <= nodes[vu].l + 1e-9 && t < best[vu]) best[vu] = t;
    }
  });
  return best;
}

class CliqueSeparator final : public CutSeparator {
 public:
  explicit CliqueSeparator(const GapModel& g) : g_(g) {
    const auto& nodes = g.nodes();
    const int k = static_cast<int>(nodes.size());
    conflict_.assign(static_cast<std::size_t>(k), std::vector<char>(static_cast<std::size_t>(k), 0));
    // j follows i on some route when earliest_after(i) reaches it; the
    // direct step i -> j (the first label that search sets) settles most
    // pairs, and all of them when the separations obey the triangle
    // inequality (no path through other visits arrives earlier), so the full
    // search runs only for the visits that need it.
    std::vector<std::vector<double>> reach(static_cast<std::size_t>(k));
    auto follows = [&](int i, int j) {
      const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(j);
      if (std::max(nodes[ju].e, nodes[iu].e + g.separation(i, j)) <= nodes[ju].l + 1e-9) return true;
      if (g.triangle_inequality()) return false;
      if (reach[iu].empty()) reach[iu] = earliest_after(g, i);
      return reach[iu][ju] < kInf;
    };
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) {
        const int gi = g.problem().visit(nodes[static_cast<std::size_t>(i)].visit).mutex;
        const int gj = g.problem().visit(nodes[static_cast<std::size_t>(j)].visit).mutex;
        const bool same_group = gi >= 0 && gi == gj;
        if (same_group || !(follows(i, j) || follows(j, i)))
          conflict_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = conflict_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = 1;
      }
  }
  std::string name() const override { return "clique"; }

  void separate(const std::vector<double>& x, std::vector<Cut>& out) override {
    const auto& nodes = g_.nodes();
    const int k = static_cast<int>(nodes.size());
    auto y = [&](int i) { return x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(i)].y_col)]; };
    std::vector<int> order(static_cast<std::size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return y(a) > y(b); });
    std::set<std::vector<int>> seen;
    for (int seed : order) {
      if (y(seed) <= 1e-6) break;
      std::vector<int> clique{seed};
      double sum = y(seed);
      // Greedy by LP value, then extended to a maximal clique (stronger, same violation).
      for (int v : order) {
        if (v == seed) continue;
        bool all = true;
        for (int c : clique) all = all && conflict_[static_cast<std::size_t>(v)][static_cast<std::size_t>(c)];
        if (all) {
          clique.push_back(v);
          sum += y(v);
        }
      }
      if (sum <= 1.0 + 1e-6 || clique.size() < 2) continue;
      std::sort(clique.begin(), clique.end());
      if (!seen.insert(clique).second) continue;
      Cut c;
      for (int v : clique) c.entries.push_back({nodes[static_cast<std::size_t>(v)].y_col, 1.0});
      c.ub = 1.0;
      out.push_back(std::move(c));
    }
  }

 private:
  const GapModel& g_;
  std::vector<std::vector<char>> conflict_;
};

// Infeasible two-arc paths: i -> j -> k with both arcs in the model, but
// k (or the end) cannot be started in time after j when i comes first:
//   max(e_j, e_i + s_ij) + s_jk > l_k.
// Then at most one of the arcs is used, and since the arcs into j (out of j)
// carry y_j together, for the out-arc (j, k) and the set I of such i
//   x_jk + sum_{i in I} x_ij <= y_j,
// and for the in-arc (i, j) and the set K of such k
//   x_ij + sum_{k in K} x_jk <= y_j.
// Valid for every formulation (only windows and separations are used); the
// time-flow and big-M rows imply them at integral points but not in the
// relaxation, where a visit's start can mix the times of several arcs.
//
// Longer paths (max_arcs >= 3): a path P = v_1 -> ... -> v_m of model arcs
// that misses a window at earliest starts, while both of its sub-paths of
// m - 2 arcs do not (a minimal infeasible path), gives
//   x(P) <= sum_{t=2}^{m-1} y_{v_t}.
// Valid: the arcs of P a route uses form sub-paths; one with a arcs that
// does not hold both ends of P has at least a inner visits of P, all
// visited; the whole of P cannot be used. Separated by a depth-first
// search along the arcs with LP value, from each arc with x_a above the
// violation threshold, that stops when the accumulated slack
// sum (y_{v_t} - x_{v_t v_{t+1}}) leaves no violation. A non-minimal path's
// cut is implied by a shorter one, so the search extends feasible paths only.
class PathSeparator final : public CutSeparator {
 public:
  PathSeparator(const GapModel& g, int max_arcs) : g_(g), max_arcs_(max_arcs) {
    const auto& nodes = g.nodes();
    const auto& arcs = g.arcs();
    const int k = static_cast<int>(nodes.size());
    const double t_end = g.problem().robots[0].t_end;
    conflict_out_.assign(arcs.size(), {});
    conflict_in_.assign(arcs.size(), {});
    std::vector<double> tj(arcs.size());
    std::vector<int> in;  // j's in-arcs from visits
    for (int j = 0; j < k; ++j) {
      const GapModel::Node& nj = nodes[static_cast<std::size_t>(j)];
      // The arcs from the start are left out: the start is no visit to
      // conflict with (e_j already allows for it).
      in.clear();
      for (int ai : g.in_arcs(j))
        if (arcs[static_cast<std::size_t>(ai)].from >= 0) in.push_back(ai);
      // The latest of j's earliest starts over its predecessors: an out-arc
      // that even this start leaves in time conflicts with none of them
      // (without binding windows, every arc: no pair is looked at).
      double latest_start = nj.e;
      for (int ai : in) {
        const int i = arcs[static_cast<std::size_t>(ai)].from;
        tj[static_cast<std::size_t>(ai)] = std::max(nj.e, nodes[static_cast<std::size_t>(i)].e + g.separation(i, j));
        latest_start = std::max(latest_start, tj[static_cast<std::size_t>(ai)]);
      }
      for (int ak : g.out_arcs(j)) {
        const int to = arcs[static_cast<std::size_t>(ak)].to;
        const double latest = to == GapModel::kEnd ? t_end : nodes[static_cast<std::size_t>(to)].l;
        const double s_jk = g.separation(j, to);
        if (latest_start + s_jk <= latest + 1e-9) continue;
        for (int ai : in) {
          if (to == arcs[static_cast<std::size_t>(ai)].from) continue;  // a 2-cycle: the subtour cuts handle it
          if (tj[static_cast<std::size_t>(ai)] + s_jk > latest + 1e-9) {
            conflict_out_[static_cast<std::size_t>(ak)].push_back(ai);
            conflict_in_[static_cast<std::size_t>(ai)].push_back(ak);
          }
        }
      }
    }
    for (const auto& c : conflict_out_) any_ = any_ || !c.empty();
  }
  std::string name() const override { return "path"; }

  void separate(const std::vector<double>& x, std::vector<Cut>& out) override {
    if (!any_) return;
    const auto& nodes = g_.nodes();
    const auto& arcs = g_.arcs();
    auto val = [&](int a) { return x[static_cast<std::size_t>(arcs[static_cast<std::size_t>(a)].col)]; };
    std::vector<std::pair<double, Cut>> found;
    auto consider = [&](int a, const std::vector<int>& others, int j) {
      const double xa = val(a);
      if (xa <= 1e-6 || others.empty()) return;
      double lhs = xa;
      for (int b : others) lhs += val(b);
      const int ycol = nodes[static_cast<std::size_t>(j)].y_col;
      const double viol = lhs - x[static_cast<std::size_t>(ycol)];
      if (viol <= kMinViolation) return;
      Cut c;
      c.entries.push_back({arcs[static_cast<std::size_t>(a)].col, 1.0});
      for (int b : others) c.entries.push_back({arcs[static_cast<std::size_t>(b)].col, 1.0});
      c.entries.push_back({ycol, -1.0});
      c.ub = 0.0;
      found.push_back({viol, std::move(c)});
    };
    for (int a = 0; a < static_cast<int>(arcs.size()); ++a) {
      const GapModel::Arc& arc = arcs[static_cast<std::size_t>(a)];
      if (arc.from >= 0) consider(a, conflict_out_[static_cast<std::size_t>(a)], arc.from);
      if (arc.to >= 0 && arc.from >= 0) consider(a, conflict_in_[static_cast<std::size_t>(a)], arc.to);
    }
    std::sort(found.begin(), found.end(), [](const auto& p, const auto& q) { return p.first > q.first; });
    if (found.size() > kMaxCutsPerRound) found.resize(kMaxCutsPerRound);
    for (auto& f : found) out.push_back(std::move(f.second));
    if (max_arcs_ >= 3) separate_long(x, out);
  }

 private:
  double first_start(int v) const {
    return v == GapModel::kStart ? g_.problem().robots[0].t_begin : g_.nodes()[static_cast<std::size_t>(v)].e;
  }
  // True when the path path_[from..] is feasible at earliest starts.
  bool feasible_from(std::size_t from) const {
    double t = first_start(path_[from]);
    for (std::size_t q = from + 1; q < path_.size() && t < kInf; ++q) t = next_start(g_, path_[q - 1], t, path_[q]);
    return t < kInf;
  }

  void separate_long(const std::vector<double>& x, std::vector<Cut>& out) {
    const auto& nodes = g_.nodes();
    const auto& arcs = g_.arcs();
    const int k = static_cast<int>(nodes.size());
    auto xv = [&](int a) { return x[static_cast<std::size_t>(arcs[static_cast<std::size_t>(a)].col)]; };
    auto yv = [&](int v) { return x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(v)].y_col)]; };
    long_found_.clear();
    on_path_.assign(static_cast<std::size_t>(k), 0);
    // Depth-first from node v at start time t; `room` = violation still possible.
    std::function<void(int, double, double)> dfs = [&](int v, double t, double room) {
      if (v == GapModel::kEnd || v < 0 || static_cast<int>(path_arcs_.size()) >= max_arcs_) return;
      for (int a : g_.out_arcs(v)) {
        const double xa = xv(a);
        if (xa <= 1e-6) continue;
        const int w = arcs[static_cast<std::size_t>(a)].to;
        if (w >= 0 && on_path_[static_cast<std::size_t>(w)]) continue;
        // v is inner once the path goes on: its slack y_v - x_a is spent.
        const double r = room - (yv(v) - xa);
        if (r <= kMinViolation) continue;
        const double tw = next_start(g_, v, t, w);
        path_.push_back(w);
        path_arcs_.push_back(a);
        if (tw == kInf) {
          // Infeasible; minimal when the path without its first node is feasible
          // (the prefix is, by construction), and not one of the 2-arc cuts.
          if (path_arcs_.size() >= 3 && feasible_from(1)) {
            Cut c;
            for (int b : path_arcs_) c.entries.push_back({arcs[static_cast<std::size_t>(b)].col, 1.0});
            for (std::size_t q = 1; q + 1 < path_.size(); ++q)
              c.entries.push_back({nodes[static_cast<std::size_t>(path_[q])].y_col, -1.0});
            c.ub = 0.0;
            long_found_.push_back({r, std::move(c)});
          }
        } else if (w >= 0) {
          on_path_[static_cast<std::size_t>(w)] = 1;
          dfs(w, tw, r);
          on_path_[static_cast<std::size_t>(w)] = 0;
        }
        path_.pop_back();
        path_arcs_.pop_back();
      }
    };
    for (int a = 0; a < static_cast<int>(arcs.size()); ++a) {
      const GapModel::Arc& arc = arcs[static_cast<std::size_t>(a)];
      const double xa = xv(a);
      if (xa <= kMinViolation || arc.to < 0) continue;
      const double t1 = next_start(g_, arc.from, first_start(arc.from), arc.to);
      if (t1 == kInf) continue;  // the arc alone is infeasible: arc elimination's work
      path_.assign({arc.from, arc.to});
      path_arcs_.assign({a});
      if (arc.from >= 0) on_path_[static_cast<std::size_t>(arc.from)] = 1;
      on_path_[static_cast<std::size_t>(arc.to)] = 1;
      dfs(arc.to, t1, xa);
      if (arc.from >= 0) on_path_[static_cast<std::size_t>(arc.from)] = 0;
      on_path_[static_cast<std::size_t>(arc.to)] = 0;
    }
    std::sort(long_found_.begin(), long_found_.end(), [](const auto& p, const auto& q) { return p.first > q.first; });
    if (long_found_.size() > kMaxCutsPerRound) long_found_.resize(kMaxCutsPerRound);
    for (auto& f : long_found_) out.push_back(std::move(f.second));
  }

  const GapModel& g_;
  const int max_arcs_;
  std::vector<int> path_, path_arcs_;  // separate_long: the nodes and arcs of the current path
  std::vector<char> on_path_;
  std::vector<std::pair<double, Cut>> long_found_;
  // Per arc: the arcs into its tail (conflict_out_) or out of its head
  // (conflict_in_) that make an infeasible two-arc path with it.
  std::vector<std::vector<int>> conflict_out_, conflict_in_;
  bool any_ = false;
};

class RoundingHeuristic final : public PrimalHeuristic {
 public:
  explicit RoundingHeuristic(const GapModel& g) : g_(g) {}

  std::optional<std::vector<double>> run(const std::vector<double>& lp_x) override {
    const auto& nodes = g_.nodes();
    const Problem& p = g_.problem();
    const int k = static_cast<int>(nodes.size());
    std::vector<int> route;
    std::vector<char> used(static_cast<std::size_t>(k), 0);
    std::set<int> groups;
    auto usable = [&](int v) {
      const int gm = p.visit(nodes[static_cast<std::size_t>(v)].visit).mutex;
      return !used[static_cast<std::size_t>(v)] && (gm < 0 || !groups.count(gm));
    };
    auto take = [&](int v) {
      used[static_cast<std::size_t>(v)] = 1;
      const int gm = p.visit(nodes[static_cast<std::size_t>(v)].visit).mutex;
      if (gm >= 0) groups.insert(gm);
    };
    // 1. Follow the heaviest LP arcs while the route stays feasible.
    int at = GapModel::kStart;
    for (;;) {
      std::vector<std::pair<double, int>> next;
      for (const GapModel::Arc& a : g_.arcs())
        if (a.from == at && a.to >= 0 && lp_x[static_cast<std::size_t>(a.col)] > 1e-3 && usable(a.to))
          next.push_back({lp_x[static_cast<std::size_t>(a.col)], a.to});
      std::sort(next.rbegin(), next.rend());
      bool moved = false;
      for (auto [w, v] : next) {
        route.push_back(v);
        if (feasible(route)) {
          take(v);
          at = v;
          moved = true;
          break;
        }
        route.pop_back();
      }
      if (!moved) break;
    }
    // 2. Cheapest feasible insertion of the others, by LP value then reward.
    std::vector<int> rest;
    for (int v = 0; v < k; ++v)
      if (!used[static_cast<std::size_t>(v)]) rest.push_back(v);
    std::sort(rest.begin(), rest.end(), [&](int a, int b) {
      const double ya = lp_x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)].y_col)];
      const double yb = lp_x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(b)].y_col)];
      if (ya != yb) return ya > yb;
      return nodes[static_cast<std::size_t>(a)].reward > nodes[static_cast<std::size_t>(b)].reward;
    });
    for (int v : rest) {
      if (!usable(v)) continue;
      double best_end = kInf;
      std::size_t best_pos = 0;
      for (std::size_t pos = 0; pos <= route.size(); ++pos) {
        route.insert(route.begin() + static_cast<std::ptrdiff_t>(pos), v);
        const double end = finish(route);
        if (end < best_end) best_end = end, best_pos = pos;
        route.erase(route.begin() + static_cast<std::ptrdiff_t>(pos));
      }
      if (best_end < kInf) {
        route.insert(route.begin() + static_cast<std::ptrdiff_t>(best_pos), v);
        take(v);
      }
    }
    Schedule s;
    s.routes.resize(1);
    for (int v : route) s.routes[0].visits.push_back({nodes[static_cast<std::size_t>(v)].visit, 0.0});
    return g_.encode_model(s);
  }

 private:
  // Arrival at the end site of a node sequence, or kInf when a window is missed.
  double finish(const std::vector<int>& route) const {
    double t = g_.problem().robots[0].t_begin;
    int prev = GapModel::kStart;
    for (int v : route) {
      t = next_start(g_, prev, t, v);
      if (t == kInf) return kInf;
      prev = v;
    }
    return next_start(g_, prev, t, GapModel::kEnd);
  }
  bool feasible(const std::vector<int>& route) const { return finish(route) < kInf; }

  const GapModel& g_;
};

}  // namespace

std::unique_ptr<CutSeparator> GapModel::make_subtour_separator() const {
  return std::make_unique<SubtourSeparator>(*this);
}
std::unique_ptr<CutSeparator> GapModel::make_clique_separator() const {
  return std::make_unique<CliqueSeparator>(*this);
}
std::unique_ptr<CutSeparator> GapModel::make_path_separator(int max_arcs) const {
  return std::make_unique<PathSeparator>(*this, max_arcs);
}
std::unique_ptr<PrimalHeuristic> GapModel::make_rounding_heuristic() const {
  return std::make_unique<RoundingHeuristic>(*this);
}

}  // namespace exsched::mip
