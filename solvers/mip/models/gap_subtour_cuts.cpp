// Generalised subtour elimination cuts of the gap orienteering model,
// separated by max-flow from the start.
#include <algorithm>
#include <deque>
#include <numeric>
#include <set>
#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "models/gap_cuts.hpp"

namespace exsched::mip {

namespace {

using detail::kMaxCutsPerRound;
using detail::kMinViolation;

constexpr double kFlowEps = 1e-9;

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

}  // namespace

std::unique_ptr<CutSeparator> GapModel::make_subtour_separator() const {
  return std::make_unique<SubtourSeparator>(*this);
}

}  // namespace exsched::mip
