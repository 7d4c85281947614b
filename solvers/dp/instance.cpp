// The instance of the labeling: effective windows over every path of visits
// (not the direct travel alone: travel need not obey the triangle inequality
// and shortcut traversals exist), the visits that fit, resources and the
// cycles of zero-time steps.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

#include "labeling.hpp"

namespace exsched::dp {

namespace {

// e[i]: earliest start of visit i over every path from the start (waiting
// allowed); l[i]: latest start from which some path still reaches the end
// in time. Both by label setting (Dijkstra-like, O(m^2)): the steps
// sep(i, j) >= 0, and a later arrival never helps (waiting is allowed).
// Every 32 steps of an O(n) loop body: has the clock run out?
void watch(const Deadline* clock, std::size_t k) {
  if (clock && (k & 31) == 0 && clock->expired()) throw PrepareInterrupted{};
}

void windows(const Problem& p, std::vector<double>& e, std::vector<double>& l, const Deadline* clock) {
  const Robot& r = p.robots[0];
  const std::size_t m = p.visits.size();
  auto sep = [&](std::size_t a, std::size_t b) { return p.visits[a].duration + p.t(p.visits[a].to, p.visits[b].from); };
  e.assign(m, 0.0);
  l.assign(m, 0.0);
  for (std::size_t a = 0; a < m; ++a) {
    const Visit& v = p.visits[a];
    e[a] = std::max(v.window_open, r.t_begin + p.t(r.start, v.from));
    l[a] = std::min(v.window_close, r.t_end - v.duration - p.t(v.to, r.end));
  }
  std::vector<char> done(m, 0);
  for (std::size_t k = 0; k < m; ++k) {
    watch(clock, k);
    std::size_t u = m;
    for (std::size_t a = 0; a < m; ++a)
      if (!done[a] && (u == m || e[a] < e[u])) u = a;
    done[u] = 1;
    if (e[u] > p.visits[u].window_close + kEps) continue;  // cannot start in its window: no way through
    for (std::size_t b = 0; b < m; ++b)
      if (!done[b]) e[b] = std::min(e[b], std::max(p.visits[b].window_open, e[u] + sep(u, b)));
  }
  std::fill(done.begin(), done.end(), 0);
  for (std::size_t k = 0; k < m; ++k) {
    watch(clock, k);
    std::size_t u = m;
    for (std::size_t a = 0; a < m; ++a)
      if (!done[a] && (u == m || l[a] > l[u])) u = a;
    done[u] = 1;
    if (e[u] > l[u] + kEps) continue;  // no route holds u
    for (std::size_t a = 0; a < m; ++a)
      if (!done[a]) l[a] = std::max(l[a], std::min(p.visits[a].window_close, l[u] - sep(a, u)));
  }
}

}  // namespace

Instance prepare(const Problem& p, const Deadline* clock) {
  Instance in;
  in.p = &p;
  const Robot& r = p.robots[0];
  in.t_begin = r.t_begin;
  in.t_end = r.t_end;
  in.direct = r.t_begin + p.t(r.start, r.end) <= r.t_end + kEps;
  std::vector<double> e, l;
  windows(p, e, l, clock);
  // Every visit some route can hold is kept, whatever its reward: a visit
  // without reward can still be the only way to the end in time.
  std::map<int, int> group_resource;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    if (e[i] > l[i] + kEps) continue;
    const Visit& v = p.visits[i];
    in.visit.push_back(static_cast<int>(i));
    in.open.push_back(v.window_open);
    in.e.push_back(e[i]);
    in.l.push_back(std::max(e[i], l[i]));
    // Time-dependent: the largest reward over the window bounds every start.
    in.reward.push_back(v.reward.is_constant() ? v.reward.at(e[i]) : v.reward.max_on(e[i], std::max(e[i], l[i])));
    in.time_dependent = in.time_dependent || !v.reward.is_constant();
    in.duration.push_back(v.duration);
    int res = in.resources;
    if (v.mutex >= 0) {
      auto [it, fresh] = group_resource.emplace(v.mutex, in.resources);
      res = it->second;
      if (fresh) ++in.resources;
    } else {
      ++in.resources;
    }
    in.resource.push_back(res);
  }
  in.n = static_cast<int>(in.visit.size());
  const auto n = static_cast<std::size_t>(in.n);
  in.res_cap.assign(static_cast<std::size_t>(in.resources), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double& c = in.res_cap[static_cast<std::size_t>(in.resource[i])];
    c = std::max(c, in.reward[i]);
  }
  for (double c : in.res_cap) in.cap_total += c;
  // Reserved, then written row by row: zero-filling n^2 entries up front
  // touches every page at once (0.1 s at 2,000 visits on a loaded VM)
  // between two looks at the clock.
  in.sep.clear();
  in.sep.reserve(n * n);
  in.first_arrival.resize(n);
  in.to_end.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    watch(clock, i);
    const Visit& a = p.visits[static_cast<std::size_t>(in.visit[i])];
    in.first_arrival[i] = r.t_begin + p.t(r.start, a.from);
    in.to_end[i] = a.duration + p.t(a.to, r.end);
    for (std::size_t j = 0; j < n; ++j)
      in.sep.push_back(a.duration + p.t(a.to, p.visits[static_cast<std::size_t>(in.visit[j])].from));
  }
  in.succ.assign(n, {});
  in.pred.assign(n, {});
  for (int i = 0; i < in.n; ++i)
    for (int j = 0; j < in.n; ++j) {
      if (j == 0) watch(clock, static_cast<std::size_t>(i));
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      if (in.e[ui] + in.s(i, j) > in.l[uj] + kEps) continue;  // j cannot follow i in time
      in.succ[ui].push_back(j);
      in.pred[uj].push_back(i);
    }
  // Cycles of zero-time steps (sep == 0): a relaxation that does not keep
  // their visits elementary would repeat them forever at no time cost.
  in.zero_cycle.assign(n, 0);
  for (int i = 0; i < in.n; ++i) {
    watch(clock, static_cast<std::size_t>(i));
    std::vector<char> seen(n, 0);
    std::vector<int> stack = {i};
    bool cycle = false;
    while (!stack.empty() && !cycle) {
      const int u = stack.back();
      stack.pop_back();
      for (int j : in.succ[static_cast<std::size_t>(u)]) {
        if (in.s(u, j) > kEps) continue;
        if (j == i) {
          cycle = true;
          break;
        }
        if (!seen[static_cast<std::size_t>(j)]) seen[static_cast<std::size_t>(j)] = 1, stack.push_back(j);
      }
    }
    in.zero_cycle[static_cast<std::size_t>(i)] = cycle ? 1 : 0;
  }
  return in;
}

std::vector<int> repeated_resources(const Instance& in, const std::vector<int>& route) {
  std::map<int, int> uses;
  for (int v : route) ++uses[in.resource[static_cast<std::size_t>(v)]];
  std::vector<std::pair<int, int>> rep;  // (-uses, resource)
  for (const auto& [res, k] : uses)
    if (k > 1) rep.emplace_back(-k, res);
  std::sort(rep.begin(), rep.end());
  std::vector<int> out;
  for (const auto& pr : rep) out.push_back(pr.second);
  return out;
}

Memory initial_memory(const Instance& in, int ng_size) {
  Memory m;
  m.n = in.n;
  m.words = static_cast<std::size_t>((in.resources + 63) / 64);
  m.mask.assign(static_cast<std::size_t>(in.n) * m.words, 0);
  std::vector<std::pair<double, int>> near;
  for (int v = 0; v < in.n && ng_size > 0; ++v) {
    near.clear();
    for (int u = 0; u < in.n; ++u)
      if (u != v) near.emplace_back(std::min(in.s(u, v), in.s(v, u)), u);
    const std::size_t k = std::min(near.size(), static_cast<std::size_t>(ng_size));
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end());
    for (std::size_t q = 0; q < k; ++q) m.add(v, in.resource[static_cast<std::size_t>(near[q].second)]);
  }
  for (int v = 0; v < in.n; ++v)
    if (in.zero_cycle[static_cast<std::size_t>(v)]) m.add_everywhere(in.resource[static_cast<std::size_t>(v)]);
  return m;
}

double prune_threshold(const Incumbent& inc, double relative_gap) {
  if (!inc.has) return kNone;
  const double a = std::abs(inc.value);
  return inc.value + std::max(1e-9 * std::max(1.0, a), relative_gap * a);
}

}  // namespace exsched::dp
