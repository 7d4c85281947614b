// The `hill-climb` gap backend: Algorithm 1 behind the Solver interface.
#include <memory>

#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/hill_climb/hill_climb.hpp"
#include "exsched/solvers/log.hpp"
#include "exsched/solvers/objective.hpp"

namespace exsched {

namespace {

struct HillClimbBackendOptions {
  HillClimbOptions search;
  bool trace = false;
};

class HillClimbSolver final : public Backend<HillClimbBackendOptions> {
 public:
  std::string name() const override { return "hill-climb"; }

  Support supports(const Problem& p) const override {
    if (p.has_required())
      return {false,
              "hill-climb is a gap backend: the problem has required visits (run it through the pipeline)"};
    for (const Objective& o : p.objectives) {
      if (o.kind == ObjectiveKind::optional_reward || o.kind == ObjectiveKind::total_reward) return {};
      if (o.kind == ObjectiveKind::travel_time)
        return {false, "objective '" + o.name + "' minimises travel before any reward"};
    }
    return {false, "no reward objective (optional_reward or total_reward) to maximise"};
  }

 protected:
  const OptionTable<HillClimbBackendOptions>& table() const override {
    static const OptionTable<HillClimbBackendOptions> built = [] {
      OptionTable<HillClimbOptions> search;
      search.flag("reward-at-start", &HillClimbOptions::reward_at_start,
                  "score a task by its reward at its actual start instead of its gap average (Section 7)");
      OptionTable<HillClimbBackendOptions> t;
      t.include(search, &HillClimbBackendOptions::search)
          .flag("trace", &HillClimbBackendOptions::trace, "log every step's marginal reward of every task at info level");
      return t;
    }();
    return built;
  }

  Result do_solve(const Problem& p, const SolveOptions& opt, const HillClimbBackendOptions& o,
                  const Deadline& deadline) override {
    Result res;
    std::vector<HillClimbStep> steps;
    HillClimbOutcome out = hill_climb(p, o.search, o.trace ? &steps : nullptr, &deadline);
    for (std::size_t k = 0; k < steps.size(); ++k)
      log(opt.log_level, LogLevel::info, "hill-climb " + format_step(p, steps[k], static_cast<int>(k) + 1));
    res.status = out.timed_out ? Status::time_limit : Status::feasible;
    if (out.timed_out)
      res.message = "stopped by the time limit after " + std::to_string(out.steps) + " steps";
    double tasks = 0;
    for (const Route& r : out.routes) tasks += static_cast<double>(r.visits.size());
    res.stats["tasks"] = tasks;
    res.stats["steps"] = out.steps;
    res.schedule.routes = std::move(out.routes);
    res.objective = evaluate_objectives(p, res.schedule);
    // The anytime curve is one point: the objective hill-climbing raises (exploration reward).
    const double t = deadline.elapsed_s();
    for (std::size_t i = 0; i < p.objectives.size(); ++i)
      if (p.objectives[i].kind == ObjectiveKind::optional_reward) res.trajectory.emplace_back(t, res.objective[i]);
    return res;
  }
};

}  // namespace

std::unique_ptr<Solver> make_hill_climb(const Collaborators&) { return std::make_unique<HillClimbSolver>(); }

}  // namespace exsched
