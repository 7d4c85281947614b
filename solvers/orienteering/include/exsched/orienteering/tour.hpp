#pragma once
// One robot's tour with the Wait / MaxShift bookkeeping of Vansteenwegen et
// al. (2009, Section 4.1), generalised to traversal visits (from != to).
//
// Times are "as early as possible": visit k arrives at arrive(k) (the previous
// visit's end plus the travel from its far end to this visit's near end) and
// starts at start(k) = max(arrive(k), open). Position size() is a sentinel for
// the robot's end site: arrive(size()) is when the robot gets there.
//
//   Wait(k)     = start(k) - arrive(k)
//   MaxShift(k) = min(close(k) - start(k), Wait(k+1) + MaxShift(k+1))
//   MaxShift(size()) = t_end - arrive(size())
//
// MaxShift(k) is how much later visit k may start without making any later
// visit, or the return, late. A change of positions [a, b) is then checked by
// re-timing only the new visits: the rest of the tour stays feasible iff the
// resulting delay of visit b is at most MaxShift(b). Inserting one visit is
// therefore O(1), as in the paper.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "exsched/orienteering/gap_data.hpp"
#include "exsched/orienteering/segment.hpp"

namespace exsched::orienteering {

/// The effect of replacing positions [a, b) of a tour by other visits.
struct SpliceEval {
  bool feasible = false;
  double reward_delta = 0.0;  // exact, including later visits that move (time-dependent rewards)
  Time travel_delta = 0.0;
  Time shift = 0.0;           // change of the arrival time at position b (ILS "Shift")
  Time first_start = 0.0;     // start of the first new visit (when there is one)
};

class Tour {
 public:
  Tour(const GapData& data, std::size_t robot);

  const GapData& data() const { return *d_; }
  std::size_t robot() const { return robot_; }
  std::size_t size() const { return seq_.size(); }
  bool empty() const { return seq_.empty(); }
  const std::vector<Node>& visits() const { return seq_; }
  Node operator[](std::size_t k) const { return seq_[k]; }
  Time arrive(std::size_t k) const { return arrive_[k]; }
  Time start(std::size_t k) const { return start_[k]; }
  Time wait(std::size_t k) const { return start_[k] - arrive_[k]; }
  Time max_shift(std::size_t k) const { return max_shift_[k]; }
  /// When the robot gets to its end site.
  Time end_arrival() const { return arrive_.back(); }
  /// Sum of reward(start) over the visits, at the as-early-as-possible starts.
  double reward() const { return reward_; }
  Time travel() const { return travel_; }
  /// Every window and the end of the interval are met (within kEps).
  bool feasible() const { return feasible_; }
  /// Changes with every splice or assign (copies keep it): a cheap "has this
  /// tour changed since" for the local search's bookkeeping.
  std::uint64_t version() const { return version_; }

  /// Replacing positions [a, b) by `middle` (a <= b <= size()). Costs
  /// O(|middle| + b - a), plus the later visits that move when rewards depend
  /// on the start time.
  SpliceEval evaluate(std::size_t a, std::size_t b, std::span<const Node> middle) const;
  /// Inserting `v` before position `pos`: O(1) for constant rewards.
  SpliceEval evaluate_insert(std::size_t pos, Node v) const {
    return evaluate(pos, pos, std::span<const Node>(&v, 1));
  }
  /// The paper's O(1) insertion test alone (no reward): whether `v` fits
  /// before position `pos`, its start and the Shift it causes.
  bool insertion_fits(std::size_t pos, Node v, Time& start, Time& shift) const {
    const GapData& d = *d_;
    start = std::max(dep_time_[pos] + d.travel(dep_site_[pos], d.from(v)), d.open(v));
    if (start > d.close(v) + kEps) return false;
    const Time arrive_next = start + d.duration(v) + d.travel(d.to(v), next_site_[pos]);
    shift = arrive_next - arrive_[pos];
    return std::max(arrive_next, next_open_[pos]) - start_[pos] <= max_shift_[pos] + kEps;
  }
  /// When the robot is free to leave for position `pos` (non-decreasing in pos).
  Time depart_before(std::size_t k) const { return dep_time_[k]; }

  /// Whether replacing positions [a, b) by the run `middle` keeps the tour
  /// feasible: O(1). Sets `shift` (as in SpliceEval) when given.
  bool fits(std::size_t a, std::size_t b, const Segment& middle, Time* shift = nullptr) const;
  /// Far end of visit k-1 (the start site for k = 0) and near end of visit k
  /// (the end site for k = size()): the sites around a gap before position k.
  std::size_t site_before(std::size_t k) const { return dep_site_[k]; }
  std::size_t site_at(std::size_t k) const { return next_site_[k]; }

  /// Apply the change and re-time the whole tour (O(size())).
  void splice(std::size_t a, std::size_t b, std::span<const Node> middle);
  void insert(std::size_t pos, Node v) { splice(pos, pos, std::span<const Node>(&v, 1)); }
  void erase(std::size_t a, std::size_t b) { splice(a, b, {}); }
  void assign(std::vector<Node> seq);

 private:
  void retime();

  const GapData* d_;
  std::size_t robot_;
  std::vector<Node> seq_;
  // size() + 1 entries; the last is the end site (its start is its arrival,
  // its MaxShift the slack before t_end).
  std::vector<Time> arrive_, start_, max_shift_;
  std::vector<Time> dep_time_;            // when the robot leaves for position k
  std::vector<std::size_t> dep_site_;     // from where (far end of visit k-1, or the start)
  std::vector<std::size_t> next_site_;    // near end of visit k, or the end site
  std::vector<Time> next_open_;           // window opening of visit k; -inf at the end
  double reward_ = 0.0;
  Time travel_ = 0.0;
  bool feasible_ = true;
  std::uint64_t version_ = 0;
};

// Inline: the insertion step of `ils` calls it for every chain at every position.
inline bool Tour::fits(std::size_t a, std::size_t b, const Segment& middle, Time* shift) const {
  const GapData& d = *d_;
  Time arrive_b;
  if (middle.empty) {
    arrive_b = depart_before(a) + d.travel(site_before(a), site_at(b));
  } else {
    const Time arrive = depart_before(a) + d.travel(site_before(a), middle.first_site);
    if (!middle.ok || arrive > middle.L + kEps) return false;
    arrive_b = std::max(arrive, middle.A) + middle.B + d.travel(middle.last_site, site_at(b));
  }
  if (shift) *shift = arrive_b - arrive_[b];
  if (b == seq_.size()) return arrive_b <= d.robot(robot_).t_end + kEps;
  return std::max(arrive_b, d.open(seq_[b])) - start_[b] <= max_shift_[b] + kEps;
}

}  // namespace exsched::orienteering
