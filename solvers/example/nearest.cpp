// `nearest`: the example backend of docs/adding-a-backend.md, complete in this
// one file. A greedy gap heuristic: from where the robot is, take the visit
// that can start soonest (or, with `by=ratio`, the one with the most reward
// per minute of travel, waiting and duration), as long as the robot can still
// reach its end site in time; repeat until nothing fits. It respects windows,
// durations, traversals (from one end to the other), mutex groups and
// time-dependent rewards (each visit is valued at the start it gets).
// Deterministic: ties go to the lower visit index, so the seed is not used.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/objective.hpp"
#include "exsched/solvers/options.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

namespace {

// 1. The options: a plain struct; each initial value is the default.
enum class Rule { soonest, ratio };
struct NearestOptions {
  Rule by = Rule::soonest;
  int max_visits = 1000000;
};

// 2. The backend: a name, the option table, what it supports, do_solve.
class NearestSolver final : public Backend<NearestOptions> {
 public:
  std::string name() const override { return "nearest"; }

  Support supports(const Problem& p) const override {
    if (p.robots.size() != 1) return {false, "nearest plans one robot; the problem has " + std::to_string(p.robots.size())};
    if (p.has_required()) return {false, "a gap backend takes optional visits only; run it through the pipeline"};
    for (const Objective& o : p.objectives)
      if (o.kind == ObjectiveKind::travel_time) return {false, "objective '" + o.name + "' minimises travel"};
    return {};
  }

 protected:
  const OptionTable<NearestOptions>& table() const override {
    static const OptionTable<NearestOptions> built = [] {
      OptionTable<NearestOptions> t;
      t.choice("by", &NearestOptions::by, {{"soonest", Rule::soonest}, {"ratio", Rule::ratio}},
               "which visit goes next: soonest (earliest possible start) or ratio (reward per minute spent)")
          .number("max-visits", &NearestOptions::max_visits, 0, 1e9, "stop after this many visits");
      return t;
    }();
    return built;
  }

  // Solver::solve has validated the options, checked supports() and started
  // `clock`; it fills Result::backend and Result::wall_time_s afterwards.
  Result do_solve(const Problem& p, const SolveOptions& opt, const NearestOptions& o, const Deadline& clock) override {
    const Robot& rb = p.robots[0];
    if (rb.t_begin + p.t(rb.start, rb.end) > rb.t_end)
      return no_schedule(name(), Status::infeasible, "the robot cannot reach its end site within its interval");
    std::vector<char> used(p.visits.size(), 0);
    std::vector<char> group_used;
    for (const Visit& v : p.visits)
      if (v.mutex >= 0 && static_cast<std::size_t>(v.mutex) >= group_used.size())
        group_used.resize(static_cast<std::size_t>(v.mutex) + 1, 0);
    Route route;
    SiteId at = rb.start;
    Time free = rb.t_begin;  // when the robot is free at `at`
    Result res;
    res.status = Status::feasible;
    long long steps = 0;
    while (static_cast<int>(route.visits.size()) < o.max_visits) {
      if (clock.expired()) {
        res.status = Status::time_limit;
        break;
      }
      if (opt.node_limit >= 0 && steps >= opt.node_limit) {
        res.status = Status::node_limit;
        break;
      }
      ++steps;
      std::size_t best = p.visits.size();
      double best_key = std::numeric_limits<double>::infinity();
      Time best_start = 0.0;
      for (std::size_t i = 0; i < p.visits.size(); ++i) {
        const Visit& v = p.visits[i];
        if (used[i] || (v.mutex >= 0 && group_used[static_cast<std::size_t>(v.mutex)])) continue;
        const Time start = std::max(free + p.t(at, v.from), v.window_open);
        if (start > v.window_close || start + v.duration + p.t(v.to, rb.end) > rb.t_end) continue;
        const double reward = v.reward.at(start);
        if (reward <= 0.0) continue;
        const double spent = start + v.duration - free;
        const double key = o.by == Rule::soonest ? start : -reward / std::max(spent, 1e-9);
        if (key < best_key) best = i, best_key = key, best_start = start;
      }
      if (best == p.visits.size()) break;
      const Visit& v = p.visits[best];
      used[best] = 1;
      if (v.mutex >= 0) group_used[static_cast<std::size_t>(v.mutex)] = 1;
      route.visits.push_back({visit_id(best), best_start});
      at = v.to;
      free = best_start + v.duration;
    }
    res.schedule.routes = {std::move(route)};
    res.objective = evaluate_objectives(p, res.schedule);
    res.stats["visits"] = static_cast<double>(res.schedule.routes[0].visits.size());
    return res;
  }
};

}  // namespace

// 3. The factory that the registry line names.
std::unique_ptr<Solver> make_nearest(const Collaborators&) { return std::make_unique<NearestSolver>(); }

}  // namespace exsched
