// Exact "as early as possible" scheduling of a set of visits by a team: the
// order search of earliest.cpp with a robot choice per visit.
#include <algorithm>
#include <tuple>
#include <vector>

#include "exsched/solvers/pipeline/earliest.hpp"
#include "search_budget.hpp"

namespace exsched {

namespace {

using detail::kEps;

class TeamSearch {
 public:
  TeamSearch(const Problem& p, std::span<const TimedVisit> visits, const EarliestOptions& o)
      : p_(p), m_(p.travel->matrix), opt_(o), n_(visits.size()), robots_(p.robots.size()), budget_{o} {
    for (const TimedVisit& tv : visits) {
      const Visit& v = p.visit(tv.visit);
      ids_.push_back(tv.visit);
      from_.push_back(v.from);
      to_.push_back(v.to);
      dur_.push_back(v.duration);
      open_.push_back(tv.open);
      close_.push_back(tv.close);
    }
    tail_.assign(robots_ * n_, 0.0);
    for (std::size_t r = 0; r < robots_; ++r)
      for (std::size_t j = 0; j < n_; ++j) tail_[r * n_ + j] = m_(to_[j], p.robots[r].end);
    // Cheapest way into j from another visit of the set (as in earliest.cpp).
    delta_in_.assign(n_, kInfTime);
    for (std::size_t j = 0; j < n_; ++j)
      for (std::size_t k = 0; k < n_; ++k)
        if (k != j) delta_in_[j] = std::min(delta_in_[j], dur_[k] + m_(to_[k], from_[j]));
    // Robots with the same start, end and interval form a class; class_[r] is
    // its first member.
    class_.resize(robots_);
    for (std::size_t r = 0; r < robots_; ++r) {
      class_[r] = r;
      const Robot& a = p.robots[r];
      for (std::size_t q = 0; q < r; ++q) {
        const Robot& b = p.robots[q];
        if (a.start == b.start && a.end == b.end && a.t_begin == b.t_begin && a.t_end == b.t_end) {
          class_[r] = class_[q];
          break;
        }
      }
    }
    for (const Robot& rb : p.robots) {
      cur_.push_back(rb.start);
      t_.push_back(rb.t_begin);
    }
    used_.assign(robots_, 0);
    visited_.assign(n_, 0);
    children_.resize(n_);
  }

  EarliestResult run() {
    EarliestResult r;
    if (!check_visit_set(p_, ids_, r)) return r;
    dfs(0, 0.0, -kInfTime);
    r.orders = orders_;
    if (have_best_) {
      r.start_sum = best_sum_;
      // Grouped by robot, each robot's visits in the order the search appended them.
      for (std::size_t rb = 0; rb < robots_; ++rb)
        for (const Step& s : best_)
          if (s.robot == rb) {
            r.route.push_back({ids_[s.visit], s.start});
            r.robot.push_back(rb);
          }
    }
    budget_.finish(r, have_best_,
                   "no assignment and order of the " + std::to_string(n_) + " visits to the " +
                       std::to_string(robots_) + " robots fits their windows and the intervals");
    return r;
  }

 private:
  struct Step {
    std::size_t robot, visit;
    Time start;
  };

  bool fits(std::size_t r, std::size_t j, Time s) const {
    return s <= close_[j] + kEps && s + dur_[j] + tail_[r * n_ + j] <= p_.robots[r].t_end + kEps;
  }

  // A robot unused so far is offered only when it is the first unused one of its class.
  bool offered(std::size_t r) const {
    if (used_[r]) return true;
    for (std::size_t q = 0; q < r; ++q)
      if (class_[q] == class_[r] && !used_[q]) return false;
    return true;
  }

  // `last`: the latest start appended so far. Visits are appended in
  // non-decreasing start order: every schedule is reached (sorted by start,
  // each robot's visits keep their order and earliest starts), and the
  // interleavings of the robots' orders are not enumerated again.
  void dfs(std::size_t depth, double sum, Time last) {
    if (budget_.stopped != Status::optimal || done_ || budget_.stop_now()) return;
    if (depth == n_) {
      for (std::size_t r = 0; r < robots_; ++r)
        if (t_[r] + m_(cur_[r], p_.robots[r].end) > p_.robots[r].t_end + kEps) return;
      ++orders_;
      if (!have_best_ || sum < best_sum_ - kEps) {
        have_best_ = true;
        best_sum_ = sum;
        best_ = path_;
      }
      if (opt_.first_feasible) done_ = true;
      return;
    }
    // Lower bound: each remaining visit at its earliest possible start on any
    // robot, and not before `last`; a visit no robot can still do ends the branch.
    double lb = sum;
    for (std::size_t j = 0; j < n_; ++j) {
      if (visited_[j]) continue;
      Time best = kInfTime;
      for (std::size_t r = 0; r < robots_; ++r) {
        const Time e = std::max({open_[j], last, t_[r] + std::min(m_(cur_[r], from_[j]), delta_in_[j])});
        if (fits(r, j, e)) best = std::min(best, e);
      }
      if (best == kInfTime) return;
      lb += best;
    }
    if (have_best_ && lb >= best_sum_ - kEps) return;

    auto& kids = children_[depth];
    kids.clear();
    for (std::size_t r = 0; r < robots_; ++r) {
      if (!offered(r)) continue;
      for (std::size_t j = 0; j < n_; ++j) {
        if (visited_[j]) continue;
        const Time s = std::max(open_[j], t_[r] + m_(cur_[r], from_[j]));
        if (s >= last - kEps && fits(r, j, s)) kids.emplace_back(s, r, j);
      }
    }
    // Earliest first: a good incumbent early makes the bound bite.
    std::sort(kids.begin(), kids.end());
    for (std::size_t c = 0; c < kids.size(); ++c) {
      const auto [s, r, j] = children_[depth][c];
      const SiteId cur = cur_[r];
      const Time t = t_[r];
      const char used = used_[r];
      visited_[j] = 1;
      used_[r] = 1;
      cur_[r] = to_[j];
      t_[r] = s + dur_[j];
      path_.push_back({r, j, s});
      dfs(depth + 1, sum + s, std::max(last, s));
      path_.pop_back();
      cur_[r] = cur;
      t_[r] = t;
      used_[r] = used;
      visited_[j] = 0;
      if (budget_.stopped != Status::optimal || done_) return;
    }
  }

  const Problem& p_;
  const TravelMatrix& m_;
  const EarliestOptions& opt_;
  std::size_t n_;
  std::size_t robots_;
  std::vector<VisitId> ids_;
  std::vector<SiteId> from_, to_;
  std::vector<Time> dur_, open_, close_, delta_in_;
  std::vector<Time> tail_;  // tail_[r * n + j]: travel from j's end site to robot r's end
  std::vector<std::size_t> class_;
  std::vector<SiteId> cur_;
  std::vector<Time> t_;
  std::vector<char> used_, visited_;
  std::vector<std::vector<std::tuple<Time, std::size_t, std::size_t>>> children_;
  std::vector<Step> path_, best_;

  detail::SearchBudget budget_;
  std::int64_t orders_ = 0;
  bool done_ = false;
  bool have_best_ = false;
  double best_sum_ = kInfTime;
};

}  // namespace

EarliestResult schedule_earliest_team(const Problem& p, std::span<const TimedVisit> visits,
                                      const EarliestOptions& options) {
  if (auto bad = detail::bad_index(p, visits)) return *bad;
  return TeamSearch(p, visits, options).run();
}

}  // namespace exsched
