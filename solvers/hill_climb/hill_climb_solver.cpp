// The `hill-climb` gap backend: Algorithm 1 behind the Solver interface.
#include <memory>

#include "exsched/solvers/backends.hpp"
#include "exsched/solvers/hill_climb/hill_climb.hpp"
#include "exsched/solvers/log.hpp"
#include "exsched/solvers/pipeline/objective.hpp"

namespace exsched {

namespace {

class HillClimbSolver final : public Solver {
 public:
  std::string name() const override { return "hill-climb"; }

  std::vector<OptionSpec> options() const override {
    using T = OptionSpec::Type;
    return {
        {"reward-at-start", T::boolean, "false",
         "score a task by its reward at its actual start instead of its gap average (Section 7)"},
        {"trace", T::boolean, "false", "log every step's marginal reward of every task at info level"},
    };
  }

  Support supports(const Problem& p) const override {
    if (p.has_required())
      return {false,
              "hill-climb is a gap backend: the problem has required visits (run it through the pipeline)"};
    return {};
  }

  Result solve(const Problem& p, const SolveOptions& opt) override {
    const Deadline deadline(opt.time_limit_s);
    Result res;
    res.backend = name();
    HillClimbOptions hc;
    bool trace = false;
    try {
      const auto specs = options();
      validate_params(name(), specs, opt.params);
      hc.reward_at_start = param_bool(specs, opt.params, "reward-at-start");
      trace = param_bool(specs, opt.params, "trace");
    } catch (const InputError& e) {
      return no_schedule(name(), Status::error, e.what(), deadline);
    }
    if (const Support s = supports(p); !s.ok) return no_schedule(name(), Status::unsupported, s.reason, deadline);
    std::vector<HillClimbStep> steps;
    HillClimbOutcome out = hill_climb(p, hc, trace ? &steps : nullptr, &deadline);
    for (std::size_t k = 0; k < steps.size(); ++k)
      log(opt.log_level, LogLevel::info, "hill-climb " + format_step(p, steps[k], static_cast<int>(k) + 1));
    res.status = out.timed_out ? Status::time_limit : Status::feasible;
    if (out.timed_out)
      res.message = "stopped by the time limit after " + std::to_string(out.steps) + " steps";
    res.stats["tasks"] = static_cast<double>(out.route.visits.size());
    res.stats["steps"] = out.steps;
    res.schedule.routes = {std::move(out.route)};
    res.objective = evaluate_objectives(p, res.schedule);
    res.wall_time_s = deadline.elapsed_s();
    // The anytime curve is one point: the objective hill-climbing raises (exploration reward).
    for (std::size_t i = 0; i < p.objectives.size(); ++i)
      if (p.objectives[i].kind == ObjectiveKind::optional_reward)
        res.trajectory.emplace_back(res.wall_time_s, res.objective[i]);
    return res;
  }
};

}  // namespace

std::unique_ptr<Solver> make_hill_climb() { return std::make_unique<HillClimbSolver>(); }

}  // namespace exsched
