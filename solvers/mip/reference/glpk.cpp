// GLPK on our models: the LP relaxation through glp_simplex (the LP tests'
// reference) and the MIP through glp_intopt (the `glpk` backend).
//
// Time limits: GLPK's tm_lim counts from inside each call, after GLPK has
// set up its own copy of the problem, and a call returns some time after
// it (on pr10's time-flow model, 51,554 rows, glp_simplex given 1,101 ms
// returned after 1,284 ms). Loading the model into GLPK took 2.4 to 4.3
// times as long as building its triplets (office and OPTW time-flow models,
// 3,753 to 51,554 rows), and each overshoot was below the load's duration.
// So the triplets are timed and GLPK is not started when less than
// kSetupPerTriplets times that is left; the load is timed, and glp_simplex
// and glp_intopt each get the time left less the load's duration (and are
// not started when nothing is left). Not started: status time_limit, no
// solution (the caller keeps the primal start), a message saying so.
#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <cstdio>
#include <vector>

#include "exsched/mip/reference.hpp"

namespace exsched::mip {

namespace {

struct ProbDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};
using Prob = std::unique_ptr<glp_prob, ProbDeleter>;

int bound_type(double lb, double ub) {
  const bool l = std::isfinite(lb), u = std::isfinite(ub);
  if (l && u) return lb == ub ? GLP_FX : GLP_DB;
  if (l) return GLP_LO;
  if (u) return GLP_UP;
  return GLP_FR;
}
double fin(double v) { return std::isfinite(v) ? v : 0.0; }

constexpr double kSetupPerTriplets = 8.0;

// The model as GLPK's triplets (1-based, entry 0 unused), built before any
// GLPK call so that its duration can be measured first.
struct Triplets {
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
};

Triplets triplets(const LpModel& lp) {
  Triplets t;
  for (int i = 0; i < lp.num_rows(); ++i)
    for (const Entry& e : lp.row(i)) {
      t.ia.push_back(i + 1);
      t.ja.push_back(e.index + 1);
      t.ar.push_back(e.value);
    }
  return t;
}

Prob load(const LpModel& lp, Triplets t) {
  glp_term_out(GLP_OFF);
  Prob p(glp_create_prob());
  glp_set_obj_dir(p.get(), GLP_MIN);
  const int n = lp.num_cols(), m = lp.num_rows();
  if (m > 0) glp_add_rows(p.get(), m);
  if (n > 0) glp_add_cols(p.get(), n);
  glp_set_obj_coef(p.get(), 0, lp.offset());
  for (int j = 0; j < n; ++j) {
    glp_set_col_bnds(p.get(), j + 1, bound_type(lp.col_lb(j), lp.col_ub(j)), fin(lp.col_lb(j)), fin(lp.col_ub(j)));
    glp_set_obj_coef(p.get(), j + 1, lp.cost(j));
  }
  for (int i = 0; i < m; ++i)
    glp_set_row_bnds(p.get(), i + 1, bound_type(lp.row_lb(i), lp.row_ub(i)), fin(lp.row_lb(i)), fin(lp.row_ub(i)));
  glp_load_matrix(p.get(), static_cast<int>(t.ia.size()) - 1, t.ia.data(), t.ja.data(), t.ar.data());
  return p;
}
Prob load(const LpModel& lp) { return load(lp, triplets(lp)); }

struct Callback {
  const std::vector<double>* start = nullptr;
  bool start_given = false;
  double bound = -kInf;
  bool bound_known = false;
  std::int64_t nodes = 0;
  std::int64_t node_limit = -1;  // ReferenceOptions::node_limit
  bool node_limit_hit = false;
  // The wall-clock deadline from the call: GLPK's own tm_lim is checked
  // inside its simplex; the callback also stops the tree when it passes.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  int n = 0;
};

void callback(glp_tree* tree, void* info) {
  auto* cb = static_cast<Callback*>(info);
  int active = 0, current = 0, total = 0;
  glp_ios_tree_size(tree, &active, &current, &total);
  cb->nodes = total;
  // GLPK has no node limit of its own: stop when the tree has created more
  // subproblems than allowed (checked at every callback, so it stops within
  // one node of the limit, the same place on every run).
  if (cb->node_limit >= 0 && total > cb->node_limit && !cb->node_limit_hit) {
    cb->node_limit_hit = true;
    glp_ios_terminate(tree);
  }
  if (!cb->node_limit_hit && std::chrono::steady_clock::now() >= cb->deadline) glp_ios_terminate(tree);
  const int best = glp_ios_best_node(tree);
  if (best != 0) {
    cb->bound = glp_ios_node_bound(tree, best);
    cb->bound_known = true;
  }
  if (glp_ios_reason(tree) == GLP_IHEUR && cb->start && !cb->start_given) {
    cb->start_given = true;
    std::vector<double> x(static_cast<std::size_t>(cb->n) + 1);
    std::copy(cb->start->begin(), cb->start->end(), x.begin() + 1);
    glp_ios_heur_sol(tree, x.data());
  }
}

}  // namespace

MipResult glpk_solve_lp(const LpModel& lp) {
  MipResult r;
  Prob p = load(lp);
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  const int ret = glp_simplex(p.get(), &parm);
  if (ret != 0) {
    r.message = "glp_simplex returned " + std::to_string(ret);
    return r;
  }
  switch (glp_get_status(p.get())) {
    case GLP_OPT: r.status = MipStatus::optimal; break;
    case GLP_NOFEAS: r.status = MipStatus::infeasible; break;
    case GLP_UNBND: r.status = MipStatus::unbounded; break;
    default: r.message = "glp_simplex ended undecided"; return r;
  }
  if (r.status == MipStatus::optimal) {
    r.has_solution = true;
    r.objective = glp_get_obj_val(p.get());
    r.x.resize(static_cast<std::size_t>(lp.num_cols()));
    for (int j = 0; j < lp.num_cols(); ++j) r.x[static_cast<std::size_t>(j)] = glp_get_col_prim(p.get(), j + 1);
  }
  return r;
}

MipResult glpk_solve_mip(const MipModel& model, const ReferenceOptions& options) {
  MipResult r;
  const auto t0 = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const bool limited = std::isfinite(options.time_limit_s);
  auto not_started = [&](const std::string& what, double bound, double left, double needed) {
    r.status = MipStatus::time_limit;
    r.bound = bound;
    char buf[160];
    std::snprintf(buf, sizeof buf, " was not started: %.3f s were left, less than the %.3f s estimated for GLPK's setup",
                  std::max(left, 0.0), needed);
    r.message = what + buf;
    return r;
  };
  Triplets trip = triplets(model.lp);
  if (const double needed = kSetupPerTriplets * since(t0), left = options.time_limit_s - since(t0);
      limited && left < needed)
    return not_started("GLPK", model.lp.box_bound(), left, needed);
  const auto load_start = std::chrono::steady_clock::now();
  Prob p = load(model.lp, std::move(trip));
  for (int j = 0; j < model.lp.num_cols(); ++j)
    if (model.integer[static_cast<std::size_t>(j)]) glp_set_col_kind(p.get(), j + 1, GLP_IV);
  // GLPK's setup and wind-down outside its own clock, estimated by the load.
  const double overhead_s = since(load_start);
  auto left_s = [&] { return options.time_limit_s - since(t0) - overhead_s; };
  if (limited && left_s() <= 0.0)
    return not_started("GLPK's simplex", model.lp.box_bound(), left_s() + overhead_s, overhead_s);
  Callback cb;
  cb.n = model.lp.num_cols();
  cb.node_limit = options.node_limit;
  if (options.incumbent) cb.start = &*options.incumbent;
  // The MIP presolver would hand the callback a transformed problem, where
  // our start is meaningless: solve the relaxation first and keep it off.
  glp_smcp lp_parm;
  glp_init_smcp(&lp_parm);
  lp_parm.msg_lev = GLP_MSG_OFF;
  auto left_ms = [&] { return static_cast<int>(std::clamp(left_s() * 1000.0, 1.0, 2e9)); };
  if (limited) {
    cb.deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(std::max(options.time_limit_s, 0.0)));
    lp_parm.tm_lim = left_ms();
  }
  const int lp_ret = glp_simplex(p.get(), &lp_parm);
  if (lp_ret == GLP_ETMLIM) {
    r.status = MipStatus::time_limit;
    r.bound = model.lp.box_bound();
    return r;
  }
  if (lp_ret != 0) {
    r.message = "glp_simplex on the relaxation returned " + std::to_string(lp_ret);
    return r;
  }
  if (glp_get_status(p.get()) == GLP_NOFEAS) {
    r.status = MipStatus::infeasible;
    return r;
  }
  if (glp_get_status(p.get()) == GLP_UNBND) {
    r.status = MipStatus::unbounded;
    return r;
  }
  // The relaxation's optimum bounds the MIP until the tree gives a better one.
  const double root_bound = glp_get_obj_val(p.get());
  if (limited && left_s() <= 0.0)
    return not_started("GLPK's branch-and-cut (after its relaxation)", root_bound, left_s() + overhead_s, overhead_s);
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  parm.mip_gap = options.relative_gap;
  if (limited) parm.tm_lim = left_ms();
  parm.cb_func = callback;
  parm.cb_info = &cb;
  const int ret = glp_intopt(p.get(), &parm);
  r.nodes = cb.nodes;
  const int st = glp_mip_status(p.get());
  if (st == GLP_OPT || st == GLP_FEAS) {
    r.has_solution = true;
    r.objective = glp_mip_obj_val(p.get());
    r.x.resize(static_cast<std::size_t>(model.lp.num_cols()));
    for (int j = 0; j < model.lp.num_cols(); ++j) r.x[static_cast<std::size_t>(j)] = glp_mip_col_val(p.get(), j + 1);
  }
  if (ret == 0 && st == GLP_OPT) {
    r.status = MipStatus::optimal;
    r.bound = r.objective;
  } else if ((ret == 0 && st == GLP_NOFEAS) || ret == GLP_ENOPFS) {
    r.status = MipStatus::infeasible;
  } else if (ret == GLP_ENODFS) {
    r.status = MipStatus::unbounded;
  } else if (ret == GLP_ESTOP && cb.node_limit_hit) {
    r.status = MipStatus::node_limit;
    r.bound = cb.bound_known ? std::max(cb.bound, root_bound) : root_bound;
  } else if (ret == GLP_ETMLIM || ret == GLP_ESTOP) {
    r.status = MipStatus::time_limit;
    r.bound = cb.bound_known ? std::max(cb.bound, root_bound) : root_bound;
  } else if (ret == GLP_EMIPGAP) {
    r.status = MipStatus::optimal;
    r.bound = cb.bound_known ? cb.bound : r.objective;
  } else {
    r.status = MipStatus::error;
    r.message = "glp_intopt returned " + std::to_string(ret);
  }
  // Stopped before any bound was known: the box bound still holds.
  if ((r.status == MipStatus::time_limit || r.status == MipStatus::node_limit) && !std::isfinite(r.bound))
    r.bound = model.lp.box_bound();
  return r;
}

}  // namespace exsched::mip
