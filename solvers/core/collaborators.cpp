#include "exsched/solvers/collaborators.hpp"

namespace exsched {

std::unique_ptr<Solver> Collaborators::make_heuristic(const std::string& name) const {
  for (const NamedSolver& h : heuristics)
    if (h.name == name) return h.make();
  return nullptr;
}

const RequestScheduler* Collaborators::request_scheduler(const std::string& name) const {
  for (const RequestScheduler& r : request_schedulers)
    if (r.name == name) return &r;
  return nullptr;
}

std::vector<std::string> Collaborators::heuristic_names() const {
  std::vector<std::string> out;
  for (const NamedSolver& h : heuristics) out.push_back(h.name);
  return out;
}

std::vector<std::string> Collaborators::request_scheduler_names() const {
  std::vector<std::string> out;
  for (const RequestScheduler& r : request_schedulers) out.push_back(r.name);
  return out;
}

const Retimer* Collaborators::retimer(const std::string& name) const {
  for (const Retimer& r : retimers)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace exsched
