// The gap backends `mip` (our branch-and-bound), `cbc` and `glpk` (the
// reference solvers on the same GapModel). All three take the same primal
// start, the same time limit and return schedules decoded the same way.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>

#include "exsched/mip/branch_and_bound.hpp"
#include "exsched/mip/gap_model.hpp"
#include "exsched/mip/reference.hpp"
#include "exsched/solvers/backends.hpp"
#include "exsched/solvers/log.hpp"
#include "exsched/solvers/registry.hpp"

namespace exsched {

namespace {

enum class Engine { ours, cbc, glpk };

const char* engine_name(Engine e) {
  switch (e) {
    case Engine::ours: return "mip";
    case Engine::cbc: return "cbc";
    case Engine::glpk: return "glpk";
  }
  return "?";
}

Status to_status(mip::MipStatus s) {
  switch (s) {
    case mip::MipStatus::optimal: return Status::optimal;
    case mip::MipStatus::infeasible: return Status::infeasible;
    case mip::MipStatus::time_limit: return Status::time_limit;
    case mip::MipStatus::node_limit: return Status::node_limit;
    default: return Status::error;
  }
}

// Index of the objective the gap model optimises (the first reward objective).
int reward_objective(const Problem& p) {
  for (std::size_t i = 0; i < p.objectives.size(); ++i)
    if (p.objectives[i].kind == ObjectiveKind::optional_reward || p.objectives[i].kind == ObjectiveKind::total_reward)
      return static_cast<int>(i);
  return -1;
}

// Options for a gap heuristic run inside a mip solve: quiet, seeded, with a
// time limit, and for ils and sails the idle-iteration stop.
SolveOptions heuristic_options(const std::string& backend, std::uint64_t seed, double time_limit_s, long long idle) {
  SolveOptions sub;
  sub.seed = seed;
  sub.log_level = LogLevel::quiet;
  sub.time_limit_s = time_limit_s;
  if (backend == "ils" || backend == "sails") sub.params["max_no_improve"] = std::to_string(idle);
  return sub;
}

// The tree's primal heuristic: the model's LP rounding, then ils started from
// the rounded route (a few milliseconds on a 100-visit OPTW file), so that
// every call searches a different, LP-guided neighbourhood. Deterministic:
// the k-th call runs ils with seed `seed + k`.
class RoundAndPolish final : public mip::PrimalHeuristic {
 public:
  RoundAndPolish(const Problem& p, const mip::GapModel& model, long long idle, std::uint64_t seed, const Deadline& clock)
      : p_(p), model_(model), rounding_(model.make_rounding_heuristic()), ils_(make_gap_solver("ils")), idle_(idle),
        seed_(seed), clock_(clock) {}

  std::optional<std::vector<double>> run(const std::vector<double>& lp_x) override {
    std::optional<std::vector<double>> x = rounding_->run(lp_x);
    if (!x) return x;
    const std::optional<Schedule> rounded = model_.decode(*x);
    if (!rounded || clock_.remaining_s() <= 0.0) return x;
    SolveOptions sub = heuristic_options("ils", seed_ + calls_++, std::min(0.1, 0.01 * clock_.remaining_s()), idle_);
    sub.incumbent = *rounded;
    const Result h = ils_->solve(p_, sub);
    if (has_schedule(h))
      if (auto y = model_.encode(h.schedule); y && model_.reward_of(*y) > model_.reward_of(*x)) return y;
    return x;
  }

 private:
  const Problem& p_;
  const mip::GapModel& model_;
  std::unique_ptr<mip::PrimalHeuristic> rounding_;
  std::unique_ptr<Solver> ils_;
  long long idle_;
  std::uint64_t seed_;
  std::uint64_t calls_ = 1;
  const Deadline& clock_;
};

class MipGapSolver final : public Solver {
 public:
  explicit MipGapSolver(Engine e) : engine_(e), specs_(options()) {}
  std::string name() const override { return engine_name(engine_); }

  std::vector<OptionSpec> options() const override {
    using T = OptionSpec::Type;
    const bool ours = engine_ == Engine::ours;
    std::vector<OptionSpec> o = {
        OptionSpec::one_of("primal-start", "ils", "gap backend whose schedule starts the search",
                           {"none", "hill-climb", "ils", "sails"}),
        {"primal-start-time", T::real, "1", "seconds at most for the primal start (also capped at 5% of the limit)", 0, 1e6},
        {"primal-start-idle", T::integer, "20",
         "ils or sails as the primal start: stop after this many iterations without a better solution (their "
         "max_no_improve)",
         1, 1e9},
        ours ? OptionSpec::one_of("formulation", "auto",
                                  "start-time model: big-m (t_i, big-M per arc), time-flow (start carried on "
                                  "arcs), budget (no start times; exact only without binding windows, else "
                                  "big-m is built) or auto (budget where exact, else big-m)",
                                  {"auto", "big-m", "time-flow", "budget"})
             : OptionSpec::one_of("formulation", "auto",
                                  "start-time model: big-m (t_i, big-M per arc), time-flow (start carried on "
                                  "arcs) or auto (big-m); budget needs our subtour separation (mip only)",
                                  {"auto", "big-m", "time-flow"}),
        {"window-split", T::real, "0",
         "split each visit whose window (clipped to the interval) is wider than this share of the interval into "
         "copies (at most 20) with equal sub-windows, at most one of them visited: the same optimum, with "
         "time-flow an LP at least as tight (0: off; docs/mip.md)",
         0, 1},
    };
    if (engine_ == Engine::ours) {
      o.push_back({"cuts", T::boolean, "true", "separate subtour and clique cuts"});
      o.push_back({"root-cut-rounds", T::integer, "40", "separation rounds at the root", 0, 10000});
      o.push_back({"root-restarts", T::integer, "0",
                   "times the root's cut loop and reduced-cost fixing run again after that fixing fixed columns "
                   "(the c-MIR cuts then use the tightened bounds)", 0, 100});
      o.push_back({"node-cut-rounds", T::integer, "1", "separation rounds in tree nodes", 0, 10000});
      o.push_back({"node-cut-depth", T::integer, "3", "tree depth up to which nodes separate cuts", 0, 100000});
      o.push_back({"gomory-cuts", T::integer, "0",
                   "Gomory mixed-integer cuts per root separation round, from the optimal tableau (0: none; docs/mip.md "
                   "says why they are off by default)", 0, 100000});
      o.push_back({"mir-cuts", T::integer, "50",
                   "c-MIR cuts per root separation round, from aggregations of the LP's rows (the model's and the "
                   "cuts so far) with the variable bounds of two-column rows (0: none)", 0, 100000});
      o.push_back({"plunge", T::boolean, "true", "depth-first plunging between best-bound picks"});
      o.push_back({"backtrack", T::real, "0",
                   "after a dive, take the most recently pushed open node (the last dive's sibling) instead of the best "
                   "bound when its bound is within this share of (incumbent - best bound) above the best (0: best bound)",
                   0.0, 1e9});
      o.push_back({"reliability", T::integer, "4", "observations before pseudocosts are trusted", 0, 1000});
      o.push_back(OptionSpec::one_of("path-cuts", "auto",
                                     "infeasible two-arc path cuts x_jk + sum_i x_ij <= y_j (i -> j -> k misses a "
                                     "window; with cuts): on, off, or auto (on with the time-flow formulation)",
                                     {"auto", "on", "off"}));
      o.push_back({"path-cut-arcs", T::integer, "2",
                   "longest infeasible path (in arcs) the path cuts look for: 2 = the two-arc cuts only; from 3, also "
                   "x(P) <= y(inner visits of P) for minimal infeasible paths P of up to this many arcs", 2, 20});
      o.push_back({"mir-in-tree", T::boolean, "true",
                   "c-MIR rounds also in the tree nodes that separate (node-cut-depth), from the root's bounds"});
      o.push_back({"polish", T::boolean, "true",
                   "the tree's primal heuristic runs ils (primal-start-idle idle iterations, at most 0.1 s) from the "
                   "route it rounds from the LP; false: the rounding alone"});
      o.push_back({"polish-idle", T::integer, "-1",
                   "idle iterations of the tree's ils polish (-1: 200 with the time-flow formulation, else "
                   "primal-start-idle; 0 alike)", -1, 1e9});
      o.push_back({"visits-first", T::boolean, "false",
                   "branch on the fractional visit (and reward piece) variables before any arc variable; false: "
                   "all alike, by fractionality and pseudocosts"});
      o.push_back({"strong-branching", T::integer, "-1",
                   "unreliable candidates tried per node (reliability branching; 0: most fractional until the "
                   "pseudocosts are reliable; -1: 5 with the time-flow formulation, else 0)",
                   -1, 1000});
      o.push_back({"strong-branching-iterations", T::integer, "25", "dual simplex iterations per strong-branching trial", 1, 1000000});
      o.push_back({"strong-branching-depth", T::integer, "10", "tree depth up to which nodes strong-branch", 0, 100000});
      o.push_back(OptionSpec::one_of("factor", "auto", "basis LU: auto, dense (Eigen) or sparse (KLU)",
                                     {"auto", "dense", "sparse"}));
      o.push_back(OptionSpec::one_of("pricing", "dse",
                                     "dual simplex pricing: dse (dual steepest edge) or devex (approximate "
                                     "weights: one FTRAN less per iteration, usually more iterations)",
                                     {"dse", "devex"}));
      o.push_back({"lp-perturb", T::boolean, "true", "random cost perturbation in every LP solve (against dual degeneracy)"});
      o.push_back({"lp-cutoff", T::boolean, "true",
                   "node LPs stop as soon as the dual simplex proves them above the incumbent (the Lagrangian bound "
                   "of its duals, every 4 iterations): those nodes are pruned, and such a strong-branching side fixes "
                   "the column the other way"});
      o.push_back({"lp-exact-row-weights", T::boolean, "true",
                   "exact dual steepest-edge weights for rows added to the LP (cuts) and after removing binding rows "
                   "(one BTRAN per row); false: 1, as before session 9"});
      o.push_back({"lp-primal-tol", T::real, "1e-6",
                   "primal feasibility tolerance of the LPs (a basic variable counts as infeasible beyond it; "
                   "incumbents are accepted within max(1e-6, twice it))",
                   1e-9, 1e-4});
      o.push_back({"drop-implied-rows", T::boolean, "true",
                   "after the root's reduced-cost fixing, drop the rows its bounds imply (and turn rows left with one "
                   "unfixed column into bounds) for the rest of the tree"});
      o.push_back({"drop-rows-share", T::real, "0.25",
                   "drop-implied-rows acts only when at least this share of the LP's rows goes (the smaller LP "
                   "costs a fresh factorisation and a re-solve)",
                   0, 1});
    }
    return o;
  }

  Support supports(const Problem& p) const override {
    const std::string why = mip::GapModel::unsupported_reason(p);
    if (!why.empty()) return {false, why};
    if (reward_objective(p) < 0) return {false, "no reward objective (optional_reward or total_reward) to maximise"};
    return {};
  }

  Result solve(const Problem& p, const SolveOptions& opt) override;

 private:
  Engine engine_;
  std::vector<OptionSpec> specs_;
};

Result MipGapSolver::solve(const Problem& p, const SolveOptions& opt) {
  const Deadline clock(opt.time_limit_s);
  Result res;
  res.backend = name();
  const std::vector<OptionSpec>& specs = specs_;  // options(), built once (about 2% of a small gap)
  std::string start_backend;
  double start_time = 1.0;
  long long start_idle = 20;
  mip::BnbOptions bnb;
  bool cuts = true;
  bool polish = true;
  bool path_cuts = true;
  int path_cut_arcs = 2;
  long long polish_idle = 20;
  mip::GapFormulation formulation = mip::GapFormulation::big_m;
  double window_split = 0.0;
  try {
    validate_params(name(), specs, opt.params);
    start_backend = param_text(specs, opt.params, "primal-start");
    start_time = param_real(specs, opt.params, "primal-start-time");
    start_idle = param_int(specs, opt.params, "primal-start-idle");
    const std::string form = param_text(specs, opt.params, "formulation");
    window_split = param_real(specs, opt.params, "window-split");
    const bool ours = engine_ == Engine::ours;
    // validate_params has checked the text options against their choices.
    if (form == "time-flow") formulation = mip::GapFormulation::time_flow;
    else if (ours && (form == "budget" || form == "auto")) formulation = mip::GapFormulation::budget;
    if (engine_ == Engine::ours) {
      cuts = param_bool(specs, opt.params, "cuts");
      bnb.root_cut_rounds = static_cast<int>(param_int(specs, opt.params, "root-cut-rounds"));
      bnb.root_restarts = static_cast<int>(param_int(specs, opt.params, "root-restarts"));
      bnb.node_cut_rounds = static_cast<int>(param_int(specs, opt.params, "node-cut-rounds"));
      bnb.node_cut_depth = static_cast<int>(param_int(specs, opt.params, "node-cut-depth"));
      bnb.gomory_cuts = static_cast<int>(param_int(specs, opt.params, "gomory-cuts"));
      bnb.mir_cuts = static_cast<int>(param_int(specs, opt.params, "mir-cuts"));
      bnb.mir_in_tree = param_bool(specs, opt.params, "mir-in-tree");
      bnb.plunge = param_bool(specs, opt.params, "plunge");
      bnb.backtrack_quotient = param_real(specs, opt.params, "backtrack");
      bnb.reliability = static_cast<int>(param_int(specs, opt.params, "reliability"));
      bnb.priorities = param_bool(specs, opt.params, "visits-first");
      polish = param_bool(specs, opt.params, "polish");
      // Two defaults follow the formulation: on the small office gaps
      // (big-M) path cuts and strong branching cost more than they save
      // (docs/mip.md has the figures); time-flow is the model for the large
      // windowed OPTW files, where both pay.
      const bool tf = formulation == mip::GapFormulation::time_flow;
      const std::string pc = param_text(specs, opt.params, "path-cuts");
      path_cuts = pc == "on" || (pc == "auto" && tf);
      path_cut_arcs = static_cast<int>(param_int(specs, opt.params, "path-cut-arcs"));
      const long long pi = param_int(specs, opt.params, "polish-idle");
      polish_idle = pi > 0 ? pi : tf ? 200 : start_idle;
      const long long sb = param_int(specs, opt.params, "strong-branching");
      bnb.strong_branching_candidates = static_cast<int>(sb >= 0 ? sb : tf ? 5 : 0);
      bnb.strong_branching_iterations = static_cast<int>(param_int(specs, opt.params, "strong-branching-iterations"));
      bnb.strong_branching_depth = static_cast<int>(param_int(specs, opt.params, "strong-branching-depth"));
      const std::string f = param_text(specs, opt.params, "factor");
      if (f == "dense") bnb.lp.factor = mip::FactorKind::dense;
      else if (f == "sparse") bnb.lp.factor = mip::FactorKind::sparse;
      bnb.lp.devex_pricing = param_text(specs, opt.params, "pricing") == "devex";
      bnb.lp.perturb = param_bool(specs, opt.params, "lp-perturb");
      bnb.lp.primal_tol = param_real(specs, opt.params, "lp-primal-tol");
      bnb.lp.exact_new_row_weights = param_bool(specs, opt.params, "lp-exact-row-weights");
      bnb.lp_cutoff = param_bool(specs, opt.params, "lp-cutoff");
      bnb.drop_implied_rows = param_bool(specs, opt.params, "drop-implied-rows");
      bnb.drop_implied_rows_share = param_real(specs, opt.params, "drop-rows-share");
    }
  } catch (const InputError& e) {
    return no_schedule(name(), Status::error, e.what(), clock);
  }
  if (const Support s = supports(p); !s.ok) return no_schedule(name(), Status::unsupported, s.reason, clock);
  const int obj_index = reward_objective(p);
  const mip::GapModel model(p, formulation, /*names=*/false, window_split);
  res.stats["visits_kept"] = model.num_visits_kept();
  res.stats["visits_split"] = model.visits_split();
  res.stats["arcs"] = model.num_arcs();
  res.stats["arcs_eliminated"] = model.arcs_eliminated();
  res.stats["rows"] = model.mip().lp.num_rows();
  res.stats["formulation"] = model.formulation() == mip::GapFormulation::big_m       ? 0.0
                             : model.formulation() == mip::GapFormulation::time_flow ? 1.0
                                                                                     : 2.0;
  res.stats["build_time_s"] = clock.elapsed_s();
  if (model.infeasible()) {
    Result r = no_schedule(name(), Status::infeasible,
                           "the robot cannot even travel from its start to its end site within its interval", clock);
    r.stats = std::move(res.stats);
    return r;
  }

  // Primal start: the caller's incumbent and/or a fast gap backend.
  std::optional<std::vector<double>> start;
  double start_reward = -1.0;
  auto offer = [&](const Schedule& s) {
    if (auto x = model.encode(s)) {
      const double r = model.reward_of(*x);
      if (r > start_reward) start_reward = r, start = std::move(x);
    }
  };
  if (opt.incumbent) offer(*opt.incumbent);
  if (start_backend != "none" && model.num_visits_kept() > 0) {
    try {
      auto heuristic = make_gap_solver(start_backend);
      double limit = start_time;
      if (std::isfinite(opt.time_limit_s)) limit = std::min(limit, 0.05 * opt.time_limit_s);
      const Result h = heuristic->solve(p, heuristic_options(start_backend, opt.seed, limit, start_idle));
      if (has_schedule(h)) offer(h.schedule);
    } catch (const InputError& e) {
      log(opt.log_level, LogLevel::warning, name() + ": no primal start: " + e.what());
    }
  }
  if (start) res.stats["primal_start_reward"] = start_reward;

  mip::MipResult out;
  mip::BnbStats bs;
  const double remaining = clock.remaining_s();
  if (engine_ == Engine::ours) {
    bnb.time_limit_s = remaining;
    bnb.node_limit = opt.node_limit;
    bnb.relative_gap = opt.relative_gap;
    bnb.seed = opt.seed;
    // (Only when someone reads it: formatting the line costs about 1% of an office gap.)
    if (opt.log_level >= LogLevel::info)
      bnb.progress = [&](const std::string& line) { log(opt.log_level, LogLevel::info, name() + " " + line); };
    auto subtour = model.make_subtour_separator();
    auto clique = model.make_clique_separator();
    std::unique_ptr<mip::PrimalHeuristic> tree_heuristic;
    if (polish) tree_heuristic = std::make_unique<RoundAndPolish>(p, model, polish_idle, opt.seed, clock);
    else tree_heuristic = model.make_rounding_heuristic();
    std::vector<mip::CutSeparator*> seps;
    // The subtour separator is always on: it also enforces connectivity at
    // integral points (exactness when visits of zero duration share a site).
    seps.push_back(subtour.get());
    if (cuts) seps.push_back(clique.get());
    std::unique_ptr<mip::CutSeparator> path;
    if (cuts && path_cuts) {
      path = model.make_path_separator(path_cut_arcs);
      seps.push_back(path.get());
    }
    out = mip::branch_and_bound(model.mip(), bnb, seps, tree_heuristic.get(), start, &bs);
    // The search's counters under their own names (docs/mip.md lists them).
    using Counter = std::int64_t mip::BnbStats::*;
    static constexpr std::pair<const char*, Counter> kCounters[] = {
        {"cuts", &mip::BnbStats::cuts},
        {"gomory_cuts", &mip::BnbStats::gomory_cuts},
        {"mir_cuts", &mip::BnbStats::mir_cuts},
        {"fixed_at_root", &mip::BnbStats::fixed_at_root},
        {"rows_dropped_at_root", &mip::BnbStats::rows_dropped_at_root},
        {"branch_gains", &mip::BnbStats::branch_gains},
        {"lp_cutoffs", &mip::BnbStats::lp_cutoffs},
        {"strong_branching_iterations", &mip::BnbStats::strong_branching_iterations},
        {"primal_iterations", &mip::BnbStats::primal_iterations},
        {"root_iterations", &mip::BnbStats::root_iterations},
        {"cut_iterations", &mip::BnbStats::cut_iterations},
        {"plunge_node_iterations", &mip::BnbStats::plunge_node_iterations},
        {"queue_node_iterations", &mip::BnbStats::queue_node_iterations},
        {"queue_nodes", &mip::BnbStats::queue_nodes},
        {"root_restarts", &mip::BnbStats::root_restarts},
        {"root_rows", &mip::BnbStats::root_rows},
        {"root_nonzeros", &mip::BnbStats::root_nonzeros},
    };
    for (const auto& [key, member] : kCounters) res.stats[key] = static_cast<double>(bs.*member);
    res.stats["root_bound"] = -bs.root_bound;
    res.stats["root_time_s"] = bs.root_time_s;
    res.stats["max_depth"] = bs.max_depth;
    for (const char* sep : {"subtour", "clique", "path"}) {
      const auto it = bs.separator_cuts.find(sep);
      res.stats[std::string(sep) + "_cuts"] = it == bs.separator_cuts.end() ? 0.0 : static_cast<double>(it->second);
    }
  } else {
    mip::ReferenceOptions ro;
    ro.time_limit_s = remaining;
    ro.relative_gap = opt.relative_gap;
    ro.node_limit = opt.node_limit;
    ro.incumbent = start;
    out = engine_ == Engine::cbc ? mip::cbc_solve_mip(model.mip(), ro) : mip::glpk_solve_mip(model.mip(), ro);
    // A reference solver stopped before finding anything still has our start.
    if (!out.has_solution && start && out.status != mip::MipStatus::infeasible) {
      out.has_solution = true;
      out.x = *start;
      out.objective = model.mip().lp.objective(*start);
    }
  }
  res.stats["nodes"] = static_cast<double>(out.nodes);
  res.stats["lp_iterations"] = static_cast<double>(out.lp_iterations);
  res.status = to_status(out.status);
  res.message = out.message;
  if (out.has_solution && res.status != Status::infeasible && res.status != Status::error) {
    const auto sched = model.decode(out.x);
    if (!sched) {
      res.status = Status::error;
      res.message = "the solver's solution does not decode to one route (a subtour of zero-time visits?)";
    } else {
      res.schedule = *sched;
      const double reward = model.reward_of(out.x);
      for (const Objective& o : p.objectives)
        res.objective.push_back(o.kind == ObjectiveKind::optional_reward || o.kind == ObjectiveKind::total_reward ? reward : 0.0);
    }
  }
  if (std::isfinite(out.bound) && res.status != Status::infeasible && res.status != Status::error) {
    res.bound = model.mip().objective_scale * out.bound;
    res.bound_objective = obj_index;
  }
  for (const auto& [t, v] : bs.trajectory) res.trajectory.emplace_back(t, model.mip().objective_scale * v);
  res.stats["improvements"] = static_cast<double>(bs.improvements);
  res.wall_time_s = clock.elapsed_s();
  return res;
}

}  // namespace

std::unique_ptr<Solver> make_mip() { return std::make_unique<MipGapSolver>(Engine::ours); }
std::unique_ptr<Solver> make_cbc() { return std::make_unique<MipGapSolver>(Engine::cbc); }
std::unique_ptr<Solver> make_glpk() { return std::make_unique<MipGapSolver>(Engine::glpk); }

}  // namespace exsched
