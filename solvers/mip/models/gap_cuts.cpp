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
    return g_.encode(s);
  }

 private:
  // Arrival at the end site of a node sequence, or kInf when a window is missed.
  double finish(const std::vector<int>& route) const {
    const auto& nodes = g_.nodes();
    double t = g_.problem().robots[0].t_begin;
    int prev = GapModel::kStart;
    for (int v : route) {
      t = std::max(nodes[static_cast<std::size_t>(v)].e, t + g_.separation(prev, v));
      if (t > nodes[static_cast<std::size_t>(v)].l + 1e-9) return kInf;
      prev = v;
    }
    t += g_.separation(prev, GapModel::kEnd);
    return t <= g_.problem().robots[0].t_end + 1e-9 ? t : kInf;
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
std::unique_ptr<PrimalHeuristic> GapModel::make_rounding_heuristic() const {
  return std::make_unique<RoundingHeuristic>(*this);
}

}  // namespace exsched::mip
