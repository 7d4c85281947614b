#include "exsched/solvers/registry.hpp"

#include "exsched/solvers/backends.hpp"

namespace exsched {

const std::vector<BackendInfo>& backends() {
  // One line per backend. make_gap backends are wrapped in the pipeline by make_solver.
  static const std::vector<BackendInfo> list = {
      {"hill-climb", "Algorithm 1: greedy task-graph hill-climbing in every gap (Section 5.2)", false, make_hill_climb, nullptr},
      {"none", "no exploration: the requests only, as early as possible (Section 6.2)", false, nullptr, [] { return make_pipeline("none", nullptr); }},
      {"random", "random exploration: 4 to 7 random tasks scheduled with the requests (Section 6.2)", false, nullptr, make_random_exploration},
      {"ils", "iterated local search for the OPTW (Vansteenwegen et al. 2009)", false, make_ils, nullptr},
      {"sails", "simulated-annealing ILS with swap, 2-opt, relocate, replace (after Gunawan et al. 2017)", false, make_sails, nullptr},
      {"mip", "our branch-and-bound (dual simplex, subtour and clique cuts) on the gap orienteering MIP", true, make_mip, nullptr},
      {"cbc", "CBC (one thread) on the same gap orienteering MIP", true, make_cbc, nullptr},
      {"glpk", "GLPK glp_intopt on the same gap orienteering MIP", true, make_glpk, nullptr},
  };
  return list;
}

const BackendInfo* find_backend(const std::string& name) {
  for (const auto& b : backends())
    if (b.name == name) return &b;
  return nullptr;
}

namespace {
std::string known_names() {
  std::string s;
  for (const auto& b : backends()) s += (s.empty() ? "" : ", ") + b.name;
  return s;
}
}  // namespace

std::unique_ptr<Solver> make_solver(const std::string& name) {
  const BackendInfo* b = find_backend(name);
  if (!b) throw InputError("--backend: unknown backend '" + name + "' (known: " + known_names() + ")");
  if (b->make_whole) return b->make_whole();
  return make_pipeline(name, b->make_gap());  // Section 5: restriction, requests, then the gaps
}

std::unique_ptr<Solver> make_gap_solver(const std::string& name) {
  const BackendInfo* b = find_backend(name);
  if (!b) throw InputError("--backend: unknown backend '" + name + "' (known: " + known_names() + ")");
  if (!b->make_gap) throw InputError("--backend: '" + name + "' is not a gap backend");
  return b->make_gap();
}

}  // namespace exsched
