#pragma once
// Seeded random gap problems for the MIP tests: optional visits (point
// visits and traversals between two sites), constant rewards, optional time
// windows and mutex pairs, Euclidean travel rounded down to one decimal.
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "exsched/problem/problem.hpp"

namespace exsched::mip::testing {

struct GapShape {
  int visits = 10;
  bool windows = true;       // time windows on about half the visits
  bool mutex = true;         // about a third of the visits in mutex pairs
  bool traversals = true;    // about a third of the visits go from one site to another
  bool integer_rewards = true;
  double budget = 150.0;     // length of the interval
  bool same_end = false;     // end site == start site (OPTW-like)
};

inline Problem random_gap(std::uint64_t seed, const GapShape& g) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  Problem p;
  p.name = std::string("gap").append(std::to_string(seed));
  const int n_sites = g.visits + 2;
  for (int s = 0; s < n_sites; ++s) p.sites.push_back({std::string("s").append(std::to_string(s)), uni(0, 100), uni(0, 100)});
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 1;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, spec));
  Robot r;
  r.start = site_id(0);
  r.end = g.same_end ? site_id(0) : site_id(1);
  r.t_begin = 0.0;
  // At least the direct trip plus some slack, so that the Problem is valid.
  r.t_end = std::max(g.budget, p.t(r.start, r.end) + 10.0);
  p.robots = {r};
  int group = 0;
  for (int i = 0; i < g.visits; ++i) {
    Visit v;
    v.name = std::string("v").append(std::to_string(i));
    v.from = site_id(static_cast<std::size_t>(2 + i));
    v.to = v.from;
    if (g.traversals && u01(rng) < 0.33) v.to = site_id(static_cast<std::size_t>(std::uniform_int_distribution<int>(0, n_sites - 1)(rng)));
    v.duration = std::floor(uni(1, 10));
    if (g.windows && u01(rng) < 0.5) {
      v.window_open = std::floor(uni(0, g.budget * 0.7));
      v.window_close = v.window_open + std::floor(uni(5, g.budget * 0.4));
    }
    const double reward = g.integer_rewards ? std::floor(uni(1, 11)) : std::round(uni(0.5, 10) * 1000) / 1000;
    v.reward = Reward::constant(reward);
    p.visits.push_back(v);
    // The reverse traversal of a hallway as the mutex partner, as in the office world.
    if (g.mutex && u01(rng) < 0.33 && i + 1 < g.visits) {
      Visit w = v;
      w.name = std::string("v").append(std::to_string(++i));
      std::swap(w.from, w.to);
      if (w.from == v.from) w.from = site_id(static_cast<std::size_t>(2 + i));
      w.reward = Reward::constant(g.integer_rewards ? std::floor(uni(1, 11)) : reward);
      p.visits.back().mutex = group;
      w.mutex = group++;
      p.visits.push_back(w);
    }
  }
  p.objectives = {{ObjectiveKind::optional_reward, "prize"}};
  validate(p, p.name);
  return p;
}

}  // namespace exsched::mip::testing
