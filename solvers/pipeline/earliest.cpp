// Exact "as early as possible" scheduling of a set of visits (Section 5.1, step 2).
#include "exsched/solvers/pipeline/earliest.hpp"
#include "search_budget.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace exsched {

namespace {

using detail::kEps;
// Dominance memo (same visited set, same last visit) is kept up to this many
// visits (the set is a bitmask); below kMemoFrom visits it costs more than it saves.
constexpr std::size_t kMemoUpTo = 24;
constexpr std::size_t kMemoFrom = 7;

class Search {
 public:
  Search(const Problem& p, std::span<const TimedVisit> visits, const EarliestOptions& o)
      : p_(p),
        m_(p.travel->matrix),
        opt_(o),
        n_(visits.size()),
        end_(p.robots[0].end),
        t_end_(p.robots[0].t_end),
        budget_{o} {
    for (const TimedVisit& tv : visits) {
      const Visit& v = p.visit(tv.visit);
      ids_.push_back(tv.visit);
      from_.push_back(v.from);
      to_.push_back(v.to);
      dur_.push_back(v.duration);
      open_.push_back(tv.open);
      close_.push_back(tv.close);
      tail_.push_back(m_(v.to, end_));
    }
    // Cheapest way into j from another visit of the set: start_j >= t + this
    // when j's predecessor is not the current last visit (no triangle inequality needed).
    delta_in_.assign(n_, kInfTime);
    for (std::size_t j = 0; j < n_; ++j)
      for (std::size_t k = 0; k < n_; ++k)
        if (k != j) delta_in_[j] = std::min(delta_in_[j], dur_[k] + m_(to_[k], from_[j]));
    visited_.assign(n_, 0);
    children_.resize(n_);
    use_memo_ = n_ >= kMemoFrom && n_ <= kMemoUpTo;
  }

  EarliestResult run() {
    EarliestResult r;
    if (!validate(r)) return r;
    const Robot& rb = p_.robots[0];
    dfs(0, rb.start, rb.t_begin, 0.0, 0);
    r.orders = orders_;
    if (have_best_) {
      r.start_sum = best_sum_;
      for (std::size_t k = 0; k < n_; ++k) r.route.push_back({ids_[best_order_[k]], best_start_[k]});
    }
    budget_.finish(r, have_best_,
                   "no order of the " + std::to_string(n_) + " visits fits their windows and the interval");
    return r;
  }

 private:
  bool validate(EarliestResult& r) { return check_visit_set(p_, ids_, r); }

  // True when a stored state with this set and last visit is at least as good
  // (free no later, sum no larger): every completion of ours is one of its.
  bool dominated(std::uint64_t mask, std::size_t last, Time t, double sum) {
    auto& front = memo_[(mask << 5) | last];
    for (const auto& [ft, fs] : front)
      if (ft <= t && fs <= sum) return true;
    std::erase_if(front, [&](const std::pair<Time, double>& e) { return t <= e.first && sum <= e.second; });
    front.emplace_back(t, sum);
    return false;
  }

  void dfs(std::size_t depth, SiteId cur, Time t, double sum, std::uint64_t mask) {
    if (budget_.stopped != Status::optimal || done_ || budget_.stop_now()) return;
    if (depth == n_) {
      if (t + m_(cur, end_) > t_end_ + kEps) return;
      ++orders_;
      if (!have_best_ || sum < best_sum_ - kEps) {
        have_best_ = true;
        best_sum_ = sum;
        best_order_ = order_;
        best_start_ = start_;
      }
      if (opt_.first_feasible) done_ = true;
      return;
    }
    // Lower bound on the final sum, and early infeasibility of any remaining visit.
    double lb = sum;
    for (std::size_t j = 0; j < n_; ++j) {
      if (visited_[j]) continue;
      const Time e = std::max(open_[j], t + std::min(m_(cur, from_[j]), delta_in_[j]));
      if (e > close_[j] + kEps || e + dur_[j] + tail_[j] > t_end_ + kEps) return;
      lb += e;
    }
    if (have_best_ && lb >= best_sum_ - kEps) return;

    auto& kids = children_[depth];
    kids.clear();
    for (std::size_t j = 0; j < n_; ++j) {
      if (visited_[j]) continue;
      const Time s = std::max(open_[j], t + m_(cur, from_[j]));
      if (s > close_[j] + kEps || s + dur_[j] + tail_[j] > t_end_ + kEps) continue;
      kids.emplace_back(s, j);
    }
    // Earliest first: a good incumbent early makes the bound bite.
    std::sort(kids.begin(), kids.end());
    for (std::size_t c = 0; c < kids.size(); ++c) {
      const auto [s, j] = children_[depth][c];
      const std::uint64_t next_mask = use_memo_ ? (mask | (std::uint64_t{1} << j)) : 0;
      if (use_memo_ && dominated(next_mask, j, s + dur_[j], sum + s)) continue;
      visited_[j] = 1;
      order_.push_back(j);
      start_.push_back(s);
      dfs(depth + 1, to_[j], s + dur_[j], sum + s, next_mask);
      order_.pop_back();
      start_.pop_back();
      visited_[j] = 0;
      if (budget_.stopped != Status::optimal || done_) return;
    }
  }

  const Problem& p_;
  const TravelMatrix& m_;
  const EarliestOptions& opt_;
  std::size_t n_;
  SiteId end_;
  Time t_end_;
  std::vector<VisitId> ids_;
  std::vector<SiteId> from_, to_;
  std::vector<Time> dur_, open_, close_, tail_, delta_in_;
  std::vector<char> visited_;
  std::vector<std::vector<std::pair<Time, std::size_t>>> children_;
  std::vector<std::size_t> order_;
  std::vector<Time> start_;
  bool use_memo_ = false;
  std::unordered_map<std::uint64_t, std::vector<std::pair<Time, double>>> memo_;

  detail::SearchBudget budget_;
  std::int64_t orders_ = 0;
  bool done_ = false;
  bool have_best_ = false;
  double best_sum_ = kInfTime;
  std::vector<std::size_t> best_order_;
  std::vector<Time> best_start_;
};

}  // namespace

bool check_visit_set(const Problem& p, std::span<const VisitId> ids, EarliestResult& r) {
  std::vector<char> seen(p.visits.size(), 0);
  std::unordered_map<int, std::size_t> group;
  for (const VisitId id : ids) {
    const std::size_t v = idx(id);
    if (seen[v]) {
      r.status = Status::error;
      r.message = "visit '" + p.visits[v].name + "' is listed twice";
      return false;
    }
    seen[v] = 1;
    const int g = p.visits[v].mutex;
    if (g < 0) continue;
    auto [it, fresh] = group.emplace(g, v);
    if (!fresh) {
      r.status = Status::infeasible;
      r.message = "visits '" + p.visits[it->second].name + "' and '" + p.visits[v].name + "' share mutex group " +
                  std::to_string(g);
      return false;
    }
  }
  return true;
}

EarliestResult schedule_earliest(const Problem& p, std::span<const TimedVisit> visits,
                                 const EarliestOptions& options) {
  if (auto bad = detail::bad_index(p, visits)) return *bad;
  if (p.robots.size() > 1) return schedule_earliest_team(p, visits, options);
  return Search(p, visits, options).run();
}

}  // namespace exsched
