// Infeasible path cuts of the gap orienteering model (two-arc paths, and
// minimal infeasible paths of more arcs).
#include <algorithm>
#include <functional>
#include <vector>

#include "exsched/mip/gap_model.hpp"
#include "models/gap_cuts.hpp"

namespace exsched::mip {

namespace {

using detail::kMaxCutsPerRound;
using detail::kMinViolation;
using detail::next_start;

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
  PathSeparator(const GapModel& g, int max_arcs, const BuildStop& stop) : g_(g), max_arcs_(max_arcs) {
    const auto& nodes = g.nodes();
    const auto& arcs = g.arcs();
    const int k = static_cast<int>(nodes.size());
    const double t_end = g.problem().robots[0].t_end;
    conflict_out_.assign(arcs.size(), {});
    conflict_in_.assign(arcs.size(), {});
    std::vector<double> tj(arcs.size());
    std::vector<int> in;  // j's in-arcs from visits
    for (int j = 0; j < k; ++j) {
      if (stop && stop()) throw BuildInterrupted();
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

}  // namespace

std::unique_ptr<CutSeparator> GapModel::make_path_separator(int max_arcs, const BuildStop& stop) const {
  return std::make_unique<PathSeparator>(*this, max_arcs, stop);
}

}  // namespace exsched::mip
