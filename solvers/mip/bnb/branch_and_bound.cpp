// The branch-and-bound loop. See branch_and_bound.hpp for the contract and
// docs/mip.md for the algorithm.
#include "exsched/mip/branch_and_bound.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <tuple>

#include "bnb/branching.hpp"
#include "bnb/gomory.hpp"
#include "bnb/mir.hpp"

namespace exsched::mip {

double Cut::violation(const std::vector<double>& x) const {
  double a = 0.0;
  for (const Entry& e : entries) a += e.value * x[static_cast<std::size_t>(e.index)];
  return std::max({0.0, lb - a, a - ub});
}

bool is_mip_feasible(const MipModel& model, const std::vector<double>& x, double tol, double int_tol) {
  if (static_cast<int>(x.size()) != model.lp.num_cols()) return false;
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return model.lp.max_violation(x) <= tol && max_integrality_violation(model, x) <= int_tol;
}

namespace {

using Clock = std::chrono::steady_clock;

struct BoundChange {
  int col;
  double lb, ub;
};

struct Node {
  std::vector<BoundChange> changes;           // relative to the root bounds, applied in order
  std::shared_ptr<const LpBasis> basis;       // the parent's optimal basis
  double bound = -kInf;                       // the parent's LP objective
  int depth = 0;
  int branch_col = -1;                        // how this node was made (for pseudocosts)
  bool branch_up = false;
  double branch_frac = 0.0;
};

// The open nodes: best bound first (ties: deeper first), and also in the
// order they were pushed, for backtracking to the most recent one.
class NodeQueue {
 public:
  bool empty() const { return best_.empty(); }
  std::size_t size() const { return best_.size(); }
  const Node& best() const { return pool_[std::get<2>(*best_.begin())]; }
  void push(Node n) {
    const std::size_t id = pool_.size();
    best_.insert({n.bound, -n.depth, id});
    pool_.push_back(std::move(n));
    stack_.push_back(id);
  }
  Node pop_best() { return take(std::get<2>(*best_.begin())); }
  // The most recently pushed node still open (the queue must not be empty).
  const Node& recent() {
    while (!open(stack_.back())) stack_.pop_back();
    return pool_[stack_.back()];
  }
  Node pop_recent() {
    (void)recent();
    const std::size_t id = stack_.back();
    stack_.pop_back();
    return take(id);
  }

 private:
  bool open(std::size_t id) const { return pool_[id].depth >= 0; }
  Node take(std::size_t id) {
    Node& n = pool_[id];
    best_.erase({n.bound, -n.depth, id});
    Node out = std::move(n);
    n = Node{};
    n.depth = -1;  // taken (its changes and basis are released)
    return out;
  }
  std::vector<Node> pool_;
  std::set<std::tuple<double, int, std::size_t>> best_;
  std::vector<std::size_t> stack_;
};

// True when every objective value of an integer solution is an integer:
// integral costs on integer columns, zero costs elsewhere, integral offset.
// The step g of the objective's lattice: when every nonzero cost sits on an
// integer column and is an integer multiple of g (g = the gcd of the costs),
// every integer solution's objective lies in offset + g Z. 0 when there is
// no such step (a continuous column with a cost, or non-integer costs).
double objective_step(const MipModel& m) {
  long long g = 0;
  for (int j = 0; j < m.lp.num_cols(); ++j) {
    const double c = m.lp.cost(j);
    if (c == 0.0) continue;
    if (!m.integer[static_cast<std::size_t>(j)] || c != std::round(c) || std::abs(c) > 1e15) return 0.0;
    g = std::gcd(g, static_cast<long long>(std::llround(std::abs(c))));
  }
  return static_cast<double>(g);
}

bool is_fractional(const MipModel& m, const std::vector<double>& x, double tol) {
  return max_integrality_violation(m, x) > tol;
}

class Search {
 public:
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

bool Search::try_incumbent(std::vector<double> x) {
  // An integral LP solution is feasible within lp.primal_tol: never reject it for round-off.
  const double tol = std::max(opt_.feasibility_tol, 2.0 * opt_.lp.primal_tol);
  if (!is_mip_feasible(model_, x, tol, opt_.integrality_tol)) return false;
  for (std::size_t j = 0; j < x.size(); ++j)
    if (model_.integer[j]) x[j] = std::round(x[j]);
  // Lazily enforced constraints: a separator must accept the point.
  for (CutSeparator* s : seps_) {
    cuts_.clear();
    s->separate(x, cuts_);
    for (const Cut& c : cuts_)
      if (c.violation(x) > tol) return false;
  }
  const double obj = model_.lp.objective(x);
  if (has_inc_ && obj >= inc_obj_ - 1e-9) return false;
  has_inc_ = true;
  inc_obj_ = obj;
  inc_x_ = std::move(x);
  update_cutoff();
  ++stats_->improvements;
  stats_->trajectory.emplace_back(elapsed(), obj);
  return true;
}

void Search::update_cutoff() {
  if (!opt_.lp_cutoff || !has_inc_) return;
  // prunable(b): b >= inc - gap - 1e-9, or (with a step) b > inc - step + 1e-6.
  double c = inc_obj_ - opt_.relative_gap * std::max(1.0, std::abs(inc_obj_)) - 1e-9;
  if (step_ > 0.0) c = std::min(c, inc_obj_ - step_ + 1e-6);
  lp_.set_objective_cutoff(c);
}

// Reliability branching: the unreliable candidates (most fractional first,
// at most strong_branching_candidates) are tried both ways with a few dual
// iterations; their gains feed the pseudocosts, a side found infeasible
// fixes the column the other way below this node (added to `fixings`), and
// the product score over all candidates picks the column.
int Search::strong_branch(const std::vector<double>& x, double obj, std::vector<BoundChange>& fixings) {
  std::vector<std::pair<double, int>> unreliable;  // (distance from 1/2, column)
  int top = INT_MIN;
  std::vector<int> cand;
  for (int j = 0; j < model_.lp.num_cols(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!model_.integer[k]) continue;
    const double f = x[k] - std::floor(x[k]);
    if (f <= opt_.integrality_tol || f >= 1.0 - opt_.integrality_tol) continue;
    if (priority_[k] > top) {
      top = priority_[k];
      cand.clear();
      unreliable.clear();
    }
    if (priority_[k] < top) continue;
    cand.push_back(j);
    if (!pc_.reliable(j, opt_.reliability)) unreliable.push_back({std::abs(f - 0.5), j});
  }
  if (cand.empty()) return -1;
  std::sort(unreliable.begin(), unreliable.end());
  if (unreliable.size() > static_cast<std::size_t>(opt_.strong_branching_candidates))
    unreliable.resize(static_cast<std::size_t>(opt_.strong_branching_candidates));
  if (!unreliable.empty()) {
    const LpBasis saved = lp_.basis();
    lp_.set_iteration_limit(opt_.strong_branching_iterations);
    for (const auto& [dist, j] : unreliable) {
      const auto k = static_cast<std::size_t>(j);
      const double lb = lp_.model().col_lb(j), ub = lp_.model().col_ub(j);
      const double f = x[k] - std::floor(x[k]);
      bool infeasible[2] = {false, false};
      for (int up = 0; up < 2; ++up) {
        if (remaining() <= 0.0) break;
        if (up) lp_.set_col_bounds(j, std::ceil(x[k]), ub);
        else lp_.set_col_bounds(j, lb, std::floor(x[k]));
        const LpStatus st = lp_.solve(remaining());
        stats_->lp_iterations += lp_.last_iterations();
        stats_->strong_branching_iterations += lp_.last_iterations();
        stats_->primal_iterations += lp_.last_primal_iterations();
        if (st == LpStatus::cutoff) ++stats_->lp_cutoffs;
        if (st == LpStatus::infeasible || st == LpStatus::cutoff) infeasible[up] = true;  // no improving solution there
        else if (st == LpStatus::optimal || st == LpStatus::iteration_limit)
          pc_.observe(j, up == 1, f, lp_.objective() - obj);  // dual objective: a valid lower bound
        lp_.set_col_bounds(j, lb, ub);
      }
      if (infeasible[0] && infeasible[1]) {
        lp_.set_iteration_limit(-1);
        return kNodeInfeasible;
      }
      if (infeasible[0] != infeasible[1]) {
        const double v = infeasible[0] ? std::ceil(x[k]) : std::floor(x[k]);
        const BoundChange c = infeasible[0] ? BoundChange{j, v, ub} : BoundChange{j, lb, v};
        fixings.push_back(c);
      }
    }
    lp_.set_iteration_limit(-1);
    lp_.set_basis(saved);
  }
  int best = -1;
  double best_score = -1.0;
  for (int j : cand) {
    bool fixed = false;
    for (const BoundChange& c : fixings) fixed = fixed || c.col == j;
    if (fixed) continue;
    const double f = x[static_cast<std::size_t>(j)] - std::floor(x[static_cast<std::size_t>(j)]);
    const double score = std::max(1e-6, pc_.down(j) * f) * std::max(1e-6, pc_.up(j) * (1.0 - f));
    if (score > best_score) best_score = score, best = j;
  }
  return best;
}

std::vector<BoundChange> Search::reduced_cost_fixings(double obj) const {
  std::vector<BoundChange> out;
  if (!has_inc_ || !opt_.reduced_cost_fixing) return out;
  // Any improving solution has objective below this.
  double threshold = inc_obj_ - opt_.relative_gap * std::max(1.0, std::abs(inc_obj_));
  if (step_ > 0.0) threshold = std::min(threshold, inc_obj_ - step_ + 1e-6);
  const double slack = threshold - obj;
  if (!(slack > 0.0)) return out;
  const LpBasis b = lp_.basis();
  const auto d = lp_.reduced_costs();
  const LpModel& m = lp_.model();
  for (int j = 0; j < m.num_cols(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!model_.integer[k] || m.col_lb(j) == m.col_ub(j)) continue;
    const double range = m.col_ub(j) - m.col_lb(j);
    if (b.cols[k] == VarStatus::at_lower && d[k] * range > slack + 1e-9 && std::isfinite(range))
      out.push_back({j, m.col_lb(j), m.col_lb(j)});
    else if (b.cols[k] == VarStatus::at_upper && -d[k] * range > slack + 1e-9 && std::isfinite(range))
      out.push_back({j, m.col_ub(j), m.col_ub(j)});
  }
  return out;
}

int Search::drop_implied_rows() {
  const LpModel& m = lp_.model();
  // Work on copies of the bounds: nothing changes unless enough rows go.
  std::vector<double> lb(static_cast<std::size_t>(m.num_cols())), ub(lb.size());
  for (int j = 0; j < m.num_cols(); ++j) {
    lb[static_cast<std::size_t>(j)] = m.col_lb(j);
    ub[static_cast<std::size_t>(j)] = m.col_ub(j);
  }
  std::vector<int> tightened_cols;
  std::vector<char> drop(static_cast<std::size_t>(m.num_rows()), 0);
  for (int pass = 0; pass < 4; ++pass) {
    bool tightened = false;
    for (int i = 0; i < m.num_rows(); ++i) {
      if (drop[static_cast<std::size_t>(i)]) continue;
      // Activity range over the bounds (sums of finite or same-signed infinite terms).
      double lo = 0.0, hi = 0.0, fixed = 0.0, a = 0.0;
      int free_col = -1, nfree = 0;
      for (const Entry& e : m.row(i)) {
        const double l = lb[static_cast<std::size_t>(e.index)], u = ub[static_cast<std::size_t>(e.index)];
        if (l == u) {
          fixed += e.value * l;
        } else {
          ++nfree;
          free_col = e.index;
          a = e.value;
        }
        lo += e.value > 0.0 ? e.value * l : e.value * u;
        hi += e.value > 0.0 ? e.value * u : e.value * l;
      }
      const double rl = m.row_lb(i), ru = m.row_ub(i);
      const double scale = 1.0 + std::max(std::isfinite(rl) ? std::abs(rl) : 0.0, std::isfinite(ru) ? std::abs(ru) : 0.0);
      // Dropping asks for a margin far below the LP's tolerances; calling
      // the bounds contradictory asks for more than the LP and the
      // incumbent check accept (the LP solution itself satisfies the row
      // within its primal tolerance).
      const double tol = opt_.feasibility_tol * 1e-3 * scale;
      const double contradiction = opt_.feasibility_tol * 10.0 * scale;
      if (lo >= rl - tol && hi <= ru + tol) {
        drop[static_cast<std::size_t>(i)] = 1;
        continue;
      }
      if (nfree == 0) {
        if (lo < rl - contradiction || hi > ru + contradiction) return -1;  // every column fixed, and the row violated
        continue;                                                          // (within the tolerances: keep the row)
      }
      if (nfree > 1) continue;
      // rl <= fixed + a x <= ru.
      const auto k = static_cast<std::size_t>(free_col);
      double nl = a > 0.0 ? (rl - fixed) / a : (ru - fixed) / a;
      double nu = a > 0.0 ? (ru - fixed) / a : (rl - fixed) / a;
      if (model_.integer[k]) {
        nl = std::ceil(nl - opt_.integrality_tol);
        nu = std::floor(nu + opt_.integrality_tol);
      } else {
        // Round-off must not cut off what the row allows.
        const double slack = tol / std::max(1.0, std::abs(a));
        nl -= slack;
        nu += slack;
      }
      nl = std::max(nl, lb[k]);
      nu = std::min(nu, ub[k]);
      if (nl > nu + contradiction) return -1;
      if (nl > nu) {  // crossed within the tolerances: keep the row and the bounds
        continue;
      }
      lb[k] = nl;
      ub[k] = nu;
      tightened_cols.push_back(free_col);
      drop[static_cast<std::size_t>(i)] = 1;
      tightened = true;
    }
    if (!tightened) break;
  }
  std::vector<int> rows;
  for (int i = 0; i < m.num_rows(); ++i)
    if (drop[static_cast<std::size_t>(i)]) rows.push_back(i);
  // Removing rows costs a fresh factorisation and a re-solve: only worth it
  // when a good share of the LP goes.
  if (rows.empty() || static_cast<double>(rows.size()) < opt_.drop_implied_rows_share * m.num_rows()) return 0;
  for (int j : tightened_cols) {
    const auto k = static_cast<std::size_t>(j);
    root_lb_[k] = lb[k];
    root_ub_[k] = ub[k];
    lp_.set_col_bounds(j, lb[k], ub[k]);
  }
  lp_.remove_rows(rows);
  return static_cast<int>(rows.size());
}

void Search::apply_bounds(const Node& node) {
  for (int j : applied_)
    lp_.set_col_bounds(j, root_lb_[static_cast<std::size_t>(j)], root_ub_[static_cast<std::size_t>(j)]);
  applied_.clear();
  for (const BoundChange& c : node.changes) {
    lp_.set_col_bounds(c.col, c.lb, c.ub);
    applied_.push_back(c.col);
  }
}

bool Search::solve_lp(double& obj) {
  if (remaining() <= 0.0) {
    stop_ = MipStatus::time_limit;
    return false;
  }
  LpStatus st = lp_.solve(remaining());
  stats_->lp_iterations += lp_.last_iterations();
  stats_->primal_iterations += lp_.last_primal_iterations();
  if (st == LpStatus::numerical_error || st == LpStatus::iteration_limit) {
    // Start this LP over from the slack basis before giving up on it.
    lp_.reset_basis();
    st = lp_.solve(remaining());
    stats_->lp_iterations += lp_.last_iterations();
    stats_->primal_iterations += lp_.last_primal_iterations();
  }
  if (st == LpStatus::cutoff) {
    obj = lp_.objective();  // the dual bound that stopped it
    ++stats_->lp_cutoffs;
    if (prunable(obj)) return false;
    // (Not expected: the cutoff is what prunable() accepts.) Solve it out.
    lp_.set_objective_cutoff(kInf);
    st = lp_.solve(remaining());
    stats_->lp_iterations += lp_.last_iterations();
    stats_->primal_iterations += lp_.last_primal_iterations();
    update_cutoff();
  }
  switch (st) {
    case LpStatus::optimal:
      obj = lp_.objective();
      return !prunable(obj);
    case LpStatus::infeasible:
    case LpStatus::cutoff:
      return false;
    case LpStatus::time_limit:
      stop_ = MipStatus::time_limit;
      return false;
    case LpStatus::unbounded:
      stop_ = MipStatus::unbounded;
      return false;
    default:
      stop_ = MipStatus::error;
      error_ = std::string("LP ") + to_string(st) + " in node " + std::to_string(stats_->nodes);
      return false;
  }
}

// Separation rounds at the current node. Returns false when the node is done.
bool Search::cut_loop(int rounds, double& obj, bool root) {
  int stalls = 0;
  for (int round = 0;; ++round) {
    const std::vector<double> x(lp_.x().begin(), lp_.x().end());
    const bool frac = is_fractional(model_, x, opt_.integrality_tol);
    const bool gomory = root && frac && opt_.gomory_cuts > 0;
    const bool mir = (root || opt_.mir_in_tree) && frac && opt_.mir_cuts > 0;
    if ((seps_.empty() && !gomory && !mir) || (frac && round >= rounds)) return true;
    cuts_.clear();
    sep_end_.clear();  // cuts_[sep_end_[t-1], sep_end_[t]) came from seps_[t]
    for (CutSeparator* s : seps_) {
      s->separate(x, cuts_);
      sep_end_.push_back(cuts_.size());
    }
    const std::size_t model_cuts = cuts_.size();
    if (gomory) {
      detail::GomoryOptions g;
      g.max_cuts = opt_.gomory_cuts;
      detail::gomory_cuts(model_, lp_, g, cuts_);
    }
    const std::size_t gomory_end = cuts_.size();
    if (mir) {
      detail::MirOptions o;
      o.max_cuts = opt_.mir_cuts;
      detail::mir_cuts(model_, lp_.model(), root_lb_, root_ub_, x, o, cuts_);
    }
    std::vector<LpSolver::Row> rows;
    sep_added_.assign(seps_.size(), 0);
    for (std::size_t k = 0; k < cuts_.size(); ++k) {
      const Cut& c = cuts_[k];
      if (c.violation(x) <= 1e-6) continue;
      rows.push_back({c.lb, c.ub, c.entries});
      if (k < model_cuts)
        ++sep_added_[static_cast<std::size_t>(std::upper_bound(sep_end_.begin(), sep_end_.end(), k) - sep_end_.begin())];
      if (k >= model_cuts && k < gomory_end) ++stats_->gomory_cuts;
      if (k >= gomory_end) ++stats_->mir_cuts;
    }
    for (std::size_t t = 0; t < seps_.size(); ++t)
      if (sep_added_[t] > 0) stats_->separator_cuts[seps_[t]->name()] += sep_added_[t];
    const int added = static_cast<int>(rows.size());
    if (added == 0) return true;
    // At the root, the cuts of earlier rounds that are no longer binding
    // (basic slack) leave before the new ones come: the root LP stays the
    // model's size plus the binding cuts (c-MIR rounds add many).
    if (root && round > 0) remove_inactive_rows(model_.lp.num_rows());
    lp_.add_rows(rows);
    stats_->cuts += added;
    const double before = obj;
    const std::int64_t iterations_before = stats_->lp_iterations;
    const bool solved = solve_lp(obj);
    stats_->cut_iterations += stats_->lp_iterations - iterations_before;
    if (!solved) return false;
    current_bound_ = std::max(current_bound_, obj);
    if (frac && obj - before <= 1e-6 * std::max(1.0, std::abs(obj))) {
      if (++stalls >= (root ? 3 : 1)) return true;
    } else {
      stalls = 0;
    }
  }
}

int Search::remove_inactive_rows(int first) {
  const LpBasis b = lp_.basis();
  std::vector<int> inactive;
  for (int i = first; i < lp_.num_rows(); ++i)
    if (b.rows[static_cast<std::size_t>(i)] == VarStatus::basic) inactive.push_back(i);
  if (!inactive.empty()) lp_.remove_rows(inactive);
  return static_cast<int>(inactive.size());
}

void Search::log_progress(bool force) {
  if (!opt_.progress) return;
  const double t = elapsed();
  if (!force && t - last_log_ < opt_.log_interval_s) return;
  last_log_ = t;
  double lb = current_bound_;
  if (!open_.empty()) lb = std::min(lb, open_.best().bound);
  char buf[256];
  const double gap = has_inc_ ? (inc_obj_ - lb) / std::max(1.0, std::abs(inc_obj_)) : kInf;
  std::snprintf(buf, sizeof buf, "bnb: nodes %lld open %zu bound %.6g incumbent %.6g gap %.3g%% elapsed %.1f s",
                static_cast<long long>(stats_->nodes), open_.size(), model_.objective_scale * lb,
                has_inc_ ? model_.objective_scale * inc_obj_ : kInf, 100.0 * gap, t);
  opt_.progress(buf);
}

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

}  // namespace

MipResult branch_and_bound(const MipModel& model, const BnbOptions& options,
                           const std::vector<CutSeparator*>& separators, PrimalHeuristic* heuristic,
                           const std::optional<std::vector<double>>& incumbent, BnbStats* stats) {
  BnbStats local;
  BnbStats& st = stats ? *stats : local;
  st = BnbStats{};
  Search search(model, options, separators, heuristic);
  return search.run(incumbent, st);
}

}  // namespace exsched::mip
