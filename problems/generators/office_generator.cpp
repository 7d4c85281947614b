// generate_office(): one interval of the paper's Section 6 world, with request
// rewards from a freshly drawn truth (Eq. 3) and no observations yet.
#include "exsched/problem/generators.hpp"
#include "exsched/problem/office/door_model_file.hpp"
#include "exsched/problem/office/interval_problem.hpp"

namespace exsched {

Problem generate_office(const OfficeParams& params) {
  const office::Building& b = office::default_building();
  office::RequestDrawParams rp;
  rp.count = params.requests;
  rp.length = params.interval;
  rp.min_window = params.min_window;
  rp.max_window = params.max_window;
  office::validate(rp);
  const office::TruthFamily family = office::parse_truth_family(params.truth, "office.truth");
  // One stream, in this order: the truth of every door (a, mu, sigma door
  // after door; none for a door-model file), then request draws until a
  // jointly feasible set appears.
  std::mt19937_64 rng(params.seed);
  const office::Truth truth = params.door_model.empty()
                                  ? office::Truth::draw(family, b.doors().size(), rng)
                                  : office::read_door_model(params.door_model, b, params.interval);
  office::IntervalSpec spec;
  spec.name = "office-s" + std::to_string(params.seed);
  spec.length = params.interval;
  spec.requests = office::draw_feasible_requests(b, rng, rp, b.home(), b.home());
  spec.request_model = &truth;
  spec.exploration = params.exploration_reward;
  spec.learner = nullptr;  // no observations: Eq. 5 makes every door worth 1
  if (params.robots < 1 || params.robots > static_cast<int>(kMaxRobots))
    throw InputError("office.robots: " + std::to_string(params.robots) + " is not in 1.." + std::to_string(kMaxRobots));
  Problem p = office::make_interval_problem(b, spec);
  validate(p, spec.name);
  if (params.robots == 1) return p;
  p = with_robots(std::move(p), static_cast<std::size_t>(params.robots), "office.robots");
  p.name += "-r" + std::to_string(params.robots);
  validate(p, p.name);
  return p;
}

}  // namespace exsched
