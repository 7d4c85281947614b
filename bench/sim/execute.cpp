// One interval executed in the world: deliveries, then the observations.
#include "exsched/sim/execute.hpp"

#include <vector>

#include "exsched/problem/office/doors_passed.hpp"

namespace exsched::sim {

Execution execute_interval(const office::Building& b, const Problem& p, const Schedule& s, Time t0,
                           const office::Truth& truth, std::span<const double> delivery_uniforms,
                           std::mt19937_64& observations, office::DoorLearner& learner) {
  Execution ex;
  // Outcome of each delivery, by visit: -1 not a delivery, 0 closed, 1 open.
  std::vector<signed char> outcome(p.visits.size(), -1);
  for (const Route& r : s.routes)
    for (const ScheduledVisit& sv : r.visits) {
      const Visit& v = p.visit(sv.visit);
      if (!v.required) {
        ++ex.tasks;
        continue;
      }
      const auto door = b.door_at(v.from);
      if (!door) throw InputError("simulate: request visit '" + v.name + "' is not at a door");
      if (idx(sv.visit) >= delivery_uniforms.size())
        throw InputError("simulate: no delivery draw for visit '" + v.name + "'");
      const double pt = truth.p_open(*door, sv.start - t0);
      const bool open = delivery_uniforms[idx(sv.visit)] < pt;
      outcome[idx(sv.visit)] = open ? 1 : 0;
      ++ex.deliveries;
      ex.delivered += open ? 1 : 0;
      ex.expected_delivered += pt;
    }

  for (const office::DoorPass& d : office::doors_passed(b, p, s)) {
    const Time t = d.time - t0;
    bool open = false;
    if (d.kind == office::PassKind::deliver && d.visit && outcome[idx(*d.visit)] >= 0) {
      open = outcome[idx(*d.visit)] == 1;
      ++ex.deliver;
    } else {
      open = truth.observe(d.door, t, observations);  // one uniform01 per pass
      ++(d.kind == office::PassKind::explore   ? ex.explore
         : d.kind == office::PassKind::deliver ? ex.deliver
                                               : ex.travel);
    }
    learner.observe(d.door, t, open);
  }
  return ex;
}

}  // namespace exsched::sim
