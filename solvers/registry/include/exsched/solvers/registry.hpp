#pragma once
// Names -> backends. The CLI, the runner and the tests list backends only here.
// Adding a backend: one folder under solvers/ (sources and a CMakeLists.txt
// that links it into exsched_solvers) and one line in registry.cpp
// (docs/adding-a-backend.md).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

enum class BackendKind {
  /// Solves problems without required visits; make_solver wraps it in the
  /// Section 5 pipeline so that it also runs on whole instances.
  gap,
  /// Takes whole problems as they are (the paper's baselines).
  whole,
};

struct BackendInfo {
  std::string name;
  std::string description;  // one line
  BackendKind kind = BackendKind::gap;
  bool exact = false;         // proves optimality (tested against known optima and the reference solvers)
  bool primal_start = false;  // offered to other backends as a primal start or polish (Collaborators::heuristics)
  std::function<std::unique_ptr<Solver>(const Collaborators&)> make;
};

const std::vector<BackendInfo>& backends();
const BackendInfo* find_backend(const std::string& name);
/// What the registry hands every backend it makes.
const Collaborators& collaborators();
/// The solver the CLI runs for `name`; throws InputError for an unknown name.
std::unique_ptr<Solver> make_solver(const std::string& name);
/// The bare gap backend (no pipeline); throws InputError if `name` is not one.
std::unique_ptr<Solver> make_gap_solver(const std::string& name);

}  // namespace exsched
