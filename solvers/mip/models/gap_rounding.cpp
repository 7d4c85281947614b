// The rounding heuristic of the gap orienteering model.
#include <algorithm>
#include <cstddef>
#include <set>
#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "models/gap_cuts.hpp"

namespace exsched::mip {

namespace {

using detail::next_start;

class RoundingHeuristic final : public PrimalHeuristic {
 public:
  explicit RoundingHeuristic(const GapModel& g) : g_(g) {}

  std::optional<std::vector<double>> run(const std::vector<double>& lp_x) override {
    const auto& nodes = g_.nodes();
    const Problem& p = g_.problem();
    const int k = static_cast<int>(nodes.size());
    std::vector<std::vector<int>> routes(static_cast<std::size_t>(g_.num_robots()));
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
    // 1. Each robot in turn follows the heaviest LP arcs (to visits no
    //    earlier route took) while its route stays feasible.
    for (std::vector<int>& route : routes) {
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
    }
    // 2. Cheapest feasible insertion of the others (the least delay of its
    //    route's arrival at the end, over every route), by LP value then reward.
    std::vector<int> rest;
    for (int v = 0; v < k; ++v)
      if (!used[static_cast<std::size_t>(v)]) rest.push_back(v);
    std::sort(rest.begin(), rest.end(), [&](int a, int b) {
      const double ya = lp_x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(a)].y_col)];
      const double yb = lp_x[static_cast<std::size_t>(nodes[static_cast<std::size_t>(b)].y_col)];
      if (ya != yb) return ya > yb;
      return nodes[static_cast<std::size_t>(a)].reward > nodes[static_cast<std::size_t>(b)].reward;
    });
    std::vector<double> ends(routes.size());
    for (std::size_t r = 0; r < routes.size(); ++r) ends[r] = finish(routes[r]);
    for (int v : rest) {
      if (!usable(v)) continue;
      double best_delay = kInf, best_end = kInf;
      std::size_t best_route = 0, best_pos = 0;
      for (std::size_t r = 0; r < routes.size(); ++r) {
        std::vector<int>& route = routes[r];
        for (std::size_t pos = 0; pos <= route.size(); ++pos) {
          route.insert(route.begin() + static_cast<std::ptrdiff_t>(pos), v);
          const double end = finish(route);
          if (end < kInf && end - ends[r] < best_delay) best_delay = end - ends[r], best_end = end, best_route = r, best_pos = pos;
          route.erase(route.begin() + static_cast<std::ptrdiff_t>(pos));
        }
      }
      if (best_delay < kInf) {
        routes[best_route].insert(routes[best_route].begin() + static_cast<std::ptrdiff_t>(best_pos), v);
        ends[best_route] = best_end;
        take(v);
      }
    }
    Schedule s;
    s.routes.resize(routes.size());
    for (std::size_t r = 0; r < routes.size(); ++r)
      for (int v : routes[r]) s.routes[r].visits.push_back({nodes[static_cast<std::size_t>(v)].visit, 0.0});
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

std::unique_ptr<PrimalHeuristic> GapModel::make_rounding_heuristic() const {
  return std::make_unique<RoundingHeuristic>(*this);
}

}  // namespace exsched::mip
