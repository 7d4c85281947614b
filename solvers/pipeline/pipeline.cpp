// The Section 5 pipeline (Figure 1): restriction, request scheduling, gaps.
#include "exsched/solvers/pipeline/pipeline.hpp"

#include <optional>
#include <span>
#include <sstream>
#include <utility>

#include "exsched/solvers/log.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/gaps.hpp"
#include "exsched/solvers/objective.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched {

const OptionTable<RestrictionOptions>& restriction_table() {
  static const OptionTable<RestrictionOptions> built = [] {
    using O = RestrictionOptions;
    OptionTable<O> t;
    t.number("minlength", &O::minlength, 1e-6, 1e9,
             "minutes kept around a single best instant (Eq. 1); Eq. 2's unit of length")
        .number("flex-step", &O::flex_step, 1e-6, 1e9,
                "step by which the flexibility f of Eq. 2 is raised until the requests fit")
        .number("resolution", &O::resolution, 1e-6, 1e9, "grid step (minutes) of the Eq. 2 endpoint search");
    return t;
  }();
  return built;
}

FlexibilityParams flexibility_params(const RestrictionOptions& o) {
  FlexibilityParams fp;
  fp.restrict.minlength = o.minlength;
  fp.restrict.resolution = o.resolution;
  fp.flex_step = o.flex_step;
  return fp;
}

std::vector<RequestScheduler> request_schedulers(const Collaborators& c) {
  std::vector<RequestScheduler> out = {
      {"exact", "search over orders",
       [](const Problem& p, std::span<const TimedVisit> v, const EarliestOptions& o) {
         return schedule_earliest(p, v, o);
       }}};
  for (const RequestScheduler& r : c.request_schedulers)
    if (r.name != "exact") out.push_back(r);
  return out;
}

EarliestResult schedule_requests(const Problem& p, std::span<const TimedVisit> visits, const EarliestOptions& options,
                                 const std::vector<RequestScheduler>& schedulers, const std::string& name) {
  for (const RequestScheduler& r : schedulers)
    if (r.name == name) return r.run(p, visits, options);
  throw InputError("request-solver: unknown scheduler '" + name + "'");
}

std::uint64_t gap_seed(std::uint64_t seed, std::size_t gap) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(gap) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

struct PipelineOptions {
  RestrictionOptions restriction;
  std::string request_solver = "exact";
  std::string retime = "none";              // or a Retimer's name: a post-pass on every gap's tour
  std::string request_timing = "earliest";  // or a Retimer's name: requests timed for reward
};

// The retimers `c` offers, behind the value that means "do not retime".
std::vector<std::string> retime_values(const Collaborators& c, const std::string& off) {
  std::vector<std::string> v = {off};
  for (const Retimer& r : c.retimers) v.push_back(r.name);
  return v;
}

void add_stats(Result& res, const RetimeBatch& b, const std::string& prefix) {
  for (const auto& [k, v] : b.stats) res.stats[prefix + k] += v;
  for (const RetimeOutcome& o : b.routes) {
    for (const auto& [k, v] : o.stats) res.stats[prefix + k] += v;
    res.stats[prefix + "retime_replaced"] += o.replaced ? 1 : 0;
    res.stats[prefix + "retime_fell_back"] += o.fell_back ? 1 : 0;
    res.stats[prefix + "retime_gain"] += o.gain;
  }
}

class Pipeline final : public Solver {
 public:
  Pipeline(std::string name, std::unique_ptr<Solver> gap, const Collaborators& c)
      : name_(std::move(name)), gap_(std::move(gap)), schedulers_(request_schedulers(c)), retimers_(c.retimers) {
    own_.include(restriction_table(), &PipelineOptions::restriction);
    add_request_solver_option(own_, &PipelineOptions::request_solver, schedulers_);
    own_.text("request-timing", &PipelineOptions::request_timing, retime_values(c, "earliest"),
              "earliest: requests as early as possible in their restricted windows; ipopt: at the times "
              "that maximise their reward inside those windows, gaps formed around them (docs/timing.md)");
    if (gap_)
      own_.text("retime", &PipelineOptions::retime, retime_values(c, "none"),
                "post-pass on every gap's tour: none, or ipopt (order kept, start times that maximise the "
                "exploration reward, replaced only when the checker accepts; docs/timing.md)");
    specs_ = own_.specs();
    if (gap_)
      for (const auto& s : gap_->options()) specs_.push_back(s);
  }

  std::string name() const override { return name_; }
  const std::vector<OptionSpec>& options() const override { return specs_; }

  Support supports(const Problem& p) const override {
    if (gap_ && !p.has_required()) return gap_->supports(p);
    if (takes_whole(p)) return {};
    return {};
  }

 private:
  // A gap backend that supports a problem with required visits as it is
  // (dp on a TSPTW) gets it whole, without restriction or gaps.
  bool takes_whole(const Problem& p) const { return gap_ && p.has_required() && gap_->supports(p).ok; }

  Result solve_checked(const Problem& p, const SolveOptions& opt, const Deadline& deadline) override {
    // The options are the pipeline's own, then the gap backend's (validated together).
    Params own;
    SolveOptions gap_opt = opt;
    gap_opt.params.clear();
    gap_opt.incumbent.reset();
    for (const auto& [k, v] : opt.params) {
      bool mine = false;
      for (const auto& s : own_.specs()) mine = mine || s.name == k;
      (mine ? own : gap_opt.params)[k] = v;
    }
    const PipelineOptions po = own_.values(own);
    if (!p.has_required() || takes_whole(p)) return solve_single_gap(p, gap_opt, po, deadline);
    return solve_with_requests(p, opt, po, gap_opt, deadline);
  }

  // A problem without requests is one gap: the gap backend gets the problem itself.
  Result solve_single_gap(const Problem& p, SolveOptions gap_opt, const PipelineOptions& po,
                          const Deadline& deadline) const {
    Result r;
    if (gap_) {  // the same seed too: as if the gap backend were called directly
      gap_opt.time_limit_s = deadline.remaining_s();
      r = gap_->solve(p, gap_opt);
      // Each robot's route on its own: one robot's times do not constrain another's.
      if (const Retimer* rt = retimer(po.retime);
          rt && has_schedule(r) && retime_each_robot(*rt, p, r.schedule.routes, {}, deadline, r, "")) {
        r.objective = evaluate_objectives(p, r.schedule);
        if (r.status == Status::optimal) r.status = Status::feasible;  // the proof was for other times
        r.bound.reset();
      }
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

  Result solve_with_requests(const Problem& p, const SolveOptions& opt, const PipelineOptions& po,
                             SolveOptions gap_opt, const Deadline& deadline) const {
    Result res;
    const EarliestOptions search{opt.node_limit, &deadline, false};
    // Step 1 (Eqs. 1-2): restricted windows jointly feasible, with the final f.
    const RestrictedRequests rr = restrict_requests(p, flexibility_params(po.restriction), search);
    res.stats["f"] = rr.f;
    res.stats["f_values_tried"] = rr.f_values_tried;
    if (rr.status != Status::optimal) {
      res.status = rr.status;
      res.message = "request restriction: " + rr.message;
      return res;
    }
    // Step 2: the requests as early as possible inside the restricted windows
    // (a team: each by one robot, chosen by the scheduler).
    EarliestResult er = schedule_requests(p, rr.windows, search, schedulers_, po.request_solver);
    std::vector<std::vector<ScheduledVisit>> requests = routes_by_robot(er, p.robots.size());
    // ... or, in the same order, at the times that maximise their reward there
    // (per robot, each robot's requests as that robot's route).
    if (const Retimer* rt = retimer(po.request_timing); rt && !er.route.empty()) {
      std::vector<Route> routes;
      routes.reserve(requests.size());
      for (const std::vector<ScheduledVisit>& visits : requests) routes.push_back(Route{visits});
      if (retime_each_robot(*rt, p, routes, rr.windows, deadline, res, "request_"))
        for (std::size_t r = 0; r < requests.size(); ++r) requests[r] = std::move(routes[r].visits);
    }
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
      for (std::size_t r = 0; r < requests.size(); ++r)
        for (const auto& sv : requests[r]) {
          os << ' ' << p.visit(sv.visit).name << '@' << sv.start;
          if (p.robots.size() > 1) os << " by " << p.robots[r].name;
        }
      log(opt.log_level, LogLevel::info, os.str());
    }

    // Step 3 (Section 5.2): every robot's gaps around its own requests, in the
    // order they begin; visits and mutex groups used by a request or an
    // earlier gap are not offered again.
    const std::vector<Gap> gaps = team_gaps(p, requests);
    UsedVisits used(p);
    for (const auto& sv : er.route) used.take(p, sv.visit);
    // tasks[r][k]: what robot r does in its gap k (before its request k).
    std::vector<std::vector<std::vector<ScheduledVisit>>> tasks_in(requests.size());
    for (std::size_t r = 0; r < requests.size(); ++r) tasks_in[r].resize(requests[r].size() + 1);
    // Each gap's tour: its gap, its problem and the tour (retimed after the
    // last gap, all in one retimer call: a tour's times change neither the
    // visits it uses nor the later gaps).
    struct Tour {
      std::size_t gap;
      GapProblem gp;
      Route route;
      bool alone;  // the backend returned one route (the only case retimed)
    };
    std::vector<Tour> tours;
    double tasks = 0;
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      double gap_tasks = 0;
      if (gap_ && deadline.expired()) {
        res.status = Status::time_limit;
        res.message = "time limit reached before gap " + std::to_string(k);
      } else if (gap_) {
        GapProblem gp = make_gap_problem(p, gaps[k], used);
        if (!gp.problem.visits.empty()) {
          gap_opt.seed = gap_seed(opt.seed, k);
          gap_opt.time_limit_s = deadline.remaining_s() / static_cast<double>(gaps.size() - k);
          Result g = gap_->solve(gp.problem, gap_opt);
          if (has_schedule(g) && !g.schedule.routes.empty()) {
            for (const ScheduledVisit& sv : g.schedule.routes[0].visits) {
              used.take(p, gp.parent[idx(sv.visit)]);
              ++gap_tasks;
            }
            tours.push_back({k, std::move(gp), std::move(g.schedule.routes[0]), g.schedule.routes.size() == 1});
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
    }
    if (const Retimer* rt = retimer(po.retime)) {
      std::vector<RetimeJob> jobs;
      std::vector<Tour*> of;
      for (Tour& t : tours)
        if (t.alone) jobs.push_back({&t.gp.problem, &t.route, {}}), of.push_back(&t);
      if (!jobs.empty()) {
        RetimeBatch b = rt->run(jobs, &deadline);
        add_stats(res, b, "");
        for (std::size_t j = 0; j < jobs.size(); ++j)
          if (b.routes[j].replaced) of[j]->route = std::move(b.routes[j].route);
      }
    }
    for (const Tour& t : tours)
      for (const ScheduledVisit& sv : t.route.visits)
        tasks_in[gaps[t.gap].robot][gaps[t.gap].index].push_back({t.gp.parent[idx(sv.visit)], sv.start});
    res.stats["gaps"] = static_cast<double>(gaps.size());
    res.stats["tasks"] = tasks;
    res.schedule.routes.assign(requests.size(), Route{});
    for (std::size_t r = 0; r < requests.size(); ++r) {
      Route& route = res.schedule.routes[r];
      for (std::size_t k = 0; k < tasks_in[r].size(); ++k) {
        route.visits.insert(route.visits.end(), tasks_in[r][k].begin(), tasks_in[r][k].end());
        if (k < requests[r].size()) route.visits.push_back(requests[r][k]);
      }
    }
    res.objective = evaluate_objectives(p, res.schedule);
    return res;
  }

  // Robot r of a team alone (for the one-robot retimer).
  static Problem solo(const Problem& p, std::size_t r) {
    Problem q = p;
    q.robots = {p.robots[r]};
    return q;
  }

  // Retimes every robot's route of `routes` in one call of `rt`, each on
  // its own (a team's robot r alone: one robot's times do not constrain
  // another's; a team's empty routes are left out), `windows` overriding
  // the visits' own. Adds the stats to `res` under `prefix` and writes the
  // replaced routes back; true when any was replaced.
  static bool retime_each_robot(const Retimer& rt, const Problem& p, std::vector<Route>& routes,
                                std::span<const TimedVisit> windows, const Deadline& deadline, Result& res,
                                const std::string& prefix) {
    std::vector<Problem> solos;
    solos.reserve(routes.size());  // the jobs point into it
    std::vector<RetimeJob> jobs;
    std::vector<std::size_t> robot;
    for (std::size_t r = 0; r < routes.size(); ++r) {
      if (p.robots.size() > 1 && routes[r].visits.empty()) continue;
      const Problem* q = &p;
      if (p.robots.size() > 1) q = &solos.emplace_back(solo(p, r));
      jobs.push_back({q, &routes[r], windows});
      robot.push_back(r);
    }
    RetimeBatch b = rt.run(jobs, &deadline);
    add_stats(res, b, prefix);
    bool replaced = false;
    for (std::size_t j = 0; j < jobs.size(); ++j)
      if (b.routes[j].replaced) {
        routes[robot[j]] = std::move(b.routes[j].route);
        replaced = true;
      }
    return replaced;
  }

  const Retimer* retimer(const std::string& name) const {
    for (const Retimer& r : retimers_)
      if (r.name == name) return &r;
    return nullptr;
  }

  std::string name_;
  std::unique_ptr<Solver> gap_;
  std::vector<RequestScheduler> schedulers_;
  std::vector<Retimer> retimers_;
  OptionTable<PipelineOptions> own_;
  std::vector<OptionSpec> specs_;
};

}  // namespace

std::unique_ptr<Solver> make_pipeline(const std::string& name, std::unique_ptr<Solver> gap, const Collaborators& c) {
  return std::make_unique<Pipeline>(name, std::move(gap), c);
}

}  // namespace exsched
