// Clique cuts of the gap orienteering model on the conflict graph of its
// visits.
#include <algorithm>
#include <functional>
#include <numeric>
#include <set>
#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "models/label_setting.hpp"

namespace exsched::mip {

namespace {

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
  CliqueSeparator(const GapModel& g, const BuildStop& stop) : g_(g), robots_(g.num_robots()) {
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
    for (int i = 0; i < k; ++i) {
      if (stop && stop()) throw BuildInterrupted();
      for (int j = i + 1; j < k; ++j) {
        const int gi = g.problem().visit(nodes[static_cast<std::size_t>(i)].visit).mutex;
        const int gj = g.problem().visit(nodes[static_cast<std::size_t>(j)].visit).mutex;
        const bool same_group = gi >= 0 && gi == gj;
        // 1: no route holds both (a robot each may); 2: no team holds both.
        const char c = same_group ? 2 : !(follows(i, j) || follows(j, i)) ? 1 : 0;
        conflict_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = conflict_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = c;
      }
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
      bool mutex_only = true;  // every pair shares a mutex group: at most one visit at all
      // Greedy by LP value, then extended to a maximal clique (stronger, same violation).
      for (int v : order) {
        if (v == seed) continue;
        bool all = true, mutex = true;
        for (int c : clique) {
          const char kind = conflict_[static_cast<std::size_t>(v)][static_cast<std::size_t>(c)];
          all = all && kind != 0;
          mutex = mutex && kind == 2;
        }
        if (all) {
          clique.push_back(v);
          sum += y(v);
          mutex_only = mutex_only && mutex;
        }
      }
      // Each route holds at most one visit of the clique: m for a team.
      const double rhs = mutex_only ? 1.0 : static_cast<double>(robots_);
      if (sum <= rhs + 1e-6 || clique.size() < 2) continue;
      std::sort(clique.begin(), clique.end());
      if (!seen.insert(clique).second) continue;
      Cut c;
      for (int v : clique) c.entries.push_back({nodes[static_cast<std::size_t>(v)].y_col, 1.0});
      c.ub = rhs;
      out.push_back(std::move(c));
    }
  }

 private:
  const GapModel& g_;
  int robots_;
  std::vector<std::vector<char>> conflict_;  // 0: compatible, 1: not on one route, 2: one mutex group
};

}  // namespace

std::unique_ptr<CutSeparator> GapModel::make_clique_separator(const BuildStop& stop) const {
  return std::make_unique<CliqueSeparator>(*this, stop);
}

}  // namespace exsched::mip
