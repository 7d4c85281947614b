#pragma once
// Random gap Problems for the orienteering tests: point visits and hallway
// traversals (from != to), windows, mutex pairs, constant or piecewise-linear
// rewards, Euclidean travel rounded down (so the triangle inequality can fail,
// as in the OPTW files).
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "exsched/problem/problem.hpp"

namespace exsched::testing {

struct GapShape {
  std::size_t visits = 25;
  double budget = 150.0;      // length of the interval of operation
  double traversal = 0.3;     // share of visits with from != to
  double mutex = 0.3;         // share of visits paired with the previous one in a mutex group
  double piecewise = 0.0;     // share of visits with a piecewise-linear reward
  bool same_ends = false;     // robot ends where it starts
};

inline std::string name_of(const char* prefix, std::size_t i) {
  std::string s(prefix);
  s.append(std::to_string(i));
  return s;
}

inline Problem random_gap(std::uint64_t seed, const GapShape& g = {}) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0), coord(0.0, 50.0);
  Problem p;
  p.name = name_of("gap-", static_cast<std::size_t>(seed));
  const std::size_t sites = g.visits + 2;
  for (std::size_t i = 0; i < sites; ++i) p.sites.push_back({name_of("s", i), std::floor(coord(rng)), std::floor(coord(rng))});
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, spec));
  const double t0 = 10.0 * std::floor(10 * u01(rng));
  p.robots = {Robot{"robot", site_id(0), site_id(g.same_ends ? 0 : 1), t0, t0 + g.budget}};
  std::uniform_int_distribution<std::size_t> any_site(2, sites - 1);
  int group = 0;
  for (std::size_t i = 0; i < g.visits; ++i) {
    Visit v;
    v.name = name_of("v", i);
    v.from = site_id(any_site(rng));
    v.to = u01(rng) < g.traversal ? site_id(any_site(rng)) : v.from;
    v.duration = std::floor(1 + 9 * u01(rng));
    if (u01(rng) < 0.7) {  // a window somewhere in the interval
      const double open = t0 + g.budget * u01(rng) * 0.8;
      v.window_open = std::floor(open);
      v.window_close = std::floor(open + 5 + g.budget * 0.4 * u01(rng));
    }
    if (u01(rng) < g.piecewise) {
      v.reward = Reward::piecewise({{t0, 1 + 9 * u01(rng)},
                                    {t0 + 1 + (g.budget - 2) * u01(rng), 1 + 9 * u01(rng)},
                                    {t0 + g.budget + 1, 1 + 9 * u01(rng)}});
    } else {
      v.reward = Reward::constant(std::floor(1 + 9 * u01(rng)));
    }
    if (i > 0 && u01(rng) < g.mutex) {
      if (p.visits.back().mutex < 0) p.visits.back().mutex = group++;
      v.mutex = p.visits.back().mutex;
    }
    p.visits.push_back(v);
  }
  p.objectives = {{ObjectiveKind::optional_reward, "reward"}};
  return p;
}

/// A gap where greedy single insertion cannot build the optimum but inserting
/// a chain can. Sites on a line: 4 at x = -2, home 0 at x = 0, then 1, 2, 3;
/// the robot leaves home at 0 and is back by 6. Hallways (each direction a
/// visit, the two in one mutex group), traversal time = length = travel:
///   D  0-4 (length 2, reward 7), H1 0-1, H2 1-2, H3 2-3 (length 1, reward 4 each).
/// Alone D rates 7^2 / 4 (Shift 4: there and back), H1 4^2 / 2, H2 and H3
/// less, so the greedy takes D, then H1: reward 11, and no shake gets out of
/// it (a shake removes one of the two, the same greedy puts it back). The
/// chain H1 H2 H3 (or back along it) earns 12 in exactly the 6 minutes and
/// rates 12^2 / 6.
inline Problem chain_gap() {
  Problem p;
  p.name = "chain-gap";
  for (double x : {0.0, 1.0, 2.0, 3.0, -2.0}) p.sites.push_back({name_of("x", p.sites.size()), x, 0.0});
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = -1;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, spec));
  p.robots = {Robot{"robot", site_id(0), site_id(0), 0.0, 6.0}};
  const auto hallway = [&](const char* name, std::size_t a, std::size_t b, double length, double reward) {
    for (int dir = 0; dir < 2; ++dir) {
      Visit v;
      v.name = std::string(name) + (dir == 0 ? "" : "r");
      v.from = site_id(dir == 0 ? a : b);
      v.to = site_id(dir == 0 ? b : a);
      v.duration = length;
      v.reward = Reward::constant(reward);
      v.mutex = static_cast<int>(p.visits.size() / 2);
      p.visits.push_back(v);
    }
  };
  hallway("D", 0, 4, 2.0, 7.0);
  hallway("H1", 0, 1, 1.0, 4.0);
  hallway("H2", 1, 2, 1.0, 4.0);
  hallway("H3", 2, 3, 1.0, 4.0);
  p.objectives = {{ObjectiveKind::optional_reward, "reward"}};
  return p;
}

}  // namespace exsched::testing
