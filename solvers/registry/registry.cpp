#include "exsched/solvers/registry.hpp"

#include "exsched/mip/request_scheduler.hpp"
#include "exsched/solvers/pipeline/pipeline.hpp"
#include "exsched/solvers/timing/retime.hpp"

namespace exsched {

// The factory `f` that a backend's folder defines, declared where it is named,
// so that adding a backend is its folder and its line below.
#define EXSCHED_FACTORY(f)                                 \
  [](const Collaborators& c) -> std::unique_ptr<Solver> { \
    std::unique_ptr<Solver> f(const Collaborators&);       \
    return f(c);                                           \
  }

namespace {
constexpr BackendKind gap = BackendKind::gap, whole = BackendKind::whole;
constexpr bool exact = true, heuristic = false, primal_start = true, no_start = false;
}  // namespace

const std::vector<BackendInfo>& backends() {
  // One line per backend: name, description, kind, exact, primal start, factory.
  // Gap backends are wrapped in the pipeline by make_solver.
  static const std::vector<BackendInfo> list = {
      {"hill-climb", "Algorithm 1: greedy task-graph hill-climbing in every gap (Section 5.2; options reward-at-start, trace)", gap, heuristic, primal_start, EXSCHED_FACTORY(make_hill_climb)},
      {"none", "no exploration: the requests only, as early as possible (Section 6.2)", whole, heuristic, no_start, [](const Collaborators& c) { return make_pipeline("none", nullptr, c); }},
      {"random", "random exploration: 4 to 7 random tasks scheduled with the requests, else the requests only (Section 6.2)", whole, heuristic, no_start, EXSCHED_FACTORY(make_random_exploration)},
      {"ils", "iterated local search for the OPTW and the Team OPTW (Vansteenwegen et al. 2009) with chain insertion (docs/orienteering.md)", gap, heuristic, primal_start, EXSCHED_FACTORY(make_ils)},
      {"sails", "simulated-annealing ILS with swap, 2-opt, relocate, replace (after Gunawan et al. 2017), and moves between tours and of segments: trade, 2-opt*, segment swap (docs/orienteering.md)", gap, heuristic, primal_start, EXSCHED_FACTORY(make_sails)},
      {"mip", "our branch-and-bound on LP relaxations (own dual simplex on Eigen / SuiteSparse KLU; subtour, clique, path and c-MIR cuts; reliability branching) on the gap orienteering MIP (docs/mip.md)", gap, exact, no_start, EXSCHED_FACTORY(make_mip)},
      {"cbc", "CBC 2.10 (one thread) on the same gap orienteering MIP (one robot or a team of identical robots)", gap, exact, no_start, EXSCHED_FACTORY(make_cbc)},
      {"glpk", "GLPK glp_intopt on the same gap orienteering MIP (one robot or a team of identical robots)", gap, exact, no_start, EXSCHED_FACTORY(make_glpk)},
      {"dp", "exact labeling (dynamic programming over partial routes) with decremental state-space relaxation, handing over to a pulse search (depth-first, with bounds) once the labels grow (algorithm=auto); constant and time-dependent rewards; the TSPTW exactly (docs/dp.md)", gap, exact, no_start, EXSCHED_FACTORY(make_dp)},
      {"nearest", "example backend (docs/adding-a-backend.md): nearest feasible visit next", gap, heuristic, no_start, EXSCHED_FACTORY(make_nearest)},
  };
  return list;
}

const Collaborators& collaborators() {
  static const Collaborators c = [] {
    Collaborators out;
    // Request scheduling (step 2) besides the pipeline's own exact search.
    for (RequestScheduler& r : mip_request_schedulers()) out.request_schedulers.push_back(std::move(r));
    // Route timing (the pipeline's retime and request-timing options).
    out.retimers.push_back(timing::ipopt_retimer());
    // Heuristics are made bare (no pipeline) and get the same collaborators
    // (none of them needs any, so this does not recurse).
    for (const BackendInfo& b : backends())
      if (b.primal_start) {
        const BackendInfo* info = &b;
        out.heuristics.push_back({b.name, [info] {
                                    static const Collaborators none;
                                    return info->make(none);
                                  }});
      }
    return out;
  }();
  return c;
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
  if (b->kind == BackendKind::whole) return b->make(collaborators());
  return make_pipeline(name, b->make(collaborators()), collaborators());  // Section 5: restriction, requests, gaps
}

std::unique_ptr<Solver> make_gap_solver(const std::string& name) {
  const BackendInfo* b = find_backend(name);
  if (!b) throw InputError("--backend: unknown backend '" + name + "' (known: " + known_names() + ")");
  if (b->kind != BackendKind::gap) throw InputError("--backend: '" + name + "' is not a gap backend");
  return b->make(collaborators());
}

}  // namespace exsched
