#pragma once
// The branch-and-bound search (private to bnb/): the Search class, whose
// members live in the bnb/ files by concern (branch_and_bound.cpp: incumbents,
// node LPs and the log; tree_search.cpp: the main tree loop;
// strong_branching.cpp; cut_loop.cpp; reduced_cost_fixing.cpp;
// implied_rows.cpp), and the objective's lattice step.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bnb/branching.hpp"
#include "bnb/node_queue.hpp"
#include "exsched/mip/branch_and_bound.hpp"

namespace exsched::mip::detail {

using Clock = std::chrono::steady_clock;

// True when every objective value of an integer solution is an integer:
// integral costs on integer columns, zero costs elsewhere, integral offset.
// The step g of the objective's lattice: when every nonzero cost sits on an
// integer column and is an integer multiple of g (g = the gcd of the costs),
// every integer solution's objective lies in offset + g Z. 0 when there is
// no such step (a continuous column with a cost, or non-integer costs).
double objective_step(const MipModel& m);

bool is_fractional(const MipModel& m, const std::vector<double>& x, double tol);

class Search {
 public:
  /// The clock's start, when it is earlier than the constructor's (the LP's
  /// setup in the constructor counts against the time limit).
  void start_clock(Clock::time_point t) { t0_ = t; }
  Search(const MipModel& model, const BnbOptions& opt, const std::vector<CutSeparator*>& seps,
         PrimalHeuristic* heur)
      : model_(model), opt_(opt), seps_(seps), heur_(heur), lp_(model.lp, lp_options(opt)),
        pc_(model.lp.num_cols()), step_(objective_step(model)), t0_(Clock::now()),
        priority_(opt.priorities ? model.priority : std::vector<int>(model.priority.size(), 0)) {
    for (int j = 0; j < model.lp.num_cols(); ++j) {
      root_lb_.push_back(model.lp.col_lb(j));
      root_ub_.push_back(model.lp.col_ub(j));
    }
  }

  MipResult run(const std::optional<std::vector<double>>& start, BnbStats& stats);

 private:
  static LpOptions lp_options(const BnbOptions& o) {
    LpOptions l = o.lp;
    l.seed = o.seed;
    return l;
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  double remaining() const { return opt_.time_limit_s - elapsed(); }
  // A node whose bound is this high cannot improve the incumbent enough.
  bool prunable(double bound) const {
    if (!has_inc_) return false;
    const double gap = opt_.relative_gap * std::max(1.0, std::abs(inc_obj_));
    if (bound >= inc_obj_ - gap - 1e-9) return true;
    return step_ > 0.0 && bound > inc_obj_ - step_ + 1e-6;
  }
  // Up to the next value an integer solution can take.
  double rounded_bound(double b) const {
    if (!(step_ > 0.0) || !std::isfinite(b)) return b;
    const double off = model_.lp.offset();
    return off + step_ * std::ceil((b - off) / step_ - 1e-6);
  }
  bool try_incumbent(std::vector<double> x);
  // The LP's objective cutoff: the largest value prunable() does not accept.
  void update_cutoff();
  std::vector<BoundChange> reduced_cost_fixings(double obj) const;
  // After the root's fixings: rows that the root bounds imply are dropped
  // from the LP, and a row left with one column that is not fixed becomes
  // bounds on it (then dropped). Returns the rows dropped, or -1 when the
  // bounds contradict a row (no solution better than the incumbent).
  int drop_implied_rows();
  static constexpr int kNodeInfeasible = -2;
  int strong_branch(const std::vector<double>& x, double obj, std::vector<BoundChange>& fixings);
  void apply_bounds(const Node& node);
  // Solves the LP of the current bounds; false when the node is done
  // (infeasible or pruned); sets stop_ on limits.
  bool solve_lp(double& obj);
  // At the root also Gomory (gomory_cuts) rounds; c-MIR at the root and,
  // with mir_in_tree, in the tree.
  bool cut_loop(int rounds, double& obj, bool root);
  // Rows added since row `first` whose slack is basic (inactive cuts) are
  // removed. Returns how many.
  int remove_inactive_rows(int first);
  void log_progress(bool force);

  const MipModel& model_;
  const BnbOptions& opt_;
  const std::vector<CutSeparator*>& seps_;
  PrimalHeuristic* heur_;
  LpSolver lp_;
  detail::Pseudocosts pc_;
  const double step_;  // objective_step(); 0: none
  Clock::time_point t0_;
  std::vector<double> root_lb_, root_ub_;
  const std::vector<int> priority_;  // the model's branching priorities, or all 0 (BnbOptions::priorities)
  std::vector<int> applied_;  // columns whose LP bounds differ from the root's
  NodeQueue open_;
  bool has_inc_ = false;
  double inc_obj_ = kInf;
  std::vector<double> inc_x_;
  BnbStats* stats_ = nullptr;
  std::optional<MipStatus> stop_;
  std::string error_;
  double last_log_ = -1.0;
  double current_bound_ = -kInf;
  std::vector<Cut> cuts_;
  std::vector<std::size_t> sep_end_;      // cut_loop: where each separator's cuts end in cuts_
  std::vector<std::int64_t> sep_added_;   // cut_loop: cuts added per separator this round
};

}  // namespace exsched::mip::detail
