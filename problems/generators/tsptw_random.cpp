// generate_tsptw_random(): a seeded TSPTW family built as Dumas, Desrosiers,
// Gelinas and Solomon (1995) built theirs: customers at random integer points
// of a 50 x 50 square, a random tour through them from the depot, and each
// customer's window around the tour's arrival time (width drawn in 0..w);
// Euclidean travel rounded down to integers, no service times.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "exsched/problem/generators.hpp"
#include "exsched/problem/office/seeded_random.hpp"

namespace exsched {

Problem generate_tsptw_random(const TsptwRandomParams& params) {
  auto fail = [](const std::string& f, const std::string& m) { throw InputError("tsptw-random." + f + ": " + m); };
  if (params.visits < 1) fail("visits", "must be >= 1");
  if (!(params.width >= 0) || !std::isfinite(params.width)) fail("width", "must be finite and >= 0");

  using office::uniform_index;
  using office::uniform_real;
  std::mt19937_64 rng(params.seed);
  Problem p;
  p.name = "tsptw-random-s" + std::to_string(params.seed) + "-n" + std::to_string(params.visits) + "-w" +
           std::to_string(static_cast<long long>(params.width));
  p.sites.push_back(Site{"1", static_cast<double>(uniform_index(rng, 51)), static_cast<double>(uniform_index(rng, 51))});
  for (int i = 1; i <= params.visits; ++i)
    p.sites.push_back(Site{std::to_string(i + 1), static_cast<double>(uniform_index(rng, 51)),
                           static_cast<double>(uniform_index(rng, 51))});
  TravelSpec spec;
  spec.kind = TravelSpec::Kind::euclidean;
  spec.decimals = 0;
  p.travel = std::make_shared<const Travel>(make_travel(p.sites, std::move(spec)));

  // A random tour (Fisher-Yates with the project's seeded draws) and its arrival times.
  std::vector<std::size_t> tour(static_cast<std::size_t>(params.visits));
  std::iota(tour.begin(), tour.end(), std::size_t{1});
  for (std::size_t k = tour.size(); k > 1; --k) std::swap(tour[k - 1], tour[uniform_index(rng, k)]);
  std::vector<double> arrival(p.sites.size(), 0.0);
  double t = 0.0;
  std::size_t at = 0;
  for (std::size_t s : tour) {
    t += p.t(site_id(at), site_id(s));
    arrival[s] = t;
    at = s;
  }
  const double horizon = t + p.t(site_id(at), site_id(0)) + params.width;
  for (int i = 1; i <= params.visits; ++i) {
    const auto s = static_cast<std::size_t>(i);
    const double w = std::floor(uniform_real(rng, 0.0, params.width + 1.0));
    const double open = std::max(0.0, arrival[s] - std::floor(w / 2.0));
    Visit v;
    v.name = std::to_string(i + 1);
    v.from = v.to = site_id(s);
    v.window_open = open;
    v.window_close = open + w;
    v.required = true;
    p.visits.push_back(std::move(v));
  }
  p.robots = {Robot{"robot", site_id(0), site_id(0), 0.0, horizon}};
  p.objectives = {Objective{ObjectiveKind::travel_time, "travel"}};
  validate(p, p.name);
  return p;
}

}  // namespace exsched
