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

void add_stats(RetimeOutcome& out, const RouteTimingResult& r) {
  out.stats["retime_runs"] = r.runs;
  out.stats["retime_failures"] = r.failures;
  out.stats["retime_iterations"] = static_cast<double>(r.iterations);
}

}  // namespace

RetimeOutcome retime_route(const Problem& p, const Route& route, std::span<const TimedVisit> windows,
                           const RetimeSettings& settings, const Deadline* deadline) {
  RetimeOutcome out;
  out.route = route;
  const auto counts = counted_by(p);
  if (!counts) {
    out.message = "retime: the first objective is not a reward";
    return out;
  }
  if (p.robots.size() != 1 || route.visits.empty()) {
    out.message = route.visits.empty() ? "retime: empty route" : "retime: one robot only";
    return out;
  }
  if (deadline && deadline->expired()) {
    out.message = "retime: time limit reached";
    return out;
  }
  const Robot& robot = p.robots[0];
  const std::size_t n = route.visits.size();
  std::vector<PiecewiseCurve> curves;
  curves.reserve(n);
  std::vector<TimedStep> steps(n);
  std::vector<Time> given(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Visit& v = p.visit(route.visits[i].visit);
    TimedStep& s = steps[i];
    s.lo = v.window_open;
    s.hi = v.window_close;
    for (const TimedVisit& w : windows)
      if (w.visit == route.visits[i].visit) s.lo = w.open, s.hi = w.close;
    if (i == 0) s.lo = std::max(s.lo, robot.t_begin + p.t(robot.start, v.from));
    if (i + 1 == n) s.hi = std::min(s.hi, robot.t_end - v.duration - p.t(v.to, robot.end));
    else s.sep = v.duration + p.t(v.to, p.visit(route.visits[i + 1].visit).from);
    if ((*counts)(v)) s.reward = &curves.emplace_back(v.reward, settings.smoothing);
    given[i] = route.visits[i].start;
  }
  RouteTimingOptions o = settings.timing;
  if (deadline) o.max_cpu_s = std::min(o.max_cpu_s, deadline->remaining_s() / 4.0);
  const RouteTimingResult r = time_route(steps, given, o);
  add_stats(out, r);
  out.fell_back = r.fell_back;
  out.message = r.message.empty() ? "" : "retime: " + r.message;
  if (!r.improved) return out;

  Route timed = route;
  for (std::size_t i = 0; i < n; ++i) timed.visits[i].start = r.starts[i];
  const CheckReport before = check(p, Schedule{{route}});
  const CheckReport after = check(p, Schedule{{timed}});
  if (!after.valid()) {
    out.message = "retime: the checker rejected the new times (" + after.violations.front().message + ")";
    out.stats["retime_rejected"] = 1;
    return out;
  }
  if (before.objective.empty() || after.objective.front() <= before.objective.front()) return out;
  out.gain = after.objective.front() - before.objective.front();
  out.route = std::move(timed);
  out.replaced = true;
  return out;
}

Retimer ipopt_retimer() {
  return {"ipopt",
          "Ipopt (C++ TNLP) from several starts: start times maximising the reward, order kept (docs/timing.md)",
          [](const Problem& p, const Route& r, std::span<const TimedVisit> w, const Deadline* d) {
            return retime_route(p, r, w, RetimeSettings{}, d);
          }};
}

}  // namespace exsched::timing
