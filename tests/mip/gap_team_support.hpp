#pragma once
// A team oracle for the gap MIP tests (gap_team_test.cpp): every feasible
// route of one robot (for_each_route: visits at their earliest starts), each
// with the set of "tokens" it uses (a visit's mutex group, or the visit
// itself when it has none); a team schedule is m routes with disjoint token
// sets, so that no visit and no mutex group is used twice. The best team
// reward is a subset DP over the token sets. Exact when earliest starts are
// best for every route (constant or non-increasing rewards).
#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "gap_backends_support.hpp"

namespace exsched::mip::testing {

struct TeamRoutes {
  std::vector<Route> routes;
  std::vector<double> reward;
  std::vector<std::uint32_t> tokens;  // bit set per route
  int n_tokens = 0;
};

// Every feasible route of the problem's first robot (the team's robots are
// identical) with its token set.
inline TeamRoutes team_routes(const Problem& p) {
  TeamRoutes t;
  std::map<int, int> group_token;
  std::vector<int> token(p.visits.size());
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const int g = p.visits[i].mutex;
    if (g < 0) {
      token[i] = t.n_tokens++;
    } else {
      const auto it = group_token.find(g);
      token[i] = it != group_token.end() ? it->second : (group_token[g] = t.n_tokens++);
    }
  }
  for_each_route(p, [&](const Route& r, double reward) {
    std::uint32_t mask = 0;
    for (const ScheduledVisit& sv : r.visits) mask |= 1u << token[static_cast<std::size_t>(sv.visit)];
    t.routes.push_back(r);
    t.reward.push_back(reward);
    t.tokens.push_back(mask);
  });
  return t;
}

// The best reward of m routes with disjoint token sets (some may be empty).
inline double team_optimum(const TeamRoutes& t, int m) {
  const std::size_t full = std::size_t{1} << t.n_tokens;
  std::vector<double> one(full, -1.0);
  for (std::size_t r = 0; r < t.routes.size(); ++r) one[t.tokens[r]] = std::max(one[t.tokens[r]], t.reward[r]);
  std::vector<double> best = one;  // best[mask]: m' routes using exactly mask
  for (int j = 1; j < m; ++j) {
    std::vector<double> next(full, -1.0);
    for (std::size_t mask = 0; mask < full; ++mask)
      for (std::size_t s = mask;; s = (s - 1) & mask) {  // s: the new route's tokens
        if (one[s] >= 0.0 && best[mask ^ s] >= 0.0) next[mask] = std::max(next[mask], one[s] + best[mask ^ s]);
        if (s == 0) break;
      }
    best = std::move(next);
  }
  return *std::max_element(best.begin(), best.end());
}

// Up to `count` seeded team schedules of m routes with disjoint token sets
// (random feasible routes, kept while disjoint), for checks at integral points.
inline std::vector<Schedule> sample_teams(const TeamRoutes& t, int m, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Schedule> out;
  if (t.routes.empty()) return out;
  std::uniform_int_distribution<std::size_t> pick(0, t.routes.size() - 1);
  for (int k = 0; k < count; ++k) {
    Schedule s;
    std::uint32_t used = 0;
    for (int r = 0; r < m; ++r) {
      Route route;
      for (int attempt = 0; attempt < 20; ++attempt) {
        const std::size_t q = pick(rng);
        if ((t.tokens[q] & used) == 0) {
          route = t.routes[q];
          used |= t.tokens[q];
          break;
        }
      }
      s.routes.push_back(route);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace exsched::mip::testing
