#pragma once
// The nodes of the branch-and-bound tree (their bound changes from the root,
// the parent's basis and bound, how they were made) and the queue of the
// open ones.
#include <cstddef>
#include <memory>
#include <set>
#include <tuple>
#include <vector>

#include "exsched/mip/lp_solver.hpp"

namespace exsched::mip::detail {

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

}  // namespace exsched::mip::detail
