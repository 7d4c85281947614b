// A Problem's route as route timing steps, and the checker's word on the result.
#include "exsched/solvers/timing/retime.hpp"

#include <algorithm>
#include <optional>

#include "exsched/problem/check.hpp"

namespace exsched::timing {

namespace {

std::optional<bool (*)(const Visit&)> counted_by(const Problem& p) {
  if (p.objectives.empty()) return std::nullopt;
  switch (p.objectives.front().kind) {
    case ObjectiveKind::optional_reward: return [](const Visit& v) { return !v.required; };
    case ObjectiveKind::required_reward: return [](const Visit& v) { return v.required; };
    case ObjectiveKind::total_reward: return [](const Visit&) { return true; };
    default: return std::nullopt;
  }
}

// One job as route timing steps (the curves the steps point to are its own).
struct Built {
  std::vector<PiecewiseCurve> curves;
  std::vector<TimedStep> steps;
  std::vector<Time> given;
  std::string skip;  // why the route is not timed (empty: it is)
};

Built build(const RetimeJob& job, const RetimeSettings& settings, const Deadline* deadline) {
  Built b;
  const Problem& p = *job.problem;
  const Route& route = *job.route;
  const auto counts = counted_by(p);
  if (!counts) {
    b.skip = "retime: the first objective is not a reward";
    return b;
  }
  if (p.robots.size() != 1 || route.visits.empty()) {
    b.skip = route.visits.empty() ? "retime: empty route" : "retime: one robot only";
    return b;
  }
  if (deadline && deadline->expired()) {
    b.skip = "retime: time limit reached";
    return b;
  }
  const Robot& robot = p.robots[0];
  const std::size_t n = route.visits.size();
  b.curves.reserve(n);  // the steps point into it
  b.steps.resize(n);
  b.given.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Visit& v = p.visit(route.visits[i].visit);
    TimedStep& s = b.steps[i];
    s.lo = v.window_open;
    s.hi = v.window_close;
    for (const TimedVisit& w : job.windows)
      if (w.visit == route.visits[i].visit) s.lo = w.open, s.hi = w.close;
    if (i == 0) s.lo = std::max(s.lo, robot.t_begin + p.t(robot.start, v.from));
    if (i + 1 == n) s.hi = std::min(s.hi, robot.t_end - v.duration - p.t(v.to, robot.end));
    else s.sep = v.duration + p.t(v.to, p.visit(route.visits[i + 1].visit).from);
    if ((*counts)(v)) s.reward = &b.curves.emplace_back(v.reward, settings.smoothing);
    b.given[i] = route.visits[i].start;
  }
  return b;
}

// The timed route replaces the given one only when the checker accepts it
// and its first objective is strictly higher.
void apply(const Problem& p, const RouteTimingResult& r, RetimeOutcome& out) {
  out.stats["retime_starts"] = r.starts_solved;
  out.stats["retime_failures"] = r.failures;
  out.fell_back = r.fell_back;
  out.message = r.message.empty() ? "" : "retime: " + r.message;
  if (!r.improved) return;
  Route timed = out.route;
  for (std::size_t i = 0; i < timed.visits.size(); ++i) timed.visits[i].start = r.starts[i];
  const CheckReport before = check(p, Schedule{{out.route}});
  const CheckReport after = check(p, Schedule{{timed}});
  if (!after.valid()) {
    out.message = "retime: the checker rejected the new times (" + after.violations.front().message + ")";
    out.stats["retime_rejected"] = 1;
    return;
  }
  if (before.objective.empty() || after.objective.front() <= before.objective.front()) return;
  out.gain = after.objective.front() - before.objective.front();
  out.route = std::move(timed);
  out.replaced = true;
}

}  // namespace

RetimeBatch retime_routes(std::span<const RetimeJob> jobs, const RetimeSettings& settings,
                          const Deadline* deadline) {
  std::vector<Built> built;
  built.reserve(jobs.size());
  std::vector<RouteTimingJob> timed;
  std::vector<std::size_t> of;  // timed[k] is jobs[of[k]]
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    built.push_back(build(jobs[k], settings, deadline));
    if (built.back().skip.empty()) {
      timed.push_back({built.back().steps, built.back().given});
      of.push_back(k);
    }
  }
  RetimeBatch out;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    out.routes.emplace_back().route = *jobs[k].route;
    out.routes.back().message = built[k].skip;
  }
  RouteTimingOptions o = settings.timing;
  if (deadline) o.max_cpu_s = std::min(o.max_cpu_s, deadline->remaining_s() / 4.0);
  const RouteTimingBatch r = time_routes(timed, o);
  out.stats["retime_runs"] = r.solves;
  out.stats["retime_iterations"] = static_cast<double>(r.iterations);
  for (std::size_t k = 0; k < timed.size(); ++k) apply(*jobs[of[k]].problem, r.routes[k], out.routes[of[k]]);
  return out;
}

RetimeOutcome retime_route(const Problem& p, const Route& route, std::span<const TimedVisit> windows,
                           const RetimeSettings& settings, const Deadline* deadline) {
  const RetimeJob job{&p, &route, windows};
  RetimeBatch b = retime_routes(std::span(&job, 1), settings, deadline);
  RetimeOutcome out = std::move(b.routes.front());
  for (const auto& [k, v] : b.stats) out.stats[k] += v;
  return out;
}

Retimer ipopt_retimer() {
  return {"ipopt",
          "Ipopt (C++ TNLP) from several starts: start times maximising the reward, order kept (docs/timing.md)",
          [](std::span<const RetimeJob> jobs, const Deadline* d) { return retime_routes(jobs, RetimeSettings{}, d); }};
}

}  // namespace exsched::timing
