#include "exsched/orienteering/gap_backend.hpp"

#include <algorithm>

#include "exsched/orienteering/timing.hpp"
#include "exsched/solvers/log.hpp"

namespace exsched::orienteering {

Support gap_support(const Problem& p) {
  if (p.robots.empty()) return {false, "the problem has no robot"};
  if (p.has_required())
    return {false, "a gap backend takes optional visits only; run the problem through the pipeline"};
  for (const Objective& o : p.objectives) {
    switch (o.kind) {
      case ObjectiveKind::required_reward:
      case ObjectiveKind::required_start_sum:
        continue;  // constant without required visits
      case ObjectiveKind::optional_reward:
      case ObjectiveKind::total_reward:
        return {};
      case ObjectiveKind::travel_time:
        return {false, "objective '" + o.name + "' minimises travel before any reward"};
    }
  }
  return {false, "no reward objective (optional_reward or total_reward) to maximise"};
}

bool load_incumbent(Solution& s, const Schedule& schedule) {
  const GapData& d = s.data();
  if (schedule.routes.size() != s.tours()) return false;
  Solution trial(d);
  std::vector<char> seen(d.size(), 0);
  std::vector<int> group_used(d.groups(), 0);
  for (std::size_t r = 0; r < schedule.routes.size(); ++r) {
    std::vector<Node> seq;
    for (const ScheduledVisit& sv : schedule.routes[r].visits) {
      const auto i = static_cast<std::int64_t>(sv.visit);
      if (i < 0 || static_cast<std::size_t>(i) >= d.size()) return false;
      const auto v = static_cast<Node>(i);
      if (seen[static_cast<std::size_t>(v)]++) return false;
      if (d.group(v) >= 0 && group_used[static_cast<std::size_t>(d.group(v))]++) return false;
      seq.push_back(v);
    }
    trial.assign(r, std::move(seq));
  }
  if (!trial.feasible()) return false;
  s = std::move(trial);
  return true;
}

double reward_bound(const GapData& d) {
  double free = 0.0;
  std::vector<double> group_best(d.groups(), 0.0);
  for (Node v : d.candidates()) {
    if (d.group(v) < 0) {
      free += d.best_reward(v);
    } else {
      double& g = group_best[static_cast<std::size_t>(d.group(v))];
      g = std::max(g, d.best_reward(v));
    }
  }
  for (double g : group_best) free += g;
  return free;
}

Incumbent::Incumbent(const Solution& start, double value, const Deadline& clock)
    : best_(start), value_(value), clock_(&clock) {
  time_to_best_s_ = clock.elapsed_s();
  trajectory_.emplace_back(time_to_best_s_, value);
}

bool Incumbent::offer(const Solution& s, double v) {
  if (!(v > value_ + kEps)) return false;
  best_ = s;
  value_ = v;
  time_to_best_s_ = clock_->elapsed_s();
  trajectory_.emplace_back(time_to_best_s_, v);
  return true;
}

std::optional<Result> prepare_start(Solution& current, const SolveOptions& opt, const std::string& backend) {
  if (!current.feasible())
    return no_schedule(backend, Status::infeasible,
                       "the robot cannot reach its end site within its interval of operation");
  if (opt.incumbent && !load_incumbent(current, *opt.incumbent))
    log(opt.log_level, LogLevel::warning, backend + ": the given incumbent is not a valid start; ignored");
  return std::nullopt;
}

std::optional<Status> stop_reason(const Incumbent& inc, double bound, const Deadline& clock, long long iterations,
                                  const SolveOptions& opt) {
  if (inc.value() >= bound - kEps) return Status::optimal;  // every usable visit (best of each mutex group) is in
  if (clock.expired()) return Status::time_limit;
  if (opt.node_limit >= 0 && iterations >= opt.node_limit) return Status::node_limit;
  return std::nullopt;
}

Result make_result(const std::string& backend, const Problem& p, const Incumbent& inc, Status status,
                   std::map<std::string, double> stats, std::string message) {
  Result r;
  r.status = status;
  r.backend = backend;
  const Solution& best = inc.best();
  r.schedule = to_schedule(best);
  const double reward = value(best);
  for (const Objective& o : p.objectives) {
    switch (o.kind) {
      case ObjectiveKind::optional_reward:
      case ObjectiveKind::total_reward: r.objective.push_back(reward); break;
      case ObjectiveKind::travel_time: r.objective.push_back(best.travel()); break;
      case ObjectiveKind::required_reward:
      case ObjectiveKind::required_start_sum: r.objective.push_back(0.0); break;
    }
  }
  if (status == Status::optimal) {
    r.bound = reward;
    for (std::size_t i = 0; i < p.objectives.size(); ++i)
      if (p.objectives[i].kind == ObjectiveKind::optional_reward ||
          p.objectives[i].kind == ObjectiveKind::total_reward) {
        r.bound_objective = static_cast<int>(i);
        break;
      }
  }
  r.trajectory = inc.trajectory();
  stats["improvements"] = inc.improvements();
  stats["time_to_best_s"] = inc.time_to_best_s();
  stats["visits"] = static_cast<double>(best.visit_count());
  stats["candidates"] = static_cast<double>(best.data().candidates().size());
  r.stats = std::move(stats);
  r.message = std::move(message);
  return r;
}

}  // namespace exsched::orienteering
