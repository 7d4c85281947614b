// `dp`: an exact gap backend by labeling (dynamic programming over partial
// routes) with decremental state-space relaxation (docs/dp.md). Every pass
// solves a relaxation exactly in which only the "critical" resources (visits,
// or whole mutex groups) must not repeat; its optimum bounds the problem.
// When the best route of a pass repeats nothing, it is optimal; otherwise
// what it repeats becomes critical and the next pass starts.
#include <algorithm>
#include <optional>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "exsched/problem/check.hpp"
#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/log.hpp"
#include "exsched/solvers/objective.hpp"
#include "exsched/solvers/options.hpp"
#include "exsched/solvers/primal_start.hpp"
#include "exsched/solvers/solver.hpp"
#include "labeling.hpp"
#include "pulse.hpp"
#include "tsptw.hpp"

namespace exsched {

namespace {

enum class Add { all, one };
enum class Scope { route, cycle };
enum class Algorithm { automatic, labeling, pulse };
enum class Backward { automatic, on, off };

struct DpOptions {
  PrimalStart start;
  long long label_limit = 4000000;
  Add dssr_add = Add::all;
  Scope dssr_memory = Scope::route;
  int ng_size = 0;
  Backward completion_bound = Backward::automatic;
  Algorithm algorithm = Algorithm::automatic;
  long long auto_labels = 3000;
  long long auto_backward_labels = 200000;
  int pulse_bound_steps = 200;
  double pulse_bound_share = 0.3;
  long long pulse_entry_pulses = 100000;
  double pulse_probe_ratio = 0.25;
};

// Index of the objective the labeling maximises (the first reward objective).
int reward_objective(const Problem& p) {
  for (std::size_t i = 0; i < p.objectives.size(); ++i)
    if (p.objectives[i].kind == ObjectiveKind::optional_reward || p.objectives[i].kind == ObjectiveKind::total_reward)
      return static_cast<int>(i);
  return -1;
}

class DpSolver final : public Backend<DpOptions> {
 public:
  explicit DpSolver(const Collaborators& c) : collaborators_(c), table_(make_table(c)) {}
  std::string name() const override { return "dp"; }

  Support supports(const Problem& p) const override {
    if (p.has_required()) {  // the TSPTW: every visit required, travel minimised (tsptw.cpp)
      if (const std::string why = dp::tsptw_unsupported(p); !why.empty())
        return {false, "dp: a problem with required visits must be a TSPTW: " + why +
                           " (the pipeline splits a problem with requests into gaps)"};
      return {};
    }
    if (p.robots.size() != 1)
      return {false, "dp: one robot only (the problem has " + std::to_string(p.robots.size()) + ")"};
    for (const Objective& o : p.objectives)
      if (o.kind == ObjectiveKind::travel_time) return {false, "dp: objective '" + o.name + "' minimises travel time"};
    if (reward_objective(p) < 0) return {false, "dp: no reward objective (optional_reward or total_reward) to maximise"};
    const Robot& r = p.robots[0];
    if (!std::isfinite(r.t_begin) || !std::isfinite(r.t_end)) return {false, "dp: the robot's interval must be finite"};
    return {};
  }

 protected:
  const OptionTable<DpOptions>& table() const override { return table_; }
  Result do_solve(const Problem& p, const SolveOptions& opt, const DpOptions& o, const Deadline& clock) override;

 private:
  static OptionTable<DpOptions> make_table(const Collaborators& c) {
    using O = DpOptions;
    OptionTable<O> t;
    t.include(primal_start_table(c), &O::start)
        .number("label-limit", &O::label_limit, 1, 1e9,
                "labels stored at once in one labeling pass (memory: about 60 bytes each); reaching it ends the "
                "solve with status node_limit, the incumbent and the bound of the last finished pass (algorithm=auto: "
                "the pulse takes over)")
        .choice("dssr-add", &O::dssr_add, {{"all", Add::all}, {"one", Add::one}},
                "resources (visits, or mutex groups) a pass's best route repeats that become critical: all of "
                "them, or the most repeated one")
        .choice("dssr-memory", &O::dssr_memory, {{"route", Scope::route}, {"cycle", Scope::cycle}},
                "where a repeated resource is remembered from the next pass on: route (it becomes critical, "
                "elementary on the whole route: classic DSSR) or cycle (only at the visits of the repeating cycle, "
                "as in dynamic ng-routes)")
        .number("ng-size", &O::ng_size, 0, 1000,
                "every visit remembers the resources of this many nearest visits from the first pass on (ng-route "
                "memory; 0: none, the first pass is the plain relaxation)")
        .choice("completion-bound", &O::completion_bound,
                {{"auto", Backward::automatic}, {"true", Backward::on}, {"false", Backward::off}},
                "true: prune with the backward bound on the reward still collectable from a visit at a start time "
                "(false: only the effective windows and the sum of the unused rewards); auto: true with "
                "algorithm=labeling and auto, false with pulse (its bounding table bounds tighter; docs/defaults.md)")
        .choice("algorithm", &O::algorithm,
                {{"auto", Algorithm::automatic}, {"labeling", Algorithm::labeling}, {"pulse", Algorithm::pulse}},
                "labeling (DSSR passes, above), pulse (a depth-first search over elementary routes with bound, "
                "window and rollback pruning; constant rewards only) or auto: the labeling, handing over to the "
                "pulse (with its incumbent, bound and completion bound) once it has extended auto-labels labels "
                "(time-dependent rewards: the labeling alone; docs/dp.md)")
        .number("auto-labels", &O::auto_labels, 0, 1e12,
                "algorithm=auto: labels the labeling may extend before the pulse takes over (0: the pulse at once)")
        .number("auto-backward-labels", &O::auto_backward_labels, 0, 1e12,
                "algorithm=auto: labels the backward pass of the completion bound may create; a pass that needs "
                "more is dropped and the pulse takes over at once, with the windows' bound")
        .number("pulse-bound-steps", &O::pulse_bound_steps, 0, 10000,
                "algorithm=pulse: time steps of the bounding table (the best elementary reward from each visit at "
                "each step, by the pulse itself; 0: no table, the completion bound alone)")
        .number("pulse-bound-share", &O::pulse_bound_share, 0.0, 1.0,
                "algorithm=pulse: share of the remaining time the bounding table may take; entries it has no time "
                "for fall back to the completion bound")
        .number("pulse-entry-pulses", &O::pulse_entry_pulses, 1, 1e12,
                "algorithm=pulse: pulses one entry of the bounding table may take; an entry that needs more is "
                "bounded by the potentials of the successors it left open")
        .number("pulse-probe-ratio", &O::pulse_probe_ratio, 0.0, 100.0,
                "algorithm=pulse: between the table's steps, probe the search from the start with this share of "
                "the bounding pulses so far (each probe after twice the pulses of the last; one that finishes "
                "ends the solve; 0: no probes)");
    return t;
  }

  Collaborators collaborators_;
  OptionTable<DpOptions> table_;
};

Result DpSolver::do_solve(const Problem& p, const SolveOptions& opt, const DpOptions& o, const Deadline& clock) {
  if (p.has_required()) return dp::solve_tsptw_problem(p, opt, static_cast<double>(o.label_limit), collaborators_, clock);
  if (o.algorithm == Algorithm::pulse)
    for (const Visit& v : p.visits)
      if (!v.reward.is_constant())
        return no_schedule(name(), Status::unsupported,
                           "dp: algorithm=pulse needs constant rewards (visit '" + v.name + "' has a time-dependent one)");
  Result res;
  const int obj = reward_objective(p);

  // The incumbent: the empty route, the caller's schedule, a primal start.
  dp::Incumbent inc;
  auto offer = [&](const Schedule& s) {
    if (!check(p, s).valid()) return;
    const double v = evaluate_objectives(p, s)[static_cast<std::size_t>(obj)];
    if (!inc.has || v > inc.value) inc.has = true, inc.value = v, inc.schedule = s;
  };
  if (opt.incumbent) offer(*opt.incumbent);
  // The primal start first: when the limit runs out while the instance is
  // prepared (O(n^2)), its schedule is the answer.
  if (!p.visits.empty())
    if (const auto hr = run_primal_start(o.start, collaborators_, p, opt, name())) {
      offer(hr->schedule);
      if (inc.has) res.stats["primal_start_reward"] = inc.value;
    }
  std::optional<dp::Instance> prepared;
  try {
    prepared.emplace(dp::prepare(p, &clock));
  } catch (const dp::PrepareInterrupted&) {
    const std::string why = "the time limit ran out while the instance was being prepared";
    if (!inc.has) return no_schedule(name(), Status::time_limit, why);
    Result r;
    r.status = Status::time_limit;
    r.schedule = inc.schedule;
    r.objective = evaluate_objectives(p, inc.schedule);
    r.message = why + "; the schedule is the best start's";
    return r;
  }
  const dp::Instance& in = *prepared;
  res.stats["visits_kept"] = in.n;
  if (in.direct) offer(Schedule{{Route{}}});

  // algorithm=auto with constant rewards: the labeling first, the pulse once
  // the labeling has used its share (a count of labels, so the handover does
  // not depend on the machine's speed).
  const bool portfolio = o.algorithm == Algorithm::automatic && !in.time_dependent;
  const bool backward = o.completion_bound == Backward::on ||
                        (o.completion_bound == Backward::automatic && o.algorithm != Algorithm::pulse);
  const dp::CompletionBound cb =
      backward ? dp::backward_bound(in, clock, o.label_limit, portfolio ? o.auto_backward_labels : -1)
               : dp::window_bound(in);
  res.stats["backward_labels"] = static_cast<double>(cb.labels());
  res.stats["completion_bound_complete"] = cb.complete() ? 1.0 : 0.0;
  res.stats["backward_time_s"] = clock.elapsed_s();

  // The bound before any pass: the best first step's potential.
  double bound = in.direct ? 0.0 : dp::kNone;
  for (int w = 0; w < in.n; ++w) {
    const auto uw = static_cast<std::size_t>(w);
    const double g = cb.at(w, std::max(in.first_arrival[uw], in.open[uw]));
    if (g != dp::kNone)
      bound = std::max(bound, in.reward[uw] + std::min(g - in.reward[uw], in.cap_total - in.res_cap[static_cast<std::size_t>(in.resource[uw])]));
  }
  if (inc.has) bound = std::max(bound, inc.value);
  res.stats["initial_bound"] = bound;

  dp::Memory mem = dp::initial_memory(in, o.ng_size);
  // Time-dependent rewards: value functions rarely dominate each other, so a
  // relaxation that may repeat visits grows too many labels; every resource
  // is critical from the first pass on (one pass, elementary labeling).
  if (in.time_dependent)
    for (int r = 0; r < in.resources; ++r) mem.add_everywhere(r);
  int zero = 0;
  for (int w = 0; w < in.n; ++w) zero += in.zero_cycle[static_cast<std::size_t>(w)];
  res.stats["zero_cycle_visits"] = zero;
  std::vector<char> added(static_cast<std::size_t>(in.resources), 0);
  int critical = 0;  // resources DSSR has added to the memory
  long long memberships = 0;
  long long nodes = 0, created = 0, dominated = 0, pruned = 0, peak = 0;
  int iterations = 0;
  Status status = Status::error;
  std::string message;
  // The labeling's node limit: the user's, or the handover point if that comes first.
  const bool labeling_first = o.algorithm != Algorithm::pulse && !(portfolio && backward && !cb.complete());
  const long long labeling_nodes =
      !portfolio ? opt.node_limit
                 : (opt.node_limit >= 0 ? std::min<long long>(opt.node_limit, o.auto_labels) : o.auto_labels);
  const dp::PassLimits lim{&clock, o.label_limit, labeling_nodes, &nodes};
  bool handover = portfolio && !labeling_first;
  while (labeling_first && bound != dp::kNone) {
    if (clock.expired()) {
      status = Status::time_limit;
      break;
    }
    const dp::PassResult pr = in.time_dependent ? dp::td_label_pass(in, cb, mem, inc, opt.relative_gap, lim)
                                                : dp::label_pass(in, cb, mem, inc, opt.relative_gap, lim);
    created += pr.created, dominated += pr.dominated, pruned += pr.pruned, peak = std::max(peak, pr.peak);
    if (pr.end != dp::PassEnd::done) {
      // The handover: the labeling's share or its store is used up, the user's limits are not.
      if (portfolio && (pr.end == dp::PassEnd::label_limit || pr.end == dp::PassEnd::node_limit) &&
          (opt.node_limit < 0 || nodes < opt.node_limit)) {
        handover = true;
        break;
      }
      status = pr.end == dp::PassEnd::time_limit ? Status::time_limit : Status::node_limit;
      if (pr.end == dp::PassEnd::label_limit)
        message = "label budget reached (label-limit " + std::to_string(o.label_limit) + ") in pass " +
                  std::to_string(iterations + 1);
      break;
    }
    ++iterations;
    // This pass's relaxation, less what could not beat the incumbent.
    const double threshold = dp::prune_threshold(inc, opt.relative_gap);
    const double pass_bound = std::max(threshold, pr.best_relaxed);
    res.stats["bound_iter_" + std::to_string(iterations)] = pass_bound;
    bound = std::min(bound, pass_bound);
    if (pr.best_relaxed <= threshold) {
      status = inc.has ? Status::optimal : Status::infeasible;
      break;
    }
    const std::vector<int> rep = dp::repeated_resources(in, pr.best_route);
    if (rep.empty()) {  // cannot happen: an elementary best route becomes the incumbent
      status = Status::error;
      message = "internal: the best route of a pass is elementary but not the incumbent";
      break;
    }
    const std::vector<int>& route = pr.best_route;
    for (std::size_t k = 0; k < (o.dssr_add == Add::all ? rep.size() : 1); ++k) {
      const int r = rep[k];
      if (!added[static_cast<std::size_t>(r)]) added[static_cast<std::size_t>(r)] = 1, ++critical;
      if (o.dssr_memory == Scope::route) {
        memberships += mem.add_everywhere(r);
        continue;
      }
      // Remembered between consecutive uses of r: the next pass refuses this cycle.
      int last = -1;
      for (int q = 0; q < static_cast<int>(route.size()); ++q) {
        if (in.resource[static_cast<std::size_t>(route[static_cast<std::size_t>(q)])] != r) continue;
        for (int m = last + 1; last >= 0 && m < q; ++m) memberships += mem.add(route[static_cast<std::size_t>(m)], r) ? 1 : 0;
        last = q;
      }
    }
    log(opt.log_level, LogLevel::info,
        "dp: pass " + std::to_string(iterations) + " bound " + std::to_string(pass_bound) + ", resources added " +
            std::to_string(critical));
  }
  if (portfolio) {
    res.stats["auto_handover"] = handover ? 1.0 : 0.0;
    res.stats["auto_labeling_time_s"] = clock.elapsed_s();
  }
  if ((o.algorithm == Algorithm::pulse || handover) && bound != dp::kNone) {
    const dp::PulseResult pr = dp::pulse_search(
        in, cb, inc, opt.relative_gap, {&clock, opt.node_limit, &nodes, o.pulse_bound_steps, o.pulse_bound_share,
                  o.pulse_entry_pulses, o.pulse_probe_ratio});
    status = pr.end == dp::PassEnd::done ? (inc.has ? Status::optimal : Status::infeasible)
             : pr.end == dp::PassEnd::time_limit ? Status::time_limit : Status::node_limit;
    if (pr.end != dp::PassEnd::done) bound = std::min(bound, pr.bound);
    res.stats["pulse_pruned_bound"] = static_cast<double>(pr.pruned_bound);
    res.stats["pulse_pruned_rollback"] = static_cast<double>(pr.pruned_rollback);
    res.stats["pulse_pruned_window"] = static_cast<double>(pr.pruned_window);
    res.stats["pulse_bounding_pulses"] = static_cast<double>(pr.bounding_pulses);
    res.stats["pulse_table_entries"] = pr.table_entries;
    res.stats["pulse_probes"] = static_cast<double>(pr.probes);
    res.stats["pulse_probe_pulses"] = static_cast<double>(pr.probe_pulses);
    res.stats["pulse_bounding_time_s"] = pr.bounding_time_s;
  }
  if (bound == dp::kNone) status = Status::infeasible;

  res.stats["labels_created"] = static_cast<double>(created);
  res.stats["labels_dominated"] = static_cast<double>(dominated);
  res.stats["labels_pruned"] = static_cast<double>(pruned);
  res.stats["labels_extended"] = static_cast<double>(nodes);
  res.stats["labels_peak"] = static_cast<double>(peak);
  res.stats["dssr_iterations"] = iterations;
  res.stats["critical_set_size"] = critical;
  res.stats["memory_added"] = static_cast<double>(memberships);
  res.stats["time_s"] = clock.elapsed_s();
  if (status == Status::infeasible && !inc.has)
    return [&] {
      Result r = no_schedule(name(), Status::infeasible, "no route from the start reaches the end within the interval");
      r.stats = std::move(res.stats);
      return r;
    }();
  res.status = status;
  res.message = message;
  if (status == Status::error) return res;
  if (inc.has) {
    res.schedule = inc.schedule;
    res.objective = evaluate_objectives(p, res.schedule);
    res.trajectory.emplace_back(clock.elapsed_s(), inc.value);
  }
  res.bound = status == Status::optimal ? inc.value : std::max(bound, inc.has ? inc.value : bound);
  res.bound_objective = obj;
  return res;
}

}  // namespace

std::unique_ptr<Solver> make_dp(const Collaborators& c) { return std::make_unique<DpSolver>(c); }

}  // namespace exsched
