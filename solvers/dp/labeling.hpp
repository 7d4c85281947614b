#pragma once
// The parts of the `dp` backend (docs/dp.md): the instance the labeling works
// on (instance.cpp), the backward completion bound (completion_bound.cpp) and
// one forward labeling pass of the DSSR loop (labeling.cpp; td_labeling.cpp
// with pwl.cpp for time-dependent rewards).
//
// Nothing here assumes the triangle inequality: effective windows, the
// completion bound and the dominance rule hold for any travel matrix and for
// shortcut traversals (a duration below the travel between the two ends).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <functional>
#include <memory>
#include <queue>
#include <vector>

#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"
#include "exsched/solvers/solver.hpp"

namespace exsched::dp {

inline constexpr double kEps = 1e-9;
inline constexpr double kNone = -std::numeric_limits<double>::infinity();

/// The visits some route can hold, with what the labeling needs of them.
/// A "resource" is what elementarity is about: a visit outside any mutex
/// group, or a whole mutex group (at most one of its visits, each once).
struct Instance {
  const Problem* p = nullptr;
  int n = 0;                          // kept visits
  std::vector<int> visit;             // kept visit -> index in p->visits
  std::vector<double> open, e, l;     // window open; effective earliest / latest start
  std::vector<double> reward, duration;  // reward: the largest over the effective window
  bool time_dependent = false;        // some kept visit's reward depends on its start
  std::vector<int> resource;          // kept visit -> resource
  int resources = 0;
  std::vector<double> res_cap;        // per resource: its largest positive reward (0 if none)
  double cap_total = 0.0;             // sum of res_cap: no elementary route collects more
  std::vector<double> sep;            // n x n: duration_i + travel(to_i, from_j)
  std::vector<double> first_arrival;  // t_begin + travel(start, from_j)
  std::vector<double> to_end;         // duration_i + travel(to_i, end)
  double t_begin = 0.0, t_end = 0.0;
  bool direct = false;                // the empty route (start -> end) fits the interval
  std::vector<std::vector<int>> succ, pred;  // pairs i -> j that some start of i allows
  std::vector<char> zero_cycle;       // kept visit on a cycle of zero-time steps

  double s(int i, int j) const { return sep[static_cast<std::size_t>(i * n + j)]; }
};

/// Effective windows (label setting over every path of visits, forward and
/// backward), the visits that fit, resources and the zero-time cycles.
/// Precondition: one robot, a finite interval. O(n^2): with a clock, it
/// throws PrepareInterrupted once the clock has run out.
struct PrepareInterrupted {};
Instance prepare(const Problem& p, const Deadline* clock = nullptr);

/// Upper bound on r_w plus everything collectable after w when w starts at
/// s: the backward labeling of the relaxation without any elementarity (a
/// front of (latest start, reward to go) per visit), rewards clamped at
/// cap_total. kNone: no route through w started at s reaches the end.
class CompletionBound {
 public:
  /// complete() false: the pass was cut short (time or label budget); then
  /// at() knows only the effective windows.
  double at(int w, double s) const;
  bool complete() const { return complete_; }
  /// The front of w, (L descending, R ascending); nullptr when not complete().
  const std::vector<std::pair<double, double>>* front(int w) const {
    return complete_ ? &front_[static_cast<std::size_t>(w)] : nullptr;
  }
  long long labels() const { return labels_; }

 private:
  friend CompletionBound backward_bound(const Instance& in, const Deadline& clock, long long label_limit,
                                        long long label_budget);
  friend CompletionBound window_bound(const Instance& in);
  const Instance* in_ = nullptr;
  bool complete_ = false;
  long long labels_ = 0;
  std::vector<std::vector<std::pair<double, double>>> front_;  // per visit: (L descending, R ascending)
};

/// `label_limit` caps the labels held at once, `label_budget` (-1: none) the
/// labels created; either reached, or the clock, gives the window bound.
CompletionBound backward_bound(const Instance& in, const Deadline& clock, long long label_limit,
                               long long label_budget = -1);
/// The bound without the backward pass (option completion-bound=false).
CompletionBound window_bound(const Instance& in);

/// The best schedule so far and its reward.
struct Incumbent {
  bool has = false;
  double value = kNone;
  Schedule schedule;
};

/// Potentials at or below this cannot improve the incumbent (kNone without one).
double prune_threshold(const Incumbent& inc, double relative_gap);

/// What a label remembers (ng-route memory, docs/dp.md): per kept visit, the
/// resources a label at that visit keeps in its bitset. Extending a label
/// with set S to visit w gives (S & mask(w)) | {resource(w)}, and w is
/// refused when resource(w) is in S. A resource in every mask is "critical"
/// in the DSSR sense: elementary on the whole route.
struct Memory {
  std::size_t words = 0;
  int n = 0;
  std::vector<std::uint64_t> mask;  // n x words

  const std::uint64_t* at(int v) const { return mask.data() + static_cast<std::size_t>(v) * words; }
  bool has(int v, int r) const {
    return (at(v)[static_cast<std::size_t>(r) / 64] >> (r % 64)) & 1u;
  }
  /// True when r was not remembered at v before.
  bool add(int v, int r) {
    if (has(v, r)) return false;
    mask[static_cast<std::size_t>(v) * words + static_cast<std::size_t>(r) / 64] |= std::uint64_t{1} << (r % 64);
    return true;
  }
  /// Adds r at every visit (r becomes critical); the number of visits it was new at.
  int add_everywhere(int r) {
    int k = 0;
    for (int v = 0; v < n; ++v) k += add(v, r) ? 1 : 0;
    return k;
  }
};

/// a is a subset of b (bitsets of `words` words).
inline bool subset_of(const std::uint64_t* a, const std::uint64_t* b, std::size_t words) {
  for (std::size_t q = 0; q < words; ++q)
    if (a[q] & ~b[q]) return false;
  return true;
}

/// The set a label at w remembers when it extends a label remembering pb:
/// (pb & mask(w)) | {resource(w)}, into `out`; returns the sum of its caps.
inline double remembered_set(const Instance& in, const Memory& mem, const std::uint64_t* pb, int w,
                             std::vector<std::uint64_t>& out) {
  const std::size_t words = mem.words;
  const int res = in.resource[static_cast<std::size_t>(w)];
  out.resize(words);
  const std::uint64_t* m = mem.at(w);
  for (std::size_t q = 0; q < words; ++q) out[q] = pb[q] & m[q];
  out[static_cast<std::size_t>(res) / 64] |= std::uint64_t{1} << (res % 64);
  double cap = 0.0;
  for (std::size_t q = 0; q < words; ++q)
    for (std::uint64_t x = out[q]; x; x &= x - 1)
      cap += in.res_cap[q * 64 + static_cast<std::size_t>(__builtin_ctzll(x))];
  return cap;
}

/// Whether the route of a label repeats no resource: walks the parents
/// (visit_of(k), parent_of(k); -1 ends) with a stamp per resource.
class ElementaryCheck {
 public:
  template <class VisitOf, class ParentOf>
  bool operator()(const Instance& in, int id, VisitOf visit_of, ParentOf parent_of) {
    if (stamp_.empty()) stamp_.assign(static_cast<std::size_t>(in.resources), 0);
    ++round_;
    for (int k = id; k >= 0; k = parent_of(k)) {
      int& s = stamp_[static_cast<std::size_t>(in.resource[static_cast<std::size_t>(visit_of(k))])];
      if (s == round_) return false;
      s = round_;
    }
    return true;
  }

 private:
  std::vector<int> stamp_;
  int round_ = 0;
};

/// The first memory: each visit remembers the resources of its `ng_size`
/// nearest visits (by the steps between them, either way; 0: none), and the
/// resources on cycles of zero-time steps are critical.
Memory initial_memory(const Instance& in, int ng_size);

/// Records of `width` values each (labels, their bit sets), in chunks of
/// 4,096 records: appending never moves what is stored. A vector's growth
/// copies everything at once into fresh pages, between two looks at the
/// clock (at a million labels of 2,000 visits, most of a second here).
template <class T>
class Chunked {
 public:
  explicit Chunked(std::size_t width = 1) : width_(width) {}
  void push(const T* record) {
    if (size_ % kPerChunk == 0) chunks_.emplace_back(new T[kPerChunk * width_]);
    std::copy(record, record + width_, chunks_.back().get() + (size_ % kPerChunk) * width_);
    ++size_;
  }
  void push_back(const T& x) { push(&x); }  // width 1
  const T* at(std::size_t i) const { return chunks_[i / kPerChunk].get() + (i % kPerChunk) * width_; }
  const T& operator[](std::size_t i) const { return *at(i); }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::size_t kPerChunk = 4096;
  std::size_t width_;
  std::size_t size_ = 0;
  std::vector<std::unique_ptr<T[]>> chunks_;
};

/// A max-heap with storage reserved up front (address space only) for
/// min(limit, 64 n^2, 4M) entries, n visits: its pages are touched as it
/// grows, between looks at the clock, instead of all at once when a full
/// vector grows (small instances reserve little).
template <class T>
std::priority_queue<T> reserved_heap(long long limit, int n) {
  std::vector<T> v;
  const long long cap = std::min<long long>(64LL * n * n, 4000000);
  v.reserve(static_cast<std::size_t>(std::clamp<long long>(limit, 0, cap)));
  return std::priority_queue<T>(std::less<T>(), std::move(v));
}

enum class PassEnd { done, time_limit, label_limit, node_limit };

struct PassLimits {
  const Deadline* clock = nullptr;
  long long label_limit = 0;  // labels stored at once in the pass
  long long node_limit = -1;  // labels extended, over all passes (-1: none)
  long long* nodes = nullptr; // labels extended so far (updated)
};

struct PassResult {
  PassEnd end = PassEnd::done;
  double best_relaxed = kNone;   // the best route of the relaxation that was not pruned
  std::vector<int> best_route;   // its kept visits, in order
  long long created = 0, dominated = 0, pruned = 0, peak = 0;
};

/// One exact labeling pass of the relaxation that `mem` defines. Elementary complete routes better than the
/// incumbent replace it on the way. `relative_gap` widens the pruning.
PassResult label_pass(const Instance& in, const CompletionBound& cb, const Memory& mem, Incumbent& inc,
                      double relative_gap, const PassLimits& lim);

/// The same pass for time-dependent rewards (td_labeling.cpp): labels carry
/// their value as a non-decreasing piecewise-linear function of the last
/// start; the budget counts labels plus the points of their functions.
PassResult td_label_pass(const Instance& in, const CompletionBound& cb, const Memory& mem, Incumbent& inc,
                         double relative_gap, const PassLimits& lim);

/// Resources used more than once on a route of kept visits, most used first
/// (then by index).
std::vector<int> repeated_resources(const Instance& in, const std::vector<int>& route);

}  // namespace exsched::dp
