// The Section 5 pipeline (Figure 1): restriction, request scheduling, gaps.
#include "exsched/solvers/pipeline/pipeline.hpp"

#include <optional>
#include <sstream>
#include <utility>

#include "exsched/mip/request_scheduler.hpp"
#include "exsched/solvers/backends.hpp"
#include "exsched/solvers/log.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/pipeline/objective.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

std::vector<OptionSpec> restriction_option_specs() {
  using T = OptionSpec::Type;
  return {
      {"minlength", T::real, "2", "minutes kept around a single best instant (Eq. 1); Eq. 2's unit of length",
       1e-6, 1e9},
      {"flex-step", T::real, "0.1",
       "step by which the flexibility f of Eq. 2 is raised until the requests fit", 1e-6, 1e9},
      {"resolution", T::real, "0.25", "grid step (minutes) of the Eq. 2 endpoint search", 1e-6, 1e9},
  };
}

namespace {
// The request schedulers of --request-solver, by option value.
struct RequestSolver {
  const char* name;
  std::optional<MipEngine> mip;  // none: the exact order search
};
constexpr RequestSolver kRequestSolvers[] = {
    {"exact", std::nullopt}, {"mip", MipEngine::ours}, {"cbc", MipEngine::cbc}, {"glpk", MipEngine::glpk}};
}  // namespace

OptionSpec request_solver_option_spec() {
  std::vector<std::string> names;
  for (const RequestSolver& r : kRequestSolvers) names.emplace_back(r.name);
  return OptionSpec::one_of("request-solver", "exact",
                            "how requests are scheduled as early as possible: exact (search over orders), mip "
                            "(the request MIP by our branch-and-bound), cbc or glpk (the same MIP by CBC or GLPK)",
                            std::move(names));
}

std::vector<OptionSpec> pipeline_option_specs() {
  auto specs = restriction_option_specs();
  specs.push_back(request_solver_option_spec());
  return specs;
}

FlexibilityParams flexibility_params(const Params& params) {
  const auto specs = restriction_option_specs();
  FlexibilityParams fp;
  fp.restrict.minlength = param_real(specs, params, "minlength");
  fp.restrict.resolution = param_real(specs, params, "resolution");
  fp.flex_step = param_real(specs, params, "flex-step");
  return fp;
}

EarliestResult schedule_requests(const Problem& p, std::span<const TimedVisit> visits,
                                 const EarliestOptions& options, const Params& params) {
  const std::string which = param_text({request_solver_option_spec()}, params, "request-solver");
  for (const RequestSolver& r : kRequestSolvers)
    if (which == r.name && r.mip) return schedule_earliest_mip(p, visits, options, *r.mip);
  // "exact", the default (validate_params has rejected anything else)
  return schedule_earliest(p, visits, options);
}

std::uint64_t gap_seed(std::uint64_t seed, std::size_t gap) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(gap) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

class Pipeline final : public Solver {
 public:
  Pipeline(std::string name, std::unique_ptr<Solver> gap) : name_(std::move(name)), gap_(std::move(gap)) {}

  std::string name() const override { return name_; }

  std::vector<OptionSpec> options() const override {
    auto specs = pipeline_option_specs();
    if (gap_)
      for (auto& s : gap_->options()) specs.push_back(s);
    return specs;
  }

  Support supports(const Problem& p) const override {
    if (gap_ && !p.has_required()) return gap_->supports(p);
    return {};
  }

  Result solve(const Problem& p, const SolveOptions& opt) override {
    const Deadline deadline(opt.time_limit_s);
    Result res;
    res.backend = name_;
    SolveOptions gap_opt = opt;
    gap_opt.params.clear();
    gap_opt.incumbent.reset();
    try {
      validate_params(name_, options(), opt.params);
      if (gap_) {
        const auto own = gap_->options();
        for (const auto& [k, v] : opt.params)
          for (const auto& s : own)
            if (s.name == k) gap_opt.params[k] = v;
      }
    } catch (const InputError& e) {
      return no_schedule(name_, Status::error, e.what(), deadline);
    }
    if (!p.has_required())
      res = solve_single_gap(p, gap_opt, deadline);
    else
      res = solve_with_requests(p, opt, gap_opt, deadline);
    res.backend = name_;
    res.wall_time_s = deadline.elapsed_s();
    return res;
  }

 private:
  // A problem without requests is one gap: the gap backend gets the problem itself.
  Result solve_single_gap(const Problem& p, SolveOptions gap_opt, const Deadline& deadline) const {
    Result r;
    if (gap_) {  // the same seed too: as if the gap backend were called directly
      gap_opt.time_limit_s = deadline.remaining_s();
      r = gap_->solve(p, gap_opt);
    } else {
      r.status = Status::feasible;
      r.schedule.routes.assign(p.robots.size(), Route{});
      r.objective = evaluate_objectives(p, r.schedule);
    }
    r.stats["gaps"] = 1;
    r.stats["f"] = 0;
    r.stats["request_orders_explored"] = 0;
    r.stats["gap0_tasks"] = has_schedule(r) && !r.schedule.routes.empty()
                                ? static_cast<double>(r.schedule.routes[0].visits.size())
                                : 0.0;
    return r;
  }

  Result solve_with_requests(const Problem& p, const SolveOptions& opt, SolveOptions gap_opt,
                             const Deadline& deadline) const {
    Result res;
    const EarliestOptions search{opt.node_limit, &deadline, false};
    // Step 1 (Eqs. 1-2): restricted windows jointly feasible, with the final f.
    const RestrictedRequests rr = restrict_requests(p, flexibility_params(opt.params), search);
    res.stats["f"] = rr.f;
    res.stats["f_values_tried"] = rr.f_values_tried;
    if (rr.status != Status::optimal) {
      res.status = rr.status;
      res.message = "request restriction: " + rr.message;
      return res;
    }
    // Step 2: the requests as early as possible inside the restricted windows.
    const EarliestResult er = schedule_requests(p, rr.windows, search, opt.params);
    res.stats["request_orders_explored"] = static_cast<double>(er.orders);
    res.stats["request_nodes"] = static_cast<double>(er.nodes + rr.nodes);
    if (er.route.empty()) {
      res.status = er.status == Status::optimal ? Status::error : er.status;
      res.message = "request scheduling: " + er.message;
      return res;
    }
    res.status = er.status == Status::optimal ? Status::feasible : er.status;
    if (er.status != Status::optimal) res.message = "request scheduling: " + er.message;
    if (static_cast<int>(opt.log_level) >= static_cast<int>(LogLevel::info)) {
      std::ostringstream os;
      os << name_ << ": f = " << rr.f << ", requests at";
      for (const auto& sv : er.route) os << ' ' << p.visit(sv.visit).name << '@' << sv.start;
      log(opt.log_level, LogLevel::info, os.str());
    }

    // Step 3 (Section 5.2): every gap in time order; visits and mutex groups
    // used by a request or an earlier gap are not offered again.
    const std::vector<Gap> gaps = gaps_between(p, er.route);
    UsedVisits used(p);
    for (const auto& sv : er.route) used.take(p, sv.visit);
    Route route;
    double tasks = 0;
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      double gap_tasks = 0;
      if (gap_ && deadline.expired()) {
        res.status = Status::time_limit;
        res.message = "time limit reached before gap " + std::to_string(k);
      } else if (gap_) {
        const GapProblem gp = make_gap_problem(p, gaps[k], used);
        if (!gp.problem.visits.empty()) {
          gap_opt.seed = gap_seed(opt.seed, k);
          gap_opt.time_limit_s = deadline.remaining_s() / static_cast<double>(gaps.size() - k);
          const Result g = gap_->solve(gp.problem, gap_opt);
          if (has_schedule(g) && !g.schedule.routes.empty()) {
            for (const ScheduledVisit& sv : g.schedule.routes[0].visits) {
              const VisitId parent = gp.parent[idx(sv.visit)];
              route.visits.push_back({parent, sv.start});
              used.take(p, parent);
              ++gap_tasks;
            }
            if ((g.status == Status::time_limit || g.status == Status::node_limit) &&
                res.status == Status::feasible)
              res.status = g.status;
          } else {
            res.message += (res.message.empty() ? "" : "; ") + std::string("gap ") + std::to_string(k) +
                           ": " + to_string(g.status) + " " + g.message;
          }
        }
      }
      res.stats["gap" + std::to_string(k) + "_tasks"] = gap_tasks;
      tasks += gap_tasks;
      if (k < er.route.size()) route.visits.push_back(er.route[k]);
    }
    res.stats["gaps"] = static_cast<double>(gaps.size());
    res.stats["tasks"] = tasks;
    res.schedule.routes = {std::move(route)};
    res.objective = evaluate_objectives(p, res.schedule);
    return res;
  }

  std::string name_;
  std::unique_ptr<Solver> gap_;
};

}  // namespace

std::unique_ptr<Solver> make_pipeline(const std::string& name, std::unique_ptr<Solver> gap) {
  return std::make_unique<Pipeline>(name, std::move(gap));
}

}  // namespace exsched
