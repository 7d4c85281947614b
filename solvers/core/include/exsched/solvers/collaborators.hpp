#pragma once
// What the registry hands a backend when it makes one: the other backends and
// routines it may call. A backend never looks another up by name itself; its
// options list the names it was given (e.g. mip's primal-start choices).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exsched/solvers/request_scheduling.hpp"
#include "exsched/solvers/retiming.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

struct NamedSolver {
  std::string name;
  std::function<std::unique_ptr<Solver>()> make;
};

struct Collaborators {
  /// Gap heuristics that can start or polish another backend's search: they
  /// take SolveOptions::incumbent and honour SolveOptions::idle_limit
  /// (registry entries with primal_start set), in registry order.
  std::vector<NamedSolver> heuristics;
  /// The implementations of request scheduling; the first is the default.
  std::vector<RequestScheduler> request_schedulers;
  /// Implementations of route retiming (the values of the pipeline's options
  /// retime and request-timing besides none / earliest).
  std::vector<Retimer> retimers;

  /// The heuristic called `name`, or nullptr.
  std::unique_ptr<Solver> make_heuristic(const std::string& name) const;
  /// The scheduler called `name`, or nullptr.
  const RequestScheduler* request_scheduler(const std::string& name) const;
  std::vector<std::string> heuristic_names() const;
  std::vector<std::string> request_scheduler_names() const;
  /// The retimer called `name`, or nullptr.
  const Retimer* retimer(const std::string& name) const;
};

}  // namespace exsched
