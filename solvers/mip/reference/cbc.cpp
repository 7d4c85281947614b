// CBC on our models through its C interface (the `cbc` backend): single-threaded,
// silent, our time limit, node limit and relative gap, our incumbent as cutoff.
#include <Cbc_C_Interface.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "exsched/mip/reference.hpp"

namespace exsched::mip {

namespace {
struct ModelDeleter {
  void operator()(Cbc_Model* m) const { Cbc_deleteModel(m); }
};
double coin(double v) { return std::isfinite(v) ? v : (v > 0 ? DBL_MAX : -DBL_MAX); }
}  // namespace

MipResult cbc_solve_mip(const MipModel& model, const ReferenceOptions& options) {
  MipResult r;
  const LpModel& lp = model.lp;
  const int n = lp.num_cols(), m = lp.num_rows();
  std::vector<int> start;
  std::vector<Entry> entries;
  lp.column_copy(start, entries);
  std::vector<CoinBigIndex> cstart(start.begin(), start.end());
  std::vector<int> index;
  std::vector<double> value;
  for (const Entry& e : entries) {
    index.push_back(e.index);
    value.push_back(e.value);
  }
  std::vector<double> clb, cub, obj, rlb, rub;
  for (int j = 0; j < n; ++j) {
    clb.push_back(coin(lp.col_lb(j)));
    cub.push_back(coin(lp.col_ub(j)));
    obj.push_back(lp.cost(j));
  }
  for (int i = 0; i < m; ++i) {
    rlb.push_back(coin(lp.row_lb(i)));
    rub.push_back(coin(lp.row_ub(i)));
  }
  if (m == 0 && n > 0) {
    // CBC mishandles a model without rows: give it one free row.
    rlb.push_back(-DBL_MAX);
    rub.push_back(DBL_MAX);
    index.insert(index.begin() + cstart[1], 0);
    value.insert(value.begin() + cstart[1], 1.0);
    for (std::size_t j = 1; j < cstart.size(); ++j) ++cstart[j];
  }
  const int rows = static_cast<int>(rlb.size());
  std::unique_ptr<Cbc_Model, ModelDeleter> cbc(Cbc_newModel());
  Cbc_Model* c = cbc.get();
  Cbc_loadProblem(c, n, rows, cstart.data(), index.data(), value.data(), clb.data(), cub.data(),
                  obj.data(), rlb.data(), rub.data());
  for (int j = 0; j < n; ++j)
    if (model.integer[static_cast<std::size_t>(j)]) Cbc_setInteger(c, j);
  Cbc_setObjSense(c, 1.0);
  Cbc_setLogLevel(c, 0);
  // CBC's default is no threads; "threads 1" would start one worker thread
  // beside the main one (its threaded tree search), so it is left at 0.
  Cbc_setParameter(c, "threads", "0");
  // Our limits are wall clock; CBC's default clock is CPU time, which on a
  // loaded machine lets it run many times over the limit.
  Cbc_setParameter(c, "timeMode", "elapsed");
  Cbc_setAllowableFractionGap(c, options.relative_gap);
  if (std::isfinite(options.time_limit_s)) Cbc_setMaximumSeconds(c, std::max(options.time_limit_s, 0.01));
  if (options.node_limit >= 0) Cbc_setMaximumNodes(c, static_cast<int>(std::min<std::int64_t>(options.node_limit, 2000000000)));
  // CBC 2.10.8 crashes (in its preprocessing, under a short time limit)
  // when given a MIP start, so the start only sets the cutoff: CBC searches
  // for solutions no worse than it, and when it finds none the start is
  // optimal (reported below; the caller keeps the start as the incumbent).
  const double off = lp.offset();
  double start_obj = kInf;
  if (options.incumbent) {
    start_obj = lp.objective(*options.incumbent);
    Cbc_setCutoff(c, start_obj - off + 1e-7 * std::max(1.0, std::abs(start_obj)));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const int ret = Cbc_solve(c);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // CBC 2.10 reports "proven infeasible" (status 0/1, no limit flag) when
  // its clock runs out inside the root LP. A claim of infeasibility made
  // at the time limit is therefore not trusted: it is a time_limit with
  // no bound. (Seen on optw/cordeau/pr10 at 1 s.)
  const bool out_of_time = std::isfinite(options.time_limit_s) && elapsed >= 0.95 * options.time_limit_s;
  const bool claims_infeasible = Cbc_isProvenInfeasible(c) || (Cbc_isProvenOptimal(c) && !Cbc_bestSolution(c));
  if (claims_infeasible && out_of_time && model.num_integer() > 0) {
    r.nodes = Cbc_getNodeCount(c);
    r.lp_iterations = Cbc_getIterationCount(c);
    r.status = MipStatus::time_limit;
    r.bound = lp.box_bound();
    if (options.incumbent) {
      r.x = *options.incumbent;
      r.has_solution = true;
      r.objective = start_obj;
    }
    return r;
  }
  r.nodes = Cbc_getNodeCount(c);
  r.lp_iterations = Cbc_getIterationCount(c);
  const double* sol = Cbc_bestSolution(c);
  // Without integer columns CBC only solves the LP: its solution is the column solution.
  if (!sol && model.num_integer() == 0 && Cbc_isProvenOptimal(c)) sol = Cbc_getColSolution(c);
  if (sol && !Cbc_isProvenInfeasible(c)) {
    r.x.assign(sol, sol + n);
    r.has_solution = true;
    r.objective = lp.objective(r.x);
  }
  // Stopped by a limit with nothing better than the start: the start stands.
  if (options.incumbent && (!r.has_solution || r.objective > start_obj) && !Cbc_isProvenOptimal(c) &&
      !Cbc_isProvenInfeasible(c)) {
    r.x = *options.incumbent;
    r.has_solution = true;
    r.objective = start_obj;
  }
  if (Cbc_isProvenOptimal(c) && r.has_solution) {
    r.status = MipStatus::optimal;
    // Proven optimal: the bound is the objective (CBC's best-possible value
    // can lag behind when it prunes by objective integrality).
    r.bound = r.objective;
  } else if ((Cbc_isProvenInfeasible(c) || (Cbc_isProvenOptimal(c) && !r.has_solution)) && options.incumbent) {
    // Nothing at least as good as the start: the start is optimal.
    r.status = MipStatus::optimal;
    r.has_solution = true;
    r.x = *options.incumbent;
    r.objective = start_obj;
    r.bound = start_obj;
  } else if (Cbc_isProvenInfeasible(c) || (Cbc_isProvenOptimal(c) && !r.has_solution)) {
    r.status = MipStatus::infeasible;
  } else if (Cbc_isContinuousUnbounded(c)) {
    r.status = MipStatus::unbounded;
  } else if (Cbc_isSecondsLimitReached(c)) {
    r.status = MipStatus::time_limit;
    r.bound = Cbc_getBestPossibleObjValue(c) + off;
  } else if (Cbc_isNodeLimitReached(c)) {
    r.status = MipStatus::node_limit;
    r.bound = Cbc_getBestPossibleObjValue(c) + off;
  } else {
    r.status = MipStatus::error;
    r.message = "Cbc_solve returned " + std::to_string(ret) + ", status " + std::to_string(Cbc_status(c)) +
                "/" + std::to_string(Cbc_secondaryStatus(c));
  }
  // Stopped before any bound was known: the box bound still holds.
  if ((r.status == MipStatus::time_limit || r.status == MipStatus::node_limit) && !std::isfinite(r.bound))
    r.bound = model.lp.box_bound();
  return r;
}

}  // namespace exsched::mip
