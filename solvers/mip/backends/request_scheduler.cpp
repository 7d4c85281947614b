#include "exsched/mip/request_scheduler.hpp"

#include <cmath>

#include "exsched/mip/branch_and_bound.hpp"
#include "exsched/mip/request_model.hpp"
#include "exsched/solvers/pipeline/earliest.hpp"

namespace exsched {

mip::MipResult solve_with_engine(const mip::MipModel& model, MipEngine engine,
                                 const mip::ReferenceOptions& options) {
  switch (engine) {
    case MipEngine::cbc: return mip::cbc_solve_mip(model, options);
    case MipEngine::glpk: return mip::glpk_solve_mip(model, options);
    case MipEngine::ours: break;
  }
  mip::BnbOptions o;
  o.time_limit_s = options.time_limit_s;
  o.node_limit = options.node_limit;
  o.relative_gap = options.relative_gap;
  return mip::branch_and_bound(model, o, {}, nullptr, options.incumbent);
}

EarliestResult schedule_earliest_mip(const Problem& p, std::span<const TimedVisit> visits,
                                     const EarliestOptions& options, MipEngine engine) {
  EarliestResult res;
  for (const TimedVisit& tv : visits)
    if (idx(tv.visit) >= p.visits.size()) {
      res.status = Status::error;
      res.message = "visit index " + std::to_string(idx(tv.visit)) + " does not exist";
      return res;
    }
  if (visits.empty()) {
    res.status = Status::optimal;
    return res;
  }
  std::vector<mip::RequestItem> items;
  for (const TimedVisit& tv : visits) items.push_back({tv.visit, tv.open, tv.close});
  const mip::RequestModel model(p, items);
  if (!model.exact()) {
    res = schedule_earliest(p, visits, options);
    res.message += (res.message.empty() ? "" : "; ") +
                   std::string("travel breaks the triangle inequality here: the exact order search answered");
    return res;
  }
  if (model.infeasible()) {
    res.status = Status::infeasible;
    res.message = model.infeasible_reason();
    return res;
  }
  mip::ReferenceOptions ro;
  if (options.deadline) ro.time_limit_s = std::max(0.0, options.deadline->remaining_s());
  ro.node_limit = options.node_limit;
  // A feasibility test stops at the first schedule: any gap is accepted.
  if (options.first_feasible) ro.relative_gap = 1e300;
  const mip::MipResult out = solve_with_engine(model.mip(), engine, ro);
  res.nodes = out.nodes;
  res.message = out.message;
  switch (out.status) {
    case mip::MipStatus::optimal: res.status = options.first_feasible ? Status::feasible : Status::optimal; break;
    case mip::MipStatus::infeasible: res.status = Status::infeasible; break;
    case mip::MipStatus::time_limit: res.status = Status::time_limit; break;
    case mip::MipStatus::node_limit: res.status = Status::node_limit; break;
    default: res.status = Status::error; break;
  }
  if (out.has_solution && res.status != Status::infeasible && res.status != Status::error) {
    if (auto route = model.decode(out.x, p.robots.size() > 1 ? &res.robot : nullptr)) {
      res.route = std::move(*route);
      for (const ScheduledVisit& sv : res.route) res.start_sum += sv.start;
    } else {
      res.status = Status::error;
      res.message = "the MIP solution does not give a valid order (numerical trouble)";
    }
  }
  return res;
}

std::vector<RequestScheduler> mip_request_schedulers() {
  auto entry = [](const char* name, const char* description, MipEngine e) {
    return RequestScheduler{name, description,
                            [e](const Problem& p, std::span<const TimedVisit> v, const EarliestOptions& o) {
                              return schedule_earliest_mip(p, v, o, e);
                            }};
  };
  return {entry("mip", "the request MIP by our branch-and-bound", MipEngine::ours),
          entry("cbc", "the same MIP by CBC", MipEngine::cbc), entry("glpk", "the same MIP by GLPK", MipEngine::glpk)};
}

}  // namespace exsched
