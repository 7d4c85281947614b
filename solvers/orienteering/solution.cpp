#include "exsched/orienteering/solution.hpp"

#include <algorithm>
#include <cassert>

namespace exsched::orienteering {

Solution::Solution(const GapData& data)
    : d_(&data), where_(data.size(), -1), group_count_(data.groups(), 0) {
  for (std::size_t r = 0; r < data.robots(); ++r) tours_.emplace_back(data, r);
  settled_.assign(tours_.size(), 0);
  pair_settled_.assign(tours_.size() * tours_.size(), {0, 0});
}

bool Solution::can_add(Node v, Node leaving) const {
  if (!d_->usable(v) || scheduled(v)) return false;
  const int g = d_->group(v);
  if (g < 0) return true;
  const int used = group_count_[static_cast<std::size_t>(g)];
  if (used == 0) return true;
  return used == 1 && leaving >= 0 && scheduled(leaving) && d_->group(leaving) == g;
}

void Solution::mark(Node v, int r) {
  const auto i = static_cast<std::size_t>(v);
  const int g = d_->group(v);
  if (g >= 0) group_count_[static_cast<std::size_t>(g)] += (r >= 0 ? 1 : -1);
  where_[i] = r;
}

void Solution::splice(std::size_t r, std::size_t a, std::size_t b, std::span<const Node> middle) {
  Tour& t = tours_[r];
  for (std::size_t k = a; k < b; ++k) mark(t[k], -1);
  for (Node v : middle) mark(v, static_cast<int>(r));
  t.splice(a, b, middle);
  assert(t.feasible());  // every move checks feasibility before it is applied
}

void Solution::assign(std::size_t r, std::vector<Node> seq) {
  Tour& t = tours_[r];
  for (Node v : t.visits()) mark(v, -1);
  for (Node v : seq) mark(v, static_cast<int>(r));
  t.assign(std::move(seq));
}

void Solution::trade(std::size_t r1, std::size_t a1, std::size_t b1, std::size_t r2, std::size_t a2,
                     std::size_t b2) {
  assert(r1 != r2);
  Tour& t1 = tours_[r1];
  Tour& t2 = tours_[r2];
  const std::vector<Node> to1(t2.visits().begin() + static_cast<std::ptrdiff_t>(a2),
                              t2.visits().begin() + static_cast<std::ptrdiff_t>(b2));
  const std::vector<Node> to2(t1.visits().begin() + static_cast<std::ptrdiff_t>(a1),
                              t1.visits().begin() + static_cast<std::ptrdiff_t>(b1));
  for (Node v : to1) where_[static_cast<std::size_t>(v)] = static_cast<int>(r1);
  for (Node v : to2) where_[static_cast<std::size_t>(v)] = static_cast<int>(r2);
  t1.splice(a1, b1, to1);
  t2.splice(a2, b2, to2);
  assert(t1.feasible() && t2.feasible());  // the moves check both tours before they trade
}

double Solution::reward() const {
  double s = 0.0;
  for (const Tour& t : tours_) s += t.reward();
  return s;
}

Time Solution::travel() const {
  Time s = 0.0;
  for (const Tour& t : tours_) s += t.travel();
  return s;
}

std::size_t Solution::visit_count() const {
  std::size_t s = 0;
  for (const Tour& t : tours_) s += t.size();
  return s;
}

bool Solution::feasible() const {
  return std::all_of(tours_.begin(), tours_.end(), [](const Tour& t) { return t.feasible(); });
}

std::size_t Solution::smallest_tour() const {
  std::size_t m = tours_.empty() ? 0 : tours_.front().size();
  for (const Tour& t : tours_) m = std::min(m, t.size());
  return m;
}

}  // namespace exsched::orienteering
