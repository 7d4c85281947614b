#pragma once
// The request-scheduling MIP (docs/mip.md, "Request scheduling"), the model
// of the scheduler the paper cites: every given visit is scheduled, inside
// its window, as early as possible, with travel between them.
//
//   min  sum_i t_i
//   s.t. E_i <= t_i <= L_i
//        t_j >= t_i + s_ij                             (only i before j is possible)
//        t_j >= t_i + s_ij - M_ij (1 - p_ij)           (both orders possible:
//        t_i >= t_j + s_ji - M_ji p_ij                  p_ij = 1 puts i first)
//        p_ij binary
//
// with s_ij = dur_i + travel(to_i, from_j), E_i = max(open_i, t_begin +
// travel(start, from_i)), L_i = min(close_i, t_end - dur_i - travel(to_i,
// end)), M_ij = L_i + s_ij - E_j. Precedence variables exist only for pairs
// whose windows let both orders happen. Separating every ordered pair (not
// only consecutive ones) is exact when the separations obey the triangle
// inequality (exact() says whether they do); otherwise the model is stricter
// than the problem and its schedules are still valid.
//
// A team (more than one robot) adds an assignment: y_ir = 1 when robot r
// serves visit i (only robots whose interval allows the visit on its own),
//   sum_r y_ir = 1,   sum_r E_ir y_ir <= t_i <= sum_r L_ir y_ir
// (E_ir, L_ir as above with robot r's start, end and interval; t_i's bounds
// are their hull), and every separation row holds only when both visits are
// on the same robot: per robot r, the rows above relaxed by M (2 - y_ir - y_jr)
// with M the largest slack any of them needs; two visits that fit no order
// get y_ir + y_jr <= 1. When all robots are the same, visit i may use robots
// 0..i only (symmetry breaking). exact() checks the triangle inequality
// through every robot's start and end.
#include <optional>
#include <string>
#include <vector>

#include "exsched/mip/mip_model.hpp"
#include "exsched/problem/problem.hpp"
#include "exsched/problem/schedule.hpp"

namespace exsched::mip {

struct RequestItem {
  VisitId visit{};
  Time open = 0.0;   // the window to use (e.g. a restricted one)
  Time close = 0.0;
};

class RequestModel {
 public:
  RequestModel(const Problem& p, std::vector<RequestItem> items);

  const MipModel& mip() const { return mip_; }
  /// Proven infeasible before any solve (a window, a pair, a mutex group); why.
  bool infeasible() const { return !reason_.empty(); }
  const std::string& infeasible_reason() const { return reason_; }
  /// The triangle inequality holds on the separations (the model is exact).
  bool exact() const { return exact_; }
  int num_precedence_vars() const { return precedence_vars_; }

  /// The visits in the order of their t values, each at its earliest start
  /// along that order; nullopt if that misses a window (not for model solutions).
  /// A team: grouped by robot (robot 0 first), each robot's visits in the
  /// order of their t values; `robot` (required then) gets each entry's robot.
  std::optional<std::vector<ScheduledVisit>> decode(const std::vector<double>& x,
                                                    std::vector<std::size_t>* robot = nullptr) const;
  /// Column vector of a route holding every item; nullopt when it misses one.
  /// One robot only (a team's model answers nullopt).
  std::optional<std::vector<double>> encode(const std::vector<ScheduledVisit>& route) const;

 private:
  const Problem* p_;
  std::vector<RequestItem> items_;
  std::vector<double> e_, l_;
  std::vector<int> t_col_;
  struct Pair {
    int i, j, col;  // col = -1: fixed order i before j
  };
  std::vector<Pair> pairs_;
  void build_team();
  std::optional<std::vector<ScheduledVisit>> decode_team(const std::vector<double>& x,
                                                         std::vector<std::size_t>* robot) const;
  bool team_ = false;
  std::vector<std::vector<int>> y_col_;  // a team's y_ir columns, -1: robot r cannot serve visit i
  MipModel mip_;
  std::string reason_;
  bool exact_ = true;
  int precedence_vars_ = 0;
};

}  // namespace exsched::mip
