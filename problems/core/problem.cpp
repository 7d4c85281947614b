#include "exsched/problem/problem.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <set>

namespace exsched {

Sense sense_of(ObjectiveKind k) {
  switch (k) {
    case ObjectiveKind::required_start_sum:
    case ObjectiveKind::travel_time:
      return Sense::minimize;
    default:
      return Sense::maximize;
  }
}

const char* to_string(ObjectiveKind k) {
  switch (k) {
    case ObjectiveKind::required_reward: return "required_reward";
    case ObjectiveKind::required_start_sum: return "required_start_sum";
    case ObjectiveKind::optional_reward: return "optional_reward";
    case ObjectiveKind::total_reward: return "total_reward";
    case ObjectiveKind::travel_time: return "travel_time";
  }
  return "?";
}

std::optional<ObjectiveKind> objective_kind_from_string(std::string_view s) {
  for (auto k : {ObjectiveKind::required_reward, ObjectiveKind::required_start_sum,
                 ObjectiveKind::optional_reward, ObjectiveKind::total_reward,
                 ObjectiveKind::travel_time})
    if (s == to_string(k)) return k;
  return std::nullopt;
}

bool Problem::has_required() const {
  return std::any_of(visits.begin(), visits.end(), [](const Visit& v) { return v.required; });
}

std::vector<Objective> Problem::paper_objectives() {
  return {{ObjectiveKind::required_reward, "request_reward"},
          {ObjectiveKind::required_start_sum, "request_start_sum"},
          {ObjectiveKind::optional_reward, "exploration_reward"}};
}

Travel make_travel(const std::vector<Site>& sites, TravelSpec spec,
                   std::optional<TravelMatrix> explicit_matrix) {
  const std::size_t n = sites.size();
  Travel out;
  switch (spec.kind) {
    case TravelSpec::Kind::matrix: {
      if (!explicit_matrix) throw InputError("travel.matrix: missing");
      if (explicit_matrix->size() != n)
        throw InputError("travel.matrix: is " + std::to_string(explicit_matrix->size()) + "x" +
                         std::to_string(explicit_matrix->size()) + " but there are " +
                         std::to_string(n) + " sites");
      out.matrix = std::move(*explicit_matrix);
      break;
    }
    case TravelSpec::Kind::euclidean: {
      if (spec.decimals < -1 || spec.decimals > 9)
        throw InputError("travel.decimals: must be -1 (no rounding) or 0..9");
      out.matrix = TravelMatrix(n);
      const double scale = spec.decimals >= 0 ? std::pow(10.0, spec.decimals) : 0.0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
          double d = std::hypot(sites[i].x - sites[j].x, sites[i].y - sites[j].y);
          // Round down as the benchmark files specify; the small epsilon keeps
          // exact decimals (e.g. 5.0 computed as 4.9999999) from dropping a digit.
          if (spec.decimals >= 0) d = std::floor(d * scale + 1e-9) / scale;
          out.matrix.at(site_id(i), site_id(j)) = d;
        }
      break;
    }
    case TravelSpec::Kind::graph: {
      out.matrix = TravelMatrix(n, kInfTime);
      std::vector<std::vector<std::pair<std::size_t, Time>>> adj(n);
      for (std::size_t e = 0; e < spec.edges.size(); ++e) {
        const auto& ed = spec.edges[e];
        const std::string f = "travel.edges[" + std::to_string(e) + "]";
        if (idx(ed.a) >= n || idx(ed.b) >= n || static_cast<int>(ed.a) < 0 || static_cast<int>(ed.b) < 0)
          throw InputError(f + ": site index out of range");
        if (!std::isfinite(ed.time) || ed.time < 0) throw InputError(f + ".time: must be finite and >= 0");
        adj[idx(ed.a)].push_back({idx(ed.b), ed.time});
        adj[idx(ed.b)].push_back({idx(ed.a), ed.time});
      }
      // Dijkstra from every site.
      for (std::size_t s = 0; s < n; ++s) {
        std::vector<Time> dist(n, kInfTime);
        using Item = std::pair<Time, std::size_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
        dist[s] = 0.0;
        pq.push({0.0, s});
        while (!pq.empty()) {
          auto [d, u] = pq.top();
          pq.pop();
          if (d > dist[u]) continue;
          for (auto [v, w] : adj[u])
            if (d + w < dist[v]) {
              dist[v] = d + w;
              pq.push({dist[v], v});
            }
        }
        for (std::size_t j = 0; j < n; ++j) out.matrix.at(site_id(s), site_id(j)) = dist[j];
      }
      break;
    }
  }
  out.spec = std::move(spec);
  return out;
}

namespace {
std::string num(double x) {
  std::string s = std::to_string(x);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

void validate(const Problem& p, const std::string& where) {
  auto fail = [&](const std::string& field, const std::string& msg) {
    throw InputError(where + ": " + field + ": " + msg);
  };
  const std::size_t n = p.sites.size();
  if (n == 0) fail("sites", "no sites");
  if (!p.travel) fail("travel", "missing");
  const TravelMatrix& m = p.travel->matrix;
  if (m.size() != n) fail("travel", "matrix size does not match the number of sites");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const Time d = m(site_id(i), site_id(j));
      if (std::isnan(d) || d < 0)
        fail("travel[" + std::to_string(i) + "][" + std::to_string(j) + "]", "must be >= 0");
    }
  auto site_ok = [&](SiteId s) { return static_cast<int>(s) >= 0 && idx(s) < n; };
  if (p.robots.empty()) fail("robots", "at least one robot is needed, got 0");
  if (p.robots.size() > kMaxRobots)
    fail("robots", std::to_string(p.robots.size()) + " robots; at most " + std::to_string(kMaxRobots) + " are supported");
  std::set<std::string> robot_names;
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const Robot& rb = p.robots[r];
    const std::string f = "robots[" + std::to_string(r) + "]";
    if (rb.name.empty()) fail(f + ".name", "empty");
    if (!robot_names.insert(rb.name).second) fail(f + ".name", "duplicate name '" + rb.name + "'");
    if (!site_ok(rb.start)) fail(f + ".start", "site index out of range");
    if (!site_ok(rb.end)) fail(f + ".end", "site index out of range");
    if (!std::isfinite(rb.t_begin) || !std::isfinite(rb.t_end)) fail(f + ".interval", "must be finite");
    if (rb.t_end < rb.t_begin) fail(f + ".interval", "end " + num(rb.t_end) + " < begin " + num(rb.t_begin));
    if (!std::isfinite(m(rb.start, rb.end)))
      fail(f, "end site is unreachable from the start site");
    if (rb.t_begin + m(rb.start, rb.end) > rb.t_end + 1e-9)
      fail(f + ".interval", "too short to travel from start to end");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    const std::string f = "visits[" + std::to_string(i) + "]";
    if (v.name.empty()) fail(f + ".name", "empty");
    if (!names.insert(v.name).second) fail(f + ".name", "duplicate name '" + v.name + "'");
    if (!site_ok(v.from)) fail(f + ".from", "site index out of range");
    if (!site_ok(v.to)) fail(f + ".to", "site index out of range");
    if (!std::isfinite(v.duration) || v.duration < 0) fail(f + ".duration", "must be finite and >= 0");
    if (std::isnan(v.window_open) || std::isnan(v.window_close)) fail(f + ".window", "NaN");
    if (v.window_close < v.window_open)
      fail(f + ".window", "close " + num(v.window_close) + " < open " + num(v.window_open));
    if (v.mutex < -1) fail(f + ".mutex", "must be -1 (none) or a group number >= 0");
    if (v.required) {
      // A required visit must fit some robot's interval of operation at all.
      bool fits = false;
      for (const Robot& rb : p.robots) {
        const Time earliest = std::max(v.window_open, rb.t_begin + m(rb.start, v.from));
        fits = fits || (earliest <= v.window_close + 1e-9 &&
                        earliest + v.duration + m(v.to, rb.end) <= rb.t_end + 1e-9);
      }
      if (!fits)
        fail(f + ".window", "impossible: required visit '" + v.name + "' cannot be done inside " +
                                (p.robots.size() == 1 ? "the" : "any robot's") + " interval of operation");
    }
  }
  if (p.objectives.empty()) fail("objectives", "empty");
  std::set<ObjectiveKind> kinds;
  for (std::size_t i = 0; i < p.objectives.size(); ++i)
    if (!kinds.insert(p.objectives[i].kind).second)
      fail("objectives[" + std::to_string(i) + "]", "duplicate objective");
}

Problem with_robots(Problem p, std::size_t m, const std::string& where) {
  if (m == 0 || m > kMaxRobots)
    throw InputError(where + ": --robots " + std::to_string(m) + ": must be 1 to " + std::to_string(kMaxRobots));
  if (p.robots.size() != 1)
    throw InputError(where + ": --robots " + std::to_string(m) + ": the problem already has " +
                     std::to_string(p.robots.size()) + " robots (--robots copies a single robot)");
  if (m == 1) return p;
  const Robot one = p.robots[0];
  p.robots.clear();
  for (std::size_t r = 0; r < m; ++r) {
    Robot rb = one;
    rb.name = one.name + std::to_string(r + 1);
    p.robots.push_back(rb);
  }
  return p;
}

}  // namespace exsched
