// CBC on our models through its C++ API (the `cbc` backend): CbcMain1, as
// the cbc program and the C interface run it, single-threaded and silent,
// with our time limit, node limit and relative gap, our incumbent as cutoff.
//
// The time limit is enforced by two event handlers on one wall-clock
// deadline, not by CBC's own `seconds` alone: CBC 2.10 checks its limit only
// between nodes, so a root LP or a root cut loop on a large model ran many
// times over it (15 to 20 s at 0.5 s on a 150-visit time-flow model). The
// Clp handler stops a simplex run after the iteration in which the deadline
// passes; the Cbc handler stops the search at its next event.
//
// What comes before the first event (CBC's copy of the model, Clp's
// presolve, the first factorisation) calls no handler and cannot be
// interrupted. From our column copy to the first event took 7 to 8.5 times
// as long as making the column copy (timed on the office and OPTW time-flow
// models, 3,753 to 51,554 rows), so that copy is timed and CBC is started
// only when at least kSetupPerCopy times its duration is left; otherwise the
// result is time_limit without a solution (the caller keeps the primal
// start) and a message that says CBC was not started.
//
// Between two events CBC can run for a while (0.67 s past a 10 s limit on
// optw/solomon/r112, under load 9), so the handlers' deadline is
// kDeadlineShare of the limit: the rest covers the stretch to the next event
// and the clean-up, inside the runner's 1.05 x limit + 50 ms.
#include <CbcEventHandler.hpp>
#include <CbcModel.hpp>
#include <CbcSolver.hpp>
#include <ClpEventHandler.hpp>
#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "exsched/mip/reference.hpp"

namespace exsched::mip {

namespace {

using SteadyClock = std::chrono::steady_clock;

double coin(double v) { return std::isfinite(v) ? v : (v > 0 ? DBL_MAX : -DBL_MAX); }

/// One deadline shared by the handlers and their clones (CBC clones its
/// solver and handlers freely); `fired` says a handler stopped something.
struct Watch {
  SteadyClock::time_point end = SteadyClock::time_point::max();
  bool fired = false;
  /// True (and `fired`) once less than `reserve` is left before `end`.
  bool passed(SteadyClock::duration reserve = SteadyClock::duration::zero()) {
    if (SteadyClock::now() + reserve < end) return false;
    fired = true;
    return true;
  }
};

class ClpDeadline final : public ClpEventHandler {
 public:
  explicit ClpDeadline(Watch* w) : watch_(w) {}
  ClpDeadline(const ClpDeadline& o) = default;
  ClpDeadline& operator=(const ClpDeadline&) = delete;
  ~ClpDeadline() override = default;
  // Any value other than -1 stops the simplex (Clp's status 5: "stopped by event handler").
  int event(Event e) override { return e == endOfIteration && watch_->passed() ? 5 : -1; }
  ClpEventHandler* clone() const override { return new ClpDeadline(*this); }

 private:
  Watch* watch_;
};

class CbcDeadline final : public CbcEventHandler {
 public:
  explicit CbcDeadline(Watch* w) : watch_(w) {}
  CbcDeadline(const CbcDeadline& o) = default;
  CbcDeadline& operator=(const CbcDeadline&) = delete;
  ~CbcDeadline() override = default;
  CbcAction event(CbcEvent e) override {
    // Solution events are left alone: an action there would reject the solution.
    switch (e) {
      case node:
      case treeStatus:
      case afterHeuristic:
      case heuristicPass:
      case generatedCuts:
        return watch_->passed() ? stop : noAction;
      default:
        return noAction;
    }
  }
  CbcEventHandler* clone() const override { return new CbcDeadline(*this); }

 private:
  Watch* watch_;
};

constexpr double kSetupPerCopy = 9.0;
constexpr double kDeadlineShare = 0.97;

double seconds(SteadyClock::duration d) { return std::chrono::duration<double>(d).count(); }

// CbcMain1 calls its callback at fixed points: 1 after the first LP solve,
// 2 after its preprocessing (CglPreProcess), 3 before the branch-and-bound,
// and stops when it returns nonzero. Neither handler is called inside the
// preprocessing, nor between 2 and the first event of the branch-and-bound
// (the preprocessed model is a new solver), so the callback stops CBC there
// once the deadline has passed, and at 1 when the time left is less than
// kPreprocessPerFirstSolve times what CBC took so far (the preprocessing
// took 0.55 to 0.65 times the first solve on c102's model, 6,780 rows,
// whose first solve alone took 0.6 s; with a factor of 1, c109 still ended
// at 1.14 s). Without this, `cbc` took up to 1.33 s at a 1 s limit. The
// callback has no user pointer, hence the thread_local state.
constexpr double kPreprocessPerFirstSolve = 2.0;
struct CallbackState {
  Watch* watch = nullptr;
  SteadyClock::time_point started;
};
thread_local CallbackState tls_callback;
int stop_at_deadline(CbcModel*, int where) {
  Watch* w = tls_callback.watch;
  if (!w) return 0;
  if (where == 1)
    return w->passed(std::chrono::duration_cast<SteadyClock::duration>(
               kPreprocessPerFirstSolve * (SteadyClock::now() - tls_callback.started)))
               ? 1
               : 0;
  return (where == 2 || where == 3) && w->passed() ? 1 : 0;
}

}  // namespace

MipResult cbc_solve_mip(const MipModel& model, const ReferenceOptions& options) {
  const auto t0 = SteadyClock::now();
  Watch watch;
  if (std::isfinite(options.time_limit_s))
    watch.end = t0 + std::chrono::duration_cast<SteadyClock::duration>(
                         std::chrono::duration<double>(kDeadlineShare * std::max(options.time_limit_s, 0.0)));
  MipResult r;
  const LpModel& lp = model.lp;
  const int n = lp.num_cols(), m = lp.num_rows();
  std::vector<int> start;
  std::vector<Entry> entries;
  lp.column_copy(start, entries);
  std::vector<CoinBigIndex> cstart(start.begin(), start.end());
  std::vector<int> index;
  std::vector<double> value;
  index.reserve(entries.size());
  value.reserve(entries.size());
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

  if (std::isfinite(options.time_limit_s)) {
    const auto copied = SteadyClock::now();
    const double setup = kSetupPerCopy * seconds(copied - t0), left = seconds(watch.end - copied);
    if (left < setup) {
      r.status = MipStatus::time_limit;
      r.bound = model.lp.box_bound();
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "CBC was not started: %.3f s were left, less than the %.3f s estimated for its setup, which "
                    "cannot be interrupted (%g times the time the model's column copy took)",
                    std::max(left, 0.0), setup, kSetupPerCopy);
      r.message = buf;
      return r;
    }
  }
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.getModelPtr()->messageHandler()->setLogLevel(0);
  solver.loadProblem(n, rows, cstart.data(), index.data(), value.data(), clb.data(), cub.data(), obj.data(),
                     rlb.data(), rub.data());
  for (int j = 0; j < n; ++j)
    if (model.integer[static_cast<std::size_t>(j)]) solver.setInteger(j);
  solver.setObjSense(1.0);
  const ClpDeadline clp_deadline(&watch);
  solver.getModelPtr()->passInEventHandler(&clp_deadline);

  CbcModel cbc(solver);  // copies the solver, its event handler with it
  const CbcDeadline cbc_deadline(&watch);
  cbc.passInEventHandler(&cbc_deadline);
  cbc.messageHandler()->setLogLevel(0);
  CbcSolverUsefulData data;
  data.noPrinting_ = true;
  CbcMain0(cbc, data);

  // CBC 2.10.8 crashes (in its preprocessing, under a short time limit)
  // when given a MIP start, so the start only sets the cutoff: CBC searches
  // for solutions no worse than it, and when it finds none the start is
  // optimal (reported below; the caller keeps the start as the incumbent).
  const double off = lp.offset();
  double start_obj = kInf;
  std::vector<std::string> args = {"exsched", "-log", "0", "-threads", "0", "-timeMode", "elapsed"};
  // CBC's default is no threads; "threads 1" would start one worker thread
  // beside the main one (its threaded tree search), so it is left at 0.
  // Our limits are wall clock; CBC's default clock is CPU time.
  auto arg = [&](const char* key, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    args.emplace_back(key);
    args.emplace_back(buf);
  };
  arg("-ratioGap", options.relative_gap);
  if (std::isfinite(options.time_limit_s)) {
    const double left = std::chrono::duration<double>(watch.end - SteadyClock::now()).count();
    arg("-sec", std::max(left, 0.01));
  }
  if (options.node_limit >= 0) arg("-maxNodes", static_cast<double>(std::min<std::int64_t>(options.node_limit, 2000000000)));
  if (options.incumbent) {
    start_obj = lp.objective(*options.incumbent);
    arg("-cutoff", start_obj - off + 1e-7 * std::max(1.0, std::abs(start_obj)));
  }
  args.emplace_back("-solve");
  args.emplace_back("-quit");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  tls_callback = {&watch, SteadyClock::now()};
  const int ret = CbcMain1(static_cast<int>(argv.size()), argv.data(), cbc, stop_at_deadline, data);
  tls_callback = {};
  const double elapsed = std::chrono::duration<double>(SteadyClock::now() - t0).count();
  r.nodes = cbc.getNodeCount();
  r.lp_iterations = cbc.getIterationCount();

  // Stopped by the deadline or by CBC's own clock: CBC's "proven" claims
  // cannot be trusted then (an LP stopped by the handler may look
  // infeasible to it; CBC 2.10 also reports "proven infeasible" when its
  // clock runs out inside the root LP, seen on optw/cordeau/pr10 at 1 s).
  const bool out_of_time =
      watch.fired || (std::isfinite(options.time_limit_s) && elapsed >= 0.95 * options.time_limit_s &&
                      !cbc.isProvenOptimal());
  const double* sol = cbc.bestSolution();
  // Without integer columns CBC only solves the LP: its solution is the column solution.
  if (!sol && model.num_integer() == 0 && cbc.isProvenOptimal() && !watch.fired) sol = cbc.solver()->getColSolution();
  if (sol && !(cbc.isProvenInfeasible() && !out_of_time)) {
    r.x.assign(sol, sol + n);
    r.has_solution = true;
    r.objective = lp.objective(r.x);
  }
  // Stopped with nothing better than the start: the start stands.
  const bool proven_optimal = cbc.isProvenOptimal() && !out_of_time;
  const bool proven_infeasible = (cbc.isProvenInfeasible() || (cbc.isProvenOptimal() && !r.has_solution)) &&
                                 !out_of_time && !cbc.isSecondsLimitReached();
  if (options.incumbent && (!r.has_solution || r.objective > start_obj) && !proven_optimal && !proven_infeasible) {
    r.x = *options.incumbent;
    r.has_solution = true;
    r.objective = start_obj;
  }
  if (proven_optimal && r.has_solution) {
    r.status = MipStatus::optimal;
    // Proven optimal: the bound is the objective (CBC's best-possible value
    // can lag behind when it prunes by objective integrality).
    r.bound = r.objective;
  } else if (proven_infeasible && options.incumbent) {
    // Nothing at least as good as the start: the start is optimal.
    r.status = MipStatus::optimal;
    r.has_solution = true;
    r.x = *options.incumbent;
    r.objective = start_obj;
    r.bound = start_obj;
  } else if (proven_infeasible) {
    r.status = MipStatus::infeasible;
  } else if (cbc.isContinuousUnbounded() && !out_of_time) {
    r.status = MipStatus::unbounded;
  } else if (out_of_time || cbc.isSecondsLimitReached()) {
    r.status = MipStatus::time_limit;
    // CBC's bound is sound only when its own search stopped it: after a
    // handler stopped an LP, a node may have been pruned on a partial LP.
    if (!watch.fired) r.bound = cbc.getBestPossibleObjValue() + off;
  } else if (cbc.isNodeLimitReached()) {
    r.status = MipStatus::node_limit;
    r.bound = cbc.getBestPossibleObjValue() + off;
  } else {
    r.status = MipStatus::error;
    r.message = "CbcMain1 returned " + std::to_string(ret) + ", status " + std::to_string(cbc.status()) + "/" +
                std::to_string(cbc.secondaryStatus());
  }
  // Stopped before any bound was known: the box bound still holds.
  if ((r.status == MipStatus::time_limit || r.status == MipStatus::node_limit) && !std::isfinite(r.bound))
    r.bound = model.lp.box_bound();
  return r;
}

}  // namespace exsched::mip
