// Section 5.2: the intervals of exploration as sub-problems.
#include "exsched/solvers/pipeline/gaps.hpp"

#include <algorithm>

#include "exsched/solvers/pipeline/earliest.hpp"
#include "exsched/solvers/pipeline/flexibility.hpp"

namespace exsched {

std::vector<Gap> gaps_between(const Problem& p, const std::vector<ScheduledVisit>& requests, std::size_t robot) {
  const Robot& rb = p.robots[robot];
  std::vector<Gap> out;
  Gap g{rb.start, rb.t_begin, rb.end, rb.t_end, robot};
  for (const ScheduledVisit& r : requests) {
    const Visit& v = p.visit(r.visit);
    g.to = v.from;
    g.t_end = r.start;
    out.push_back(g);
    g.from = v.to;
    g.t_begin = r.start + v.duration;
  }
  g.to = rb.end;
  g.t_end = rb.t_end;
  out.push_back(g);
  return out;
}

std::vector<Gap> team_gaps(const Problem& p, const std::vector<std::vector<ScheduledVisit>>& requests) {
  std::vector<Gap> out;
  for (std::size_t r = 0; r < requests.size(); ++r) {
    std::vector<Gap> g = gaps_between(p, requests[r], r);
    for (std::size_t k = 0; k < g.size(); ++k) g[k].index = k;
    out.insert(out.end(), g.begin(), g.end());
  }
  std::stable_sort(out.begin(), out.end(), [](const Gap& a, const Gap& b) {
    return a.t_begin != b.t_begin ? a.t_begin < b.t_begin : a.robot < b.robot;
  });
  return out;
}

UsedVisits::UsedVisits(const Problem& p) : visit(p.visits.size(), 0) {}

void UsedVisits::take(const Problem& p, VisitId v) {
  visit[idx(v)] = 1;
  if (p.visit(v).mutex >= 0) mutex.insert(p.visit(v).mutex);
}

GapProblem make_gap_problem(const Problem& p, const Gap& gap, const UsedVisits& used) {
  GapProblem g;
  Problem& s = g.problem;
  s.name = p.name + "/gap";
  s.sites = p.sites;
  s.travel = p.travel;  // shared, immutable
  Robot rb = p.robots[gap.robot];
  rb.start = gap.from;
  rb.end = gap.to;
  rb.t_begin = gap.t_begin;
  rb.t_end = gap.t_end;  // the request schedule guarantees t_begin + travel(from, to) <= t_end
  s.robots = {rb};
  s.objectives = {{ObjectiveKind::optional_reward, "exploration_reward"}};
  std::size_t offered = 0;
  for (const Visit& v : p.visits) offered += v.required ? 0 : 1;
  s.visits.reserve(offered);
  g.parent.reserve(offered);
  for (std::size_t i = 0; i < p.visits.size(); ++i) {
    const Visit& v = p.visits[i];
    if (v.required || used.visit[i] || (v.mutex >= 0 && used.mutex.count(v.mutex))) continue;
    const Time start = std::max(v.window_open, gap.t_begin + p.t(gap.from, v.from));
    if (start > v.window_close || start + v.duration + p.t(v.to, gap.to) > gap.t_end) continue;
    s.visits.push_back(v);
    g.parent.push_back(visit_id(i));
  }
  return g;
}

IntervalGaps interval_gaps(const Problem& p, const GapFill& fill) {
  IntervalGaps out;
  const RestrictedRequests rr = restrict_requests(p, FlexibilityParams{}, EarliestOptions{});
  if (rr.status != Status::optimal) {
    out.status = rr.status;
    out.message = "request restriction: " + rr.message;
    return out;
  }
  const EarliestResult er = schedule_earliest(p, rr.windows);
  if (er.route.empty()) {
    out.status = er.status == Status::optimal ? Status::error : er.status;
    out.message = "request scheduling: " + er.message;
    return out;
  }
  out.requests = er.route;
  out.robot = er.robot;
  out.gaps = team_gaps(p, routes_by_robot(er, p.robots.size()));
  UsedVisits used(p);
  for (const ScheduledVisit& sv : er.route) used.take(p, sv.visit);
  for (const Gap& g : out.gaps) {
    out.problems.push_back(make_gap_problem(p, g, used));
    if (fill)
      for (VisitId v : fill(out.problems.back())) used.take(p, v);
  }
  return out;
}

}  // namespace exsched
