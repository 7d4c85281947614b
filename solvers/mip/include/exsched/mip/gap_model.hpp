#pragma once
// The gap orienteering MIP (docs/mip.md, "Gap orienteering"): the task graph
// of one interval of exploration — start site, optional visits with duration,
// start window and reward (constant or piecewise linear in the start time),
// end site, mutex groups, the robot's interval — as arc, visit and time variables. An OPTW file is this model too
// (its vertex 0 is the start and the end, Tmax the end of the interval).
//
//   max  sum_i r_i y_i
//   s.t. sum_j x_sj = 1,  sum_i x_ie = 1                 (leave the start, reach the end)
//        sum_j x_ji = y_i = sum_j x_ij                    (flow through visit i)
//        t_j >= t_i + s_ij - M_ij (1 - x_ij)              (time along arc i->j)
//        sum_{i in G} y_i <= 1                            (mutex group G)
//        sum_{ij} s_ij x_ij <= t_end - t_begin            (the time budget)
//        t_j >= e_j + sum_i (e_i + s_ij - e_j)^+ x_ij      (arrival bounds, when
//        t_i <= l_i - sum_j (l_i + s_ij - l_j)^+ x_ij       some window binds)
//        e_i <= t_i <= l_i,  x, y binary
//
// with s_ij = dur_i + travel(to_i, from_j), e_i / l_i the earliest / latest
// start of i reachable from the start and still reaching the end, and
// M_ij = l_i + s_ij - e_j (the smallest valid big-M). Arcs that no schedule
// can use (e_i + s_ij > l_j, or i, j in one mutex group) are eliminated
// before the root; visits that cannot be done at all, or whose reward is
// <= 0 all over their window (they never raise the objective), are left out.
//
// A reward that varies with the start time (piecewise linear) is modelled
// exactly with one binary z_ik per linear piece k of it on [e_i, l_i]:
//   sum_k z_ik = y_i,   t_k z_ik <= u_ik <= t_{k+1} z_ik,
//   t_i = sum_k u_ik when y_i = 1,   reward_i = sum_k (alpha_k z_ik + beta_k u_ik),
// and such a visit starts at its t_i (it may wait for a better reward).
//
// A team of m identical robots (same start, end and interval, as with_robots
// makes them) is one flow of m units: sum_j x_sj = m = sum_i x_ie, the direct
// arc s -> e an integer in [0, m] (robots that stay home), each visit at most
// once, the budget row m (t_end - t_begin). Every time row holds as it is (a
// visit has one in-arc and one out-arc, whichever robot makes it). Robots that
// differ are not modelled (unsupported_reason says so).
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "exsched/mip/branch_and_bound.hpp"
#include "exsched/mip/mip_model.hpp"
#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"

namespace exsched::mip {

/// How the start times are modelled (both are exact; docs/mip.md compares them).
enum class GapFormulation {
  big_m,      // t_i per visit, t_j >= t_i + s_ij - M_ij (1 - x_ij) per arc (above)
  time_flow,  // w_ij = start of i when arc i->j is used: e_i x_ij <= w_ij <= l_i x_ij,
              // sum_i (w_ij + s_ij x_ij) <= sum_k w_jk per visit j (start arcs: (t_begin + s_sj) x_sj).
              // A stronger LP relaxation, twice the columns of the arcs. Held as
              // v_ij = w_ij - e_i x_ij >= 0, so that one row per arc remains.
  budget,     // no start-time variables: arcs, visits and the budget row only. Exact
              // when no window binds, every reward is constant and the separations
              // obey the triangle inequality (otherwise the model falls back to big_m),
              // and only together with the subtour separator (it enforces
              // connectivity lazily): for our branch-and-bound, not for CBC or GLPK.
  budget_or_time_flow,  // budget where it is exact, else time_flow (the `mip` backend's auto)
};

/// Asked now and then while a model is built: true stops the build (a time
/// limit that has run out), which then throws BuildInterrupted.
using BuildStop = std::function<bool()>;
struct BuildInterrupted : std::runtime_error {
  BuildInterrupted() : std::runtime_error("the model's building was stopped") {}
};

class GapModel {
 public:
  /// Why a Problem is not a gap model (empty when it is one).
  static std::string unsupported_reason(const Problem& p);
  /// Builds the model. Precondition: unsupported_reason(p) is empty.
  /// `names`: name the columns and rows (y_3, x_s_4, time_2_5, ...) for MPS
  /// files and messages; without, the LP's default names c<j>, r<i> (a
  /// solve does not need them, and building them costs about 2% of an
  /// office gap).
  /// `window_split` (0: off): a visit with a constant reward whose window,
  /// clipped to the robot's interval, is wider than window_split times the
  /// interval becomes ceil(width / (window_split * interval)) copies (at
  /// most 20) with equal consecutive sub-windows, at most one of which is
  /// visited (the copies share the visit's mutex group, or get one of their
  /// own). Exact; with time-flow at least as tight a relaxation (the sum of
  /// the copies' columns is a point of the unsplit LP). The copies' windows
  /// bind, so budget falls back to big_m. problem() is then the split
  /// problem; encode() and decode() translate.
  /// `stop`: asked after every few ten thousand steps of the build (the
  /// separations are O(n^2), the triangle check O(n^3)); when it says true
  /// the constructor throws BuildInterrupted.
  explicit GapModel(const Problem& p, GapFormulation f = GapFormulation::big_m, bool names = true,
                    double window_split = 0.0, BuildStop stop = {});
  /// The formulation built: the one asked for, or big_m when budget was
  /// asked for where it is not exact.
  GapFormulation formulation() const { return formulation_; }

  const MipModel& mip() const { return mip_; }
  /// True when even the empty route (start -> end) does not fit the interval.
  bool infeasible() const { return infeasible_; }
  int num_visits_kept() const { return static_cast<int>(nodes_.size()); }
  /// The robots of the team (identical; the flow's units).
  int num_robots() const { return robots_; }
  int num_arcs() const { return static_cast<int>(arcs_.size()); }
  /// Arcs removed by the time-window and mutex elimination.
  int arcs_eliminated() const { return arcs_eliminated_; }

  /// The column vector of a valid schedule (visits left out of the model are
  /// dropped from it first); nullopt when it does not fit the model.
  std::optional<std::vector<double>> encode(const Schedule& s) const;
  /// The same for a schedule over problem()'s visits (the copies, when the
  /// windows are split).
  std::optional<std::vector<double>> encode_model(const Schedule& s) const;
  /// Visits that were split into copies (window_split; also those the
  /// model then leaves out as unreachable or without reward).
  int visits_split() const { return visits_split_; }
  /// The routes of a MIP solution (one per robot: the paths of the flow from
  /// the start, in the order of their first visit's arc, then the robots that
  /// stay home), each visit at its earliest start along its route. nullopt
  /// when the arcs do not form num_robots() paths covering every chosen visit
  /// (which only a solution violating the model can do).
  std::optional<Schedule> decode(const std::vector<double>& x) const;
  /// Sum of rewards of the route in x (the objective in the problem's sense).
  double reward_of(const std::vector<double>& x) const;

  /// Generalised subtour elimination (connectivity) cuts
  /// x(delta-(S)) >= y_k for k in S, separated by max-flow from the start.
  std::unique_ptr<CutSeparator> make_subtour_separator() const;
  /// Clique cuts sum_{i in C} y_i <= 1 on the conflict graph: mutex groups
  /// joined with pairs of visits that no route can both contain. With m
  /// robots each route holds at most one visit of such a clique, so the cut
  /// is sum_{i in C} y_i <= m (<= 1 when every pair shares a mutex group).
  /// Its setup is O(visits^2) (more without the triangle inequality): it
  /// asks `stop` once per visit and throws BuildInterrupted when it says so.
  std::unique_ptr<CutSeparator> make_clique_separator(const BuildStop& stop = {}) const;
  /// Infeasible two-arc path cuts x_jk + sum_{i in I} x_ij <= y_j (and the
  /// mirror for an in-arc): I are the i for which i -> j -> k misses k's window.
  /// With max_arcs >= 3 also minimal infeasible paths P of 3..max_arcs arcs:
  /// x(P) <= y(inner visits of P).
  /// Its setup looks at every in-arc and out-arc pair of a visit: it asks
  /// `stop` once per visit and throws BuildInterrupted when it says so.
  std::unique_ptr<CutSeparator> make_path_separator(int max_arcs = 2, const BuildStop& stop = {}) const;
  /// Greedy routes (one per robot, in turn) along the largest LP arc values,
  /// repaired for time windows; then cheapest insertion into any route.
  std::unique_ptr<PrimalHeuristic> make_rounding_heuristic() const;

  /// One linear piece of a time-dependent reward on [t0, t1] (inside the
  /// visit's window): reward = alpha + beta t. z = 1 selects the piece,
  /// u carries the start time on it (t0 z <= u <= t1 z).
  struct Segment {
    double t0, t1, alpha, beta;
    int z_col, u_col;
  };
  struct Node {  // a kept visit
    VisitId visit;
    double reward;    // constant reward; for a timed one its largest value in the window
    double e, l;      // earliest / latest start
    int y_col, t_col;  // t_col: big_m only (-1 otherwise)
    std::vector<Segment> segments;  // non-empty when the reward varies within [e, l]
  };
  struct Arc {
    int from, to;     // node index; kStart / kEnd for the sites
    int col;
    int w_col = -1;   // time_flow, arcs leaving a visit: v = (start of `from`) - e_from when used, else 0
  };
  static constexpr int kStart = -1;
  static constexpr int kEnd = -2;
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Arc>& arcs() const { return arcs_; }
  /// Indices into arcs() of the arcs into (out of) kept visit i, in arc order;
  /// the arcs from the start are among the in-arcs, those to the end among
  /// the out-arcs.
  const std::vector<int>& in_arcs(int i) const { return in_arcs_[static_cast<std::size_t>(i)]; }
  const std::vector<int>& out_arcs(int i) const { return out_arcs_[static_cast<std::size_t>(i)]; }
  /// s_ij between two kept visits (or the start / end), as in the model
  /// (a table filled once the visits are chosen).
  double separation(int from, int to) const {
    return sep_[static_cast<std::size_t>(from + 1) * sep_stride_ + static_cast<std::size_t>(to == kEnd ? sep_stride_ - 1 : to)];
  }
  /// The problem the model is built on: the caller's, or its split copy.
  const Problem& problem() const { return *p_; }
  /// s_ab + s_bc >= s_ac for the start or a visit a, a visit b, a visit or
  /// the end c: then no path of visits reaches a visit (or the end) earlier
  /// than the direct step does.
  bool triangle_inequality() const { return triangle_; }

 private:
  // "prefix_a_b" (kStart: s, kEnd: e; b left out when -1000), or empty without names.
  std::string name(const char* prefix, int a, int b = -1000) const;
  // The visits that fit the interval, with their effective windows
  // (gap_windows.cpp): fills nodes_ and node_of_visit_, sets infeasible_.
  void compute_windows();
  // big_m's time rows (gap_big_m.cpp): along the arcs, and the arrival
  // bounds when `windows` (some window binds). Nothing for the others.
  void add_big_m_rows(bool windows);
  void add_time_flow_rows();
  // Latest start of the visit an arc leaves (time_flow: w_ij <= this x_ij).
  double time_flow_latest(const Arc& a) const;
  // s_ij from the problem (fills sep_).
  double compute_separation(int from, int to) const;
  // Whether the budget formulation is exact here (see GapFormulation::budget).
  bool budget_is_exact(bool windows) const;
  bool separations_obey_triangle();  // (ticks: O(n^3))
  // Time-dependent rewards (gap_rewards.cpp): the pieces of node i's reward
  // on [e_i, l_i], their columns and the rows tying them to y_i and t_i.
  void add_reward_segments(int i);
  // Start time of a kept visit in a MIP solution (t_i, or the w of its out-arcs).
  double start_value(int i, const std::vector<double>& x) const;

  // The caller's problem -> the split one (copies of wide-window visits).
  void split_windows(const Problem& p, double share);
  // Caller's visit of a model visit.
  VisitId original(VisitId v) const { return original_.empty() ? v : original_[idx(v)]; }

  const Problem* p_;
  const Problem* caller_;
  std::unique_ptr<Problem> split_;  // set when some visit was split; p_ points to it
  std::vector<VisitId> original_;   // split visit -> caller's visit
  std::vector<std::vector<int>> copies_;  // caller's visit -> its split visits
  int visits_split_ = 0;
  GapFormulation formulation_;
  bool names_ = true;
  BuildStop stop_;             // only while building (cleared at the end of the constructor)
  std::uint64_t work_ = 0, next_check_ = 0;
  /// Counts `units` of building work; asks stop_ every 65,536 units.
  void tick(std::uint64_t units) {
    work_ += units;
    if (stop_ && work_ >= next_check_) {
      next_check_ = work_ + (1u << 16);
      if (stop_()) throw BuildInterrupted();
    }
  }
  MipModel mip_;
  int robots_ = 1;
  bool infeasible_ = false;
  bool triangle_ = false;
  int arcs_eliminated_ = 0;
  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
  std::vector<double> sep_;  // (start, nodes) x (nodes, end), row-major
  std::size_t sep_stride_ = 0;
  std::vector<int> node_of_visit_;               // problem visit -> node or -1
  std::vector<std::vector<int>> out_arcs_, in_arcs_;  // per node: arc indices
  std::vector<int> start_arcs_, end_arcs_;
  int direct_arc_ = -1;                           // start -> end
};

}  // namespace exsched::mip
