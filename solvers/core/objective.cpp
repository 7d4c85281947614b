// Objective values of a schedule, as a backend reports them.
#include "exsched/solvers/objective.hpp"

namespace exsched {

std::vector<double> evaluate_objectives(const Problem& p, const Schedule& s) {
  double required = 0.0, start_sum = 0.0, optional = 0.0, travel = 0.0;
  for (std::size_t r = 0; r < s.routes.size() && r < p.robots.size(); ++r) {
    SiteId at = p.robots[r].start;
    for (const ScheduledVisit& sv : s.routes[r].visits) {
      const Visit& v = p.visit(sv.visit);
      travel += p.t(at, v.from);
      at = v.to;
      const double value = v.reward.at(sv.start);
      if (v.required) {
        required += value;
        start_sum += sv.start;
      } else {
        optional += value;
      }
    }
    travel += p.t(at, p.robots[r].end);
  }
  std::vector<double> out;
  for (const Objective& o : p.objectives) switch (o.kind) {
      case ObjectiveKind::required_reward:
        out.push_back(required);
        break;
      case ObjectiveKind::required_start_sum:
        out.push_back(start_sum);
        break;
      case ObjectiveKind::optional_reward:
        out.push_back(optional);
        break;
      case ObjectiveKind::total_reward:
        out.push_back(required + optional);
        break;
      case ObjectiveKind::travel_time:
        out.push_back(travel);
        break;
    }
  return out;
}

}  // namespace exsched
