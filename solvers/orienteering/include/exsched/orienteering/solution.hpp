#pragma once
// A gap solution: one Tour per robot, which visit is where, and which mutex
// groups are in use (at most one visit of a group may be scheduled).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <span>
#include <vector>

#include "exsched/orienteering/gap_data.hpp"
#include "exsched/orienteering/tour.hpp"

namespace exsched::orienteering {

class Solution {
 public:
  explicit Solution(const GapData& data);

  const GapData& data() const { return *d_; }
  std::size_t tours() const { return tours_.size(); }
  const Tour& tour(std::size_t r) const { return tours_[r]; }
  /// The tour holding `v`, or -1.
  int tour_of(Node v) const { return where_[static_cast<std::size_t>(v)]; }
  bool scheduled(Node v) const { return tour_of(v) >= 0; }
  /// `v` is usable, not scheduled, and its mutex group is free — or held only
  /// by `leaving`, a scheduled visit the caller is about to remove.
  bool can_add(Node v, Node leaving = -1) const;

  void splice(std::size_t r, std::size_t a, std::size_t b, std::span<const Node> middle);
  void insert(std::size_t r, std::size_t pos, Node v) { splice(r, pos, pos, std::span<const Node>(&v, 1)); }
  void erase(std::size_t r, std::size_t a, std::size_t b) { splice(r, a, b, {}); }
  void assign(std::size_t r, std::vector<Node> seq);
  /// Positions [a1, b1) of tour r1 and [a2, b2) of tour r2 (r1 != r2) change
  /// places; the scheduled visits and mutex groups stay the same.
  void trade(std::size_t r1, std::size_t a1, std::size_t b1, std::size_t r2, std::size_t a2, std::size_t b2);

  /// Sum over tours of reward at the as-early-as-possible starts.
  double reward() const;
  Time travel() const;
  std::size_t visit_count() const;
  bool feasible() const;
  std::size_t smallest_tour() const;

  /// The local search's bookkeeping: whether tour r (the pair r1, r2) is
  /// unchanged since settle() recorded it at a local optimum of the
  /// time-saving moves (which depend on those tours only), so that they need
  /// not be tried on it again.
  bool settled(std::size_t r) const { return settled_[r] == tours_[r].version(); }
  void settle(std::size_t r) { settled_[r] = tours_[r].version(); }
  bool settled(std::size_t r1, std::size_t r2) const {
    const auto& v = pair_settled_[r1 * tours_.size() + r2];
    return v.first == tours_[r1].version() && v.second == tours_[r2].version();
  }
  void settle(std::size_t r1, std::size_t r2) {
    pair_settled_[r1 * tours_.size() + r2] = {tours_[r1].version(), tours_[r2].version()};
  }

 private:
  void mark(Node v, int r);

  const GapData* d_;
  std::vector<Tour> tours_;
  std::vector<int> where_;        // visit -> tour or -1
  std::vector<int> group_count_;  // dense group -> scheduled members
  std::vector<std::uint64_t> settled_;                               // per tour; 0: never
  std::vector<std::pair<std::uint64_t, std::uint64_t>> pair_settled_;  // per (r1, r2)
};

}  // namespace exsched::orienteering
