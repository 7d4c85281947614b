// The main loop of the branch-and-bound tree: node selection (plunging,
// backtracking, best bound), the node's LP and cuts, the root's fixing and
// restarts, branching, and the result with its proven bound.
#include <algorithm>
#include <cmath>
#include <memory>

#include "bnb/search.hpp"

namespace exsched::mip::detail {

MipResult Search::run(const std::optional<std::vector<double>>& start, BnbStats& stats) {
  stats_ = &stats;
  MipResult res;
  if (start) try_incumbent(*start);
  // Before any LP: the bound of the box alone (no fixing has happened yet,
  // so the root bounds are the model's).
  std::optional<Node> cur = Node{};
  cur->bound = model_.lp.box_bound();
  bool warm = false;  // the LP holds the parent's basis already (plunging)
  bool restarting = false;  // the root again, after its fixing (BnbOptions::root_restarts)
  bool complete = false;
  for (;;) {
    if (!cur) {
      while (!open_.empty() && prunable(open_.best().bound)) (void)open_.pop_best();
      if (open_.empty()) {
        complete = true;
        break;
      }
      // Backtracking: the most recent open node (the sibling of the last
      // dive's deepest node, whose parent's basis and rows are closest to
      // the LP's) when its bound is within backtrack_quotient of the gap
      // between the best bound and the incumbent; else the best bound.
      const double best_bound = open_.best().bound;
      bool back = false;
      if (opt_.backtrack_quotient > 0.0 && has_inc_) {
        const Node& r = open_.recent();
        back = !prunable(r.bound) && r.bound - best_bound <= opt_.backtrack_quotient * (inc_obj_ - best_bound);
      }
      cur = back ? open_.pop_recent() : open_.pop_best();
      warm = false;
    }
    current_bound_ = cur->bound;
    log_progress(false);
    if (remaining() <= 0.0) {
      stop_ = MipStatus::time_limit;
      break;
    }
    if (opt_.node_limit >= 0 && stats.nodes >= opt_.node_limit) {
      stop_ = MipStatus::node_limit;
      break;
    }
    if (prunable(cur->bound)) {
      cur.reset();
      continue;
    }
    apply_bounds(*cur);
    if (!warm && cur->basis) lp_.set_basis(*cur->basis);
    if (!restarting) ++stats.nodes;
    restarting = false;
    stats.max_depth = std::max(stats.max_depth, cur->depth);
    double obj = -kInf;
    const std::int64_t iterations_before = stats.lp_iterations;
    bool alive = solve_lp(obj);
    if (cur->depth > 0) {
      (warm ? stats.plunge_node_iterations : stats.queue_node_iterations) += stats.lp_iterations - iterations_before;
      if (!warm) ++stats.queue_nodes;
    }
    // The gain over the parent's LP value (cur->bound until now) feeds the
    // pseudocosts; then the node's LP value bounds its subtree (kept if a
    // limit stops us here).
    if ((lp_.status() == LpStatus::optimal || lp_.status() == LpStatus::cutoff) && cur->branch_col >= 0) {
      pc_.observe(cur->branch_col, cur->branch_up, cur->branch_frac, obj - cur->bound);
      if (obj > cur->bound) ++stats.branch_gains;
    }
    if (lp_.status() == LpStatus::optimal) cur->bound = std::max(cur->bound, obj);
    if (stop_) break;
    if (alive) {
      const bool root = cur->depth == 0;
      const int rounds = root ? opt_.root_cut_rounds : cur->depth <= opt_.node_cut_depth ? opt_.node_cut_rounds : 0;
      alive = cut_loop(rounds, obj, root);
      if (stop_) break;
      if (root) {
        stats.root_bound = alive ? obj : (has_inc_ ? inc_obj_ : kInf);
        stats.root_time_s = elapsed();
        stats.root_iterations = stats.lp_iterations;
        // Drop the root cuts that ended inactive (basic slack), before any
        // basis is stored in a node: stored bases must keep their row indices.
        // A root that will not branch (integral, or pruned by its bound) ends
        // here, and the re-solve of the smaller LP would be wasted.
        if (alive && !prunable(obj) && is_fractional(model_, std::vector<double>(lp_.x().begin(), lp_.x().end()),
                                                     opt_.integrality_tol)) {
          if (remove_inactive_rows(model_.lp.num_rows()) > 0) {
            alive = solve_lp(obj);
            if (stop_) break;
          }
        }
      }
    }
    if (!alive) {
      cur.reset();
      continue;
    }
    std::vector<double> x(lp_.x().begin(), lp_.x().end());
    if (!is_fractional(model_, x, opt_.integrality_tol)) {
      try_incumbent(x);
      cur.reset();
      continue;
    }
    if (heur_ && (cur->depth == 0 || stats.nodes % std::max(1, opt_.heuristic_frequency) == 0))
      if (auto h = heur_->run(x)) try_incumbent(std::move(*h));
    if (prunable(obj)) {
      cur.reset();
      continue;
    }
    // Reduced-cost fixing: a nonbasic integer column whose move off its bound
    // would push the bound past the incumbent stays at that bound below
    // this node (at the root: for good).
    std::vector<BoundChange> fixings = reduced_cost_fixings(obj);
    if (cur->depth == 0) {
      const std::size_t fixed_now = fixings.size();
      for (const BoundChange& c : fixings) {
        root_lb_[static_cast<std::size_t>(c.col)] = c.lb;
        root_ub_[static_cast<std::size_t>(c.col)] = c.ub;
        lp_.set_col_bounds(c.col, c.lb, c.ub);
      }
      stats.fixed_at_root += static_cast<std::int64_t>(fixed_now);
      fixings.clear();
      // A smaller root LP for the whole tree: drop the rows the fixings made
      // redundant, and solve again (the optimum is the same; the basis may
      // have lost rows).
      const int dropped = opt_.drop_implied_rows ? drop_implied_rows() : 0;
      if (dropped < 0) {
        cur.reset();
        continue;
      }
      if (dropped > 0) {
        stats.rows_dropped_at_root += dropped;
        if (!solve_lp(obj)) {
          if (stop_) break;
          cur.reset();
          continue;
        }
        x.assign(lp_.x().begin(), lp_.x().end());
        if (!is_fractional(model_, x, opt_.integrality_tol)) {
          try_incumbent(x);
          cur.reset();
          continue;
        }
      }
      // Root restart: with columns fixed for good (and the MIR bounds
      // tightened with them), the root's cut loop and fixing run again.
      if (fixed_now > 0 && stats.root_restarts < opt_.root_restarts) {
        ++stats.root_restarts;
        restarting = true;
        warm = true;
        continue;
      }
      stats.root_rows = lp_.num_rows();
      stats.root_nonzeros = static_cast<std::int64_t>(lp_.model().num_nonzeros());
    }
    const int j = opt_.strong_branching_candidates > 0 && cur->depth <= opt_.strong_branching_depth
                      ? strong_branch(x, obj, fixings)
                      : detail::select_branching_column(model_, priority_, x, pc_, opt_.integrality_tol, opt_.reliability);
    if (j == kNodeInfeasible) {
      cur.reset();
      continue;
    }
    if (j < 0) {
      // Strong branching fixed every candidate: re-solve this node with the fixings.
      Node again = *cur;
      again.changes.insert(again.changes.end(), fixings.begin(), fixings.end());
      again.bound = obj;
      cur = std::move(again);
      warm = true;
      continue;
    }
    const auto ju = static_cast<std::size_t>(j);
    const double v = x[ju], f = v - std::floor(v);
    auto basis = std::make_shared<const LpBasis>(lp_.basis());
    Node down, up;
    for (Node* c : {&down, &up}) {
      c->changes = cur->changes;
      c->basis = basis;
      c->bound = obj;
      c->depth = cur->depth + 1;
      c->branch_col = j;
      c->branch_frac = f;
    }
    for (Node* c : {&down, &up}) c->changes.insert(c->changes.end(), fixings.begin(), fixings.end());
    down.branch_up = false;
    up.branch_up = true;
    down.changes.push_back({j, lp_.model().col_lb(j), std::floor(v)});
    up.changes.push_back({j, std::ceil(v), lp_.model().col_ub(j)});
    if (opt_.plunge) {
      // Dive towards the nearer integer; the sibling waits in the queue.
      const bool up_first = f >= 0.5;
      open_.push(up_first ? std::move(down) : std::move(up));
      cur = up_first ? std::move(up) : std::move(down);
      warm = true;
    } else {
      open_.push(std::move(down));
      open_.push(std::move(up));
      cur.reset();
    }
  }
  log_progress(true);

  // Proven bound: the best open node (and the one interrupted).
  double lb = has_inc_ ? inc_obj_ : kInf;
  if (!complete) {
    if (cur) lb = std::min(lb, std::max(cur->bound, current_bound_));
    if (!open_.empty()) lb = std::min(lb, open_.best().bound);
  }
  res.nodes = stats.nodes;
  res.lp_iterations = stats.lp_iterations;
  res.has_solution = has_inc_;
  if (has_inc_) {
    res.x = inc_x_;
    res.objective = inc_obj_;
  }
  if (stop_ == MipStatus::unbounded) {
    res.status = MipStatus::unbounded;
    return res;
  }
  if (stop_ == MipStatus::error) {
    res.status = MipStatus::error;
    res.message = error_;
    res.bound = -kInf;
    return res;
  }
  res.bound = std::min(rounded_bound(lb), has_inc_ ? inc_obj_ : kInf);
  const bool gap_closed = has_inc_ && (complete || prunable(lb));
  if (gap_closed) {
    res.status = MipStatus::optimal;
  } else if (complete) {
    res.status = MipStatus::infeasible;
    res.bound = kInf;
  } else {
    res.status = *stop_;
  }
  return res;
}

}  // namespace exsched::mip::detail
