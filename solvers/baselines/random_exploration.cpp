// Random exploration (Section 6.2), a whole-problem baseline.
#include "exsched/solvers/baselines/random_exploration.hpp"

#include <algorithm>
#include <set>

#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"
#include "exsched/solvers/objective.hpp"
#include "exsched/solvers/pipeline/pipeline.hpp"

namespace exsched {

std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n) {
  if (n <= 1) return 0;
  // Reject the top partial block so that every residue is equally likely.
  const std::uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % n;
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return x % n;
}

std::vector<VisitId> draw_random_tasks(const Problem& p, std::mt19937_64& rng, int min_tasks, int max_tasks) {
  const auto span = static_cast<std::uint64_t>(std::max(0, max_tasks - min_tasks) + 1);
  const auto k = static_cast<std::size_t>(min_tasks) + uniform_below(rng, span);
  std::set<int> groups;
  std::vector<VisitId> pool;
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    if (v.required) {
      if (v.mutex >= 0) groups.insert(v.mutex);
      continue;
    }
    for (const Robot& rb : p.robots) {  // fits some robot's interval on its own
      const Time start = std::max(v.window_open, rb.t_begin + p.t(rb.start, v.from));
      if (start <= v.window_close && start + v.duration + p.t(v.to, rb.end) <= rb.t_end) {
        pool.push_back(visit_id(i));
        break;
      }
    }
  }
  for (std::size_t i = pool.size(); i > 1; --i) std::swap(pool[i - 1], pool[uniform_below(rng, i)]);
  std::vector<VisitId> out;
  for (VisitId v : pool) {
    if (out.size() >= k) break;
    const int g = p.visit(v).mutex;
    if (g >= 0 && !groups.insert(g).second) continue;
    out.push_back(v);
  }
  return out;
}

namespace {

struct RandomOptions {
  RestrictionOptions restriction;
  int min_tasks = 4;  // Section 6.2: 4 to 7 tasks
  int max_tasks = 7;
  std::string request_solver = "exact";
};

class RandomExploration final : public Backend<RandomOptions> {
 public:
  explicit RandomExploration(const Collaborators& c) : schedulers_(request_schedulers(c)) {
    using O = RandomOptions;
    table_.include(restriction_table(), &O::restriction)
        .number("min-tasks", &O::min_tasks, 0, 1000, "fewest exploration tasks drawn (Section 6.2: 4)")
        .number("max-tasks", &O::max_tasks, 0, 1000, "most exploration tasks drawn (Section 6.2: 7)");
    add_request_solver_option(table_, &O::request_solver, schedulers_);
  }

  std::string name() const override { return "random"; }

 protected:
  const OptionTable<RandomOptions>& table() const override { return table_; }

  Result do_solve(const Problem& p, const SolveOptions& opt, const RandomOptions& o, const Deadline& deadline) override {
    Result res;
    if (o.max_tasks < o.min_tasks)
      throw InputError("backend 'random': option 'max-tasks': " + std::to_string(o.max_tasks) + " < min-tasks " +
                       std::to_string(o.min_tasks));
    const FlexibilityParams fp = flexibility_params(o.restriction);
    const int min_tasks = o.min_tasks, max_tasks = o.max_tasks;
    EarliestOptions search{opt.node_limit, &deadline, false};
    const RestrictedRequests rr = restrict_requests(p, fp, search);
    res.stats["f"] = rr.f;
    if (rr.status != Status::optimal) {
      res.status = rr.status;
      res.message = "request restriction: " + rr.message;
      return res;
    }
    std::mt19937_64 rng(opt.seed);
    const std::vector<VisitId> tasks = draw_random_tasks(p, rng, min_tasks, max_tasks);
    res.stats["tasks_drawn"] = static_cast<double>(tasks.size());

    // Requests in their restricted windows, tasks in their own windows within
    // the interval of operation, all as early as possible together. Half of
    // the remaining time at most, so that the requests-only fallback has the rest.
    // A team: the k tasks are shared out by the same search, which gives each
    // task and request to one robot (the robots' intervals' hull bounds the windows).
    std::vector<TimedVisit> all = rr.windows;
    Time t_begin = kInfTime, t_end = -kInfTime;
    for (const Robot& rb : p.robots) t_begin = std::min(t_begin, rb.t_begin), t_end = std::max(t_end, rb.t_end);
    for (VisitId v : tasks)
      all.push_back({v, std::max(p.visit(v).window_open, t_begin), std::min(p.visit(v).window_close, t_end)});
    const Deadline half(deadline.remaining_s() / 2.0);
    search.deadline = &half;
    EarliestResult er = schedule_requests(p, all, search, schedulers_, o.request_solver);
    res.stats["nodes"] = static_cast<double>(er.nodes + rr.nodes);
    bool with_tasks = !er.route.empty();
    if (!with_tasks) {
      search.deadline = &deadline;
      er = schedule_requests(p, rr.windows, search, schedulers_, o.request_solver);
      res.stats["nodes"] += static_cast<double>(er.nodes);
    }
    res.stats["tasks"] = with_tasks ? static_cast<double>(tasks.size()) : 0.0;
    if (er.route.empty() && !rr.windows.empty()) {
      res.status = er.status == Status::optimal ? Status::error : er.status;
      res.message = "request scheduling: " + er.message;
    } else {
      res.status =
          er.status == Status::optimal || er.status == Status::feasible ? Status::feasible : er.status;
      if (!with_tasks) res.message = "the drawn tasks did not fit; requests only";
      for (std::vector<ScheduledVisit>& r : routes_by_robot(er, p.robots.size()))
        res.schedule.routes.push_back(Route{std::move(r)});
      res.objective = evaluate_objectives(p, res.schedule);
    }
    return res;
  }

 private:
  std::vector<RequestScheduler> schedulers_;
  OptionTable<RandomOptions> table_;
};

}  // namespace

std::unique_ptr<Solver> make_random_exploration(const Collaborators& c) {
  return std::make_unique<RandomExploration>(c);
}

}  // namespace exsched
