// The gap backends `mip` (our branch-and-bound), `cbc` and `glpk` (the
// reference solvers on the same GapModel). All three take the same primal
// start, the same time limit and return schedules decoded the same way.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "exsched/mip/backend_model.hpp"
#include "exsched/mip/branch_and_bound.hpp"
#include "exsched/mip/gap_model.hpp"
#include "exsched/mip/reference.hpp"
#include "exsched/mip/write_model.hpp"
#include "exsched/solvers/collaborators.hpp"
#include "exsched/solvers/log.hpp"
#include "exsched/solvers/primal_start.hpp"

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


// The tree's primal heuristic: the model's LP rounding, then a gap heuristic
// (option polish, ils by default) started from the rounded route (a few milliseconds on a 100-visit OPTW file), so that
// every call searches a different, LP-guided neighbourhood. Deterministic:
// the k-th call runs ils with seed `seed + k`.
class RoundAndPolish final : public mip::PrimalHeuristic {
 public:
  RoundAndPolish(const Problem& p, const mip::GapModel& model, std::unique_ptr<Solver> polish, long long idle,
                 std::uint64_t seed, const Deadline& clock)
      : p_(p), model_(model), rounding_(model.make_rounding_heuristic()), ils_(std::move(polish)), idle_(idle),
        seed_(seed), clock_(clock) {}

  std::optional<std::vector<double>> run(const std::vector<double>& lp_x) override {
    std::optional<std::vector<double>> x = rounding_->run(lp_x);
    if (!x) return x;
    const std::optional<Schedule> rounded = model_.decode(*x);
    if (!rounded || clock_.remaining_s() <= 0.0) return x;
    SolveOptions sub = heuristic_options(seed_ + calls_++, std::min(0.1, 0.01 * clock_.remaining_s()), idle_);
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

enum class Formulation { automatic, big_m, time_flow, budget };
enum class Switch { automatic, on, off };
enum class Pricing { dse, devex };

// Every option of the three backends; a field's initial value is its default.
struct MipOptions {
  PrimalStart start;
  Formulation formulation = Formulation::automatic;
  double window_split = 0.0;
  // mip only
  bool cuts = true;
  Switch path_cuts = Switch::automatic;
  int path_cut_arcs = 2;
  std::string polish = "ils";
  long long polish_idle = -1;
  int strong_branching = -1;
  Pricing pricing = Pricing::dse;
  mip::BnbOptions bnb = [] {
    mip::BnbOptions b;
    b.priorities = false;  // visits-first off: arcs and visits alike (docs/mip.md has the measurement)
    return b;
  }();
};

OptionTable<MipOptions> make_table(Engine engine, const Collaborators& c) {
  using O = MipOptions;
  const bool ours = engine == Engine::ours;
  OptionTable<O> t;
  t.include(primal_start_table(c), &O::start);
  if (ours)
    t.choice("formulation", &O::formulation,
             {{"auto", Formulation::automatic}, {"big-m", Formulation::big_m}, {"time-flow", Formulation::time_flow},
              {"budget", Formulation::budget}},
             "start-time model: big-m (t_i, big-M per arc), time-flow (start carried on arcs), budget (no start "
             "times; exact only without binding windows, else big-m is built) or auto (budget where exact, else "
             "time-flow with constant rewards and big-m with time-dependent ones; docs/defaults.md)");
  else
    t.choice("formulation", &O::formulation,
             {{"auto", Formulation::automatic}, {"big-m", Formulation::big_m}, {"time-flow", Formulation::time_flow}},
             "start-time model: big-m (t_i, big-M per arc), time-flow (start carried on arcs) or auto (time-flow "
             "with constant rewards, big-m with time-dependent ones; docs/defaults.md); budget needs our subtour "
             "separation (mip only)");
  t.number("window-split", &O::window_split, 0, 1,
           "split each visit whose window (clipped to the interval) is wider than this share of the interval into "
           "copies (at most 20) with equal sub-windows, at most one of them visited: the same optimum, with "
           "time-flow an LP at least as tight (0: off; docs/mip.md)");
  if (!ours) return t;

  using B = mip::BnbOptions;
  using L = mip::LpOptions;
  OptionTable<L> lp;
  lp.choice("factor", &L::factor,
            {{"auto", mip::FactorKind::automatic}, {"dense", mip::FactorKind::dense}, {"sparse", mip::FactorKind::sparse}},
            "basis LU: auto, dense (Eigen) or sparse (KLU)")
      .flag("lp-perturb", &L::perturb, "random cost perturbation in every LP solve (against dual degeneracy)")
      .flag("lp-exact-row-weights", &L::exact_new_row_weights,
            "exact dual steepest-edge weights for rows added to the LP (cuts) and after removing binding rows (one "
            "BTRAN per row); false: weight 1")
      .number("lp-primal-tol", &L::primal_tol, 1e-9, 1e-4,
              "primal feasibility tolerance of the LPs (a basic variable counts as infeasible beyond it; incumbents "
              "are accepted within max(1e-6, twice it))");
  OptionTable<B> bnb;
  bnb.number("root-cut-rounds", &B::root_cut_rounds, 0, 10000, "separation rounds at the root")
      .number("root-restarts", &B::root_restarts, 0, 100,
              "times the root's cut loop and reduced-cost fixing run again after that fixing fixed columns (the "
              "c-MIR cuts then use the tightened bounds)")
      .number("node-cut-rounds", &B::node_cut_rounds, 0, 10000, "separation rounds in tree nodes")
      .number("node-cut-depth", &B::node_cut_depth, 0, 100000, "tree depth up to which nodes separate cuts")
      .number("gomory-cuts", &B::gomory_cuts, 0, 100000,
              "Gomory mixed-integer cuts per root separation round, from the optimal tableau (0: none; docs/mip.md "
              "says why they are off by default)")
      .number("mir-cuts", &B::mir_cuts, 0, 100000,
              "c-MIR cuts per root separation round, from aggregations of the LP's rows (the model's and the cuts "
              "so far) with the variable bounds of two-column rows (0: none)")
      .flag("mir-in-tree", &B::mir_in_tree,
            "c-MIR rounds also in the tree nodes that separate (node-cut-depth), from the root's bounds")
      .flag("plunge", &B::plunge, "depth-first plunging between best-bound picks")
      .number("backtrack", &B::backtrack_quotient, 0.0, 1e9,
              "after a dive, take the most recently pushed open node (the last dive's sibling) instead of the best "
              "bound when its bound is within this share of (incumbent - best bound) above the best (0: best bound)")
      .number("reliability", &B::reliability, 0, 1000, "observations before pseudocosts are trusted")
      .flag("visits-first", &B::priorities,
            "branch on the fractional visit (and reward piece) variables before any arc variable; false: all "
            "alike, by fractionality and pseudocosts")
      .number("strong-branching-iterations", &B::strong_branching_iterations, 1, 1000000,
              "dual simplex iterations per strong-branching trial")
      .number("strong-branching-depth", &B::strong_branching_depth, 0, 100000,
              "tree depth up to which nodes strong-branch")
      .flag("lp-cutoff", &B::lp_cutoff,
            "node LPs stop as soon as the dual simplex proves them above the incumbent (the Lagrangian bound of its "
            "duals, every 4 iterations): those nodes are pruned, and such a strong-branching side fixes the column "
            "the other way")
      .flag("drop-implied-rows", &B::drop_implied_rows,
            "after the root's reduced-cost fixing, drop the rows its bounds imply (and turn rows left with one "
            "unfixed column into bounds) for the rest of the tree")
      .number("drop-rows-share", &B::drop_implied_rows_share, 0, 1,
              "drop-implied-rows acts only when at least this share of the LP's rows goes (the smaller LP costs a "
              "fresh factorisation and a re-solve)")
      .include(lp, &B::lp);
  std::vector<std::string> polishers = {"none"};
  for (const std::string& n : c.heuristic_names()) polishers.push_back(n);
  t.flag("cuts", &O::cuts, "separate clique and path cuts (subtour cuts are always separated)")
      .choice("path-cuts", &O::path_cuts, {{"auto", Switch::automatic}, {"on", Switch::on}, {"off", Switch::off}},
              "infeasible two-arc path cuts x_jk + sum_i x_ij <= y_j (i -> j -> k misses a window; with cuts): on, "
              "off, or auto (on with the time-flow formulation)")
      .number("path-cut-arcs", &O::path_cut_arcs, 2, 20,
              "longest infeasible path (in arcs) the path cuts look for: 2 = the two-arc cuts only; from 3, also "
              "x(P) <= y(inner visits of P) for minimal infeasible paths P of up to this many arcs")
      .text("polish", &O::polish, polishers,
            "the tree's primal heuristic runs this gap heuristic (polish-idle idle iterations, at most 0.1 s) from "
            "the route it rounds from the LP; none: the rounding alone")
      .number("polish-idle", &O::polish_idle, -1, 1e9,
              "idle iterations of the tree's polish (-1: 200 with the time-flow formulation, else "
              "primal-start-idle; 0 alike)")
      .number("strong-branching", &O::strong_branching, -1, 1000,
              "unreliable candidates tried per node (reliability branching; 0: most fractional until the "
              "pseudocosts are reliable; -1: 5 with the time-flow formulation, else 0)")
      .choice("pricing", &O::pricing, {{"dse", Pricing::dse}, {"devex", Pricing::devex}},
              "dual simplex pricing: dse (dual steepest edge) or devex (approximate weights: one FTRAN less per "
              "iteration, usually more iterations)")
      .include(bnb, &O::bnb);
  return t;
}

// formulation=auto, from measurements (docs/defaults.md): `mip` takes the
// budget model where it is exact; otherwise, with constant rewards (the OPTW
// files), time-flow: at 60 s it proves 8 of the 39 files with mip and CBC
// alike, big-M 2 and 3; with time-dependent rewards (the office gaps),
// big-M: of 95 office gaps at 2 s, CBC proves 76 on big-M and 70 on
// time-flow, GLPK 75 and 70, and mip's fallback is faster on big-M (median
// 0.472 against 0.575 ms, the same 82 proven).
mip::GapFormulation auto_formulation(const Problem& p, bool ours) {
  bool constant = true;
  for (const Visit& v : p.visits) constant = constant && v.reward.is_constant();
  if (ours) return constant ? mip::GapFormulation::budget_or_time_flow : mip::GapFormulation::budget;
  return constant ? mip::GapFormulation::time_flow : mip::GapFormulation::big_m;
}

class MipGapSolver final : public Backend<MipOptions> {
 public:
  MipGapSolver(Engine e, const Collaborators& c) : engine_(e), collaborators_(c), table_(make_table(e, c)) {}
  std::string name() const override { return engine_name(engine_); }

  Support supports(const Problem& p) const override {
    const std::string why = mip::GapModel::unsupported_reason(p);
    if (!why.empty()) return {false, why};
    if (reward_objective(p) < 0) return {false, "no reward objective (optional_reward or total_reward) to maximise"};
    return {};
  }

 protected:
  const OptionTable<MipOptions>& table() const override { return table_; }
  Result do_solve(const Problem& p, const SolveOptions& opt, const MipOptions& o, const Deadline& clock) override;

 private:
  Engine engine_;
  Collaborators collaborators_;
  OptionTable<MipOptions> table_;
};

Result MipGapSolver::do_solve(const Problem& p, const SolveOptions& opt, const MipOptions& o, const Deadline& clock) {
  Result res;
  mip::BnbOptions bnb = o.bnb;
  bnb.lp.devex_pricing = o.pricing == Pricing::devex;
  mip::GapFormulation formulation = auto_formulation(p, engine_ == Engine::ours);
  switch (o.formulation) {
    case Formulation::big_m: formulation = mip::GapFormulation::big_m; break;
    case Formulation::time_flow: formulation = mip::GapFormulation::time_flow; break;
    case Formulation::budget: formulation = mip::GapFormulation::budget; break;
    case Formulation::automatic: break;
  }
  // Two defaults follow the formulation: on the small office gaps path cuts
  // and strong branching cost more than they save (docs/mip.md has the
  // figures); time-flow is the model for the large windowed OPTW files, where
  // both pay.
  // Primal start first: when the model cannot be built within the time
  // limit, its schedule is the answer (the limit counts from the call).
  std::optional<Result> heuristic_start = run_primal_start(o.start, collaborators_, p, opt, name());
  std::optional<mip::GapModel> built;
  try {
    built.emplace(p, formulation, /*names=*/false, o.window_split, [&clock] { return clock.expired(); });
  } catch (const mip::BuildInterrupted&) {
    const std::string why = "the time limit ran out while the model was being built (" +
                            std::to_string(clock.elapsed_s()) + " s)";
    if (!heuristic_start) return no_schedule(name(), Status::time_limit, why);
    Result r = std::move(*heuristic_start);
    r.status = Status::time_limit;
    r.bound.reset();
    r.bound_objective = -1;
    r.trajectory.clear();
    r.stats = {{"build_time_s", clock.elapsed_s()}};
    r.message = why + "; the schedule is the primal start's";
    return r;
  }
  const mip::GapModel& model = *built;
  const bool tf = model.formulation() == mip::GapFormulation::time_flow;
  const bool path_cuts = o.path_cuts == Switch::on || (o.path_cuts == Switch::automatic && tf);
  const long long polish_idle = o.polish_idle > 0 ? o.polish_idle : tf ? 200 : o.start.idle;
  bnb.strong_branching_candidates = o.strong_branching >= 0 ? o.strong_branching : tf ? 5 : 0;
  const int obj_index = reward_objective(p);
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
                           "the robot cannot even travel from its start to its end site within its interval");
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
  if (heuristic_start && model.num_visits_kept() > 0) offer(heuristic_start->schedule);
  if (start) res.stats["primal_start_reward"] = start_reward;

  mip::MipResult out;
  mip::BnbStats bs;
  if (engine_ == Engine::ours) {
    bnb.node_limit = opt.node_limit;
    bnb.relative_gap = opt.relative_gap;
    bnb.seed = opt.seed;
    // (Only when someone reads it: formatting the line costs about 1% of an office gap.)
    if (opt.log_level >= LogLevel::info)
      bnb.progress = [&](const std::string& line) { log(opt.log_level, LogLevel::info, name() + " " + line); };
    // The clique and path separators' setups grow with visits^2 and more:
    // they watch the clock as the model's building does, and the tree is
    // not searched when it ran out (the start is the answer then).
    const mip::BuildStop stop = [&clock] { return clock.expired(); };
    std::unique_ptr<mip::CutSeparator> subtour, clique, path;
    bool separators_ready = true;
    try {
      subtour = model.make_subtour_separator();
      clique = model.make_clique_separator(stop);
      if (o.cuts && path_cuts) path = model.make_path_separator(o.path_cut_arcs, stop);
    } catch (const mip::BuildInterrupted&) {
      separators_ready = false;
    }
    std::unique_ptr<mip::PrimalHeuristic> tree_heuristic;
    if (auto polisher = o.polish == "none" ? nullptr : collaborators_.make_heuristic(o.polish))
      tree_heuristic =
          std::make_unique<RoundAndPolish>(p, model, std::move(polisher), polish_idle, opt.seed, clock);
    else
      tree_heuristic = model.make_rounding_heuristic();
    std::vector<mip::CutSeparator*> seps;
    // The subtour separator is always on: it also enforces connectivity at
    // integral points (exactness when visits of zero duration share a site).
    seps.push_back(subtour.get());
    if (o.cuts) seps.push_back(clique.get());
    if (path) seps.push_back(path.get());
    bnb.time_limit_s = clock.remaining_s();  // the separators' setup above counts
    if (separators_ready) {
      out = mip::branch_and_bound(model.mip(), bnb, seps, tree_heuristic.get(), start, &bs);
    } else {
      out.status = mip::MipStatus::time_limit;
      out.bound = model.mip().lp.box_bound();
      out.message = "the time limit ran out while the cut separators were being set up (" +
                    std::to_string(clock.elapsed_s()) + " s); the tree search was not started";
      if (start) out.has_solution = true, out.x = *start, out.objective = model.mip().lp.objective(*start);
    }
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
    ro.time_limit_s = clock.remaining_s();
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
      res.message = "the solver's solution does not decode to one route per robot (a subtour of zero-time visits?)";
    } else {
      res.schedule = *sched;
      const double reward = model.reward_of(out.x);
      for (const Objective& ob : p.objectives)
        res.objective.push_back(ob.kind == ObjectiveKind::optional_reward || ob.kind == ObjectiveKind::total_reward ? reward : 0.0);
    }
  }
  if (std::isfinite(out.bound) && res.status != Status::infeasible && res.status != Status::error) {
    res.bound = model.mip().objective_scale * out.bound;
    res.bound_objective = obj_index;
  }
  for (const auto& [t, v] : bs.trajectory) res.trajectory.emplace_back(t, model.mip().objective_scale * v);
  res.stats["improvements"] = static_cast<double>(bs.improvements);
  return res;
}

}  // namespace

std::string write_gap_backend_model(const Problem& p, const std::string& path, const std::string& backend,
                                    const Params& params) {
  // The engine whose model is written: the named exact backend, else cbc's
  // (the model every reference solver gets). Only the keys of its table are
  // read; the caller has validated the rest against the backend it runs.
  const Engine e = backend == "mip" ? Engine::ours : backend == "glpk" ? Engine::glpk : Engine::cbc;
  const OptionTable<MipOptions> t = make_table(e, Collaborators{});
  Params own;
  for (const auto& [k, v] : params)
    for (const OptionSpec& s : t.specs())
      if (s.name == k && k != "primal-start" && k != "polish") own[k] = v;
  const MipOptions o = t.parse(backend, own);
  const bool big_m = o.formulation == Formulation::big_m || o.formulation == Formulation::budget ||
                     (o.formulation == Formulation::automatic &&
                      auto_formulation(p, false) == mip::GapFormulation::big_m);
  const char* f = big_m ? "big-m" : "time-flow";
  return write_model_mps(p, path, f, o.window_split);
}

std::unique_ptr<Solver> make_mip(const Collaborators& c) { return std::make_unique<MipGapSolver>(Engine::ours, c); }
std::unique_ptr<Solver> make_cbc(const Collaborators& c) { return std::make_unique<MipGapSolver>(Engine::cbc, c); }
std::unique_ptr<Solver> make_glpk(const Collaborators& c) { return std::make_unique<MipGapSolver>(Engine::glpk, c); }

}  // namespace exsched
