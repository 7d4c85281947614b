// The request-scheduling MIP for a team: the assignment of every visit to one
// robot on top of request_model.cpp's precedences (formulation in request_model.hpp).
#include <algorithm>
#include <numeric>

#include "exsched/mip/request_model.hpp"
#include "gap_model_detail.hpp"

namespace exsched::mip {

namespace {
using detail::kTimeEps;
}

void RequestModel::build_team() {
  const Problem& p = *p_;
  team_ = true;
  const int n = static_cast<int>(items_.size());
  const std::size_t m = p.robots.size();
  mip_.name = (p.name.empty() ? std::string("problem") : p.name) + "-team-requests";
  auto visit = [&](int i) -> const Visit& { return p.visit(items_[static_cast<std::size_t>(i)].visit); };
  auto sep = [&](int i, int j) { return visit(i).duration + p.t(visit(i).to, visit(j).from); };
  bool identical = true;
  for (const Robot& r : p.robots) {
    const Robot& a = p.robots[0];
    identical = identical && r.start == a.start && r.end == a.end && r.t_begin == a.t_begin && r.t_end == a.t_end;
  }
  // Per visit: each robot's window E_ir..L_ir, the hull as t_i's bounds, y_ir.
  std::vector<std::vector<double>> e(static_cast<std::size_t>(n)), l(static_cast<std::size_t>(n));
  y_col_.assign(static_cast<std::size_t>(n), std::vector<int>(m, -1));
  for (int i = 0; i < n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    const Visit& v = visit(i);
    const RequestItem& it = items_[iu];
    double lo = kInf, hi = -kInf;
    for (std::size_t r = 0; r < m; ++r) {
      const Robot& rb = p.robots[r];
      const double er = std::max(it.open, rb.t_begin + p.t(rb.start, v.from));
      const double lr = std::min(it.close, rb.t_end - v.duration - p.t(v.to, rb.end));
      e[iu].push_back(er);
      l[iu].push_back(lr);
      if (er > lr + kTimeEps || (identical && r > iu)) continue;
      lo = std::min(lo, er);
      hi = std::max(hi, std::max(er, lr));
    }
    if (lo > hi) {
      if (reason_.empty())
        reason_ = "visit '" + v.name + "' cannot start within its window and still reach the end site in time";
      lo = hi = std::max(it.open, 0.0);
    }
    e_.push_back(lo);
    l_.push_back(hi);
    t_col_.push_back(mip_.add_col(1.0, lo, hi, false, "t_" + std::to_string(i)));
    for (int j = 0; j < i; ++j)
      if (v.mutex >= 0 && visit(j).mutex == v.mutex && reason_.empty())
        reason_ = "visits '" + visit(j).name + "' and '" + v.name + "' are in one mutex group";
  }
  if (!reason_.empty()) return;
  for (int i = 0; i < n; ++i) {
    const auto iu = static_cast<std::size_t>(i);
    std::vector<Entry> one, lower{{t_col_[iu], 1.0}}, upper{{t_col_[iu], 1.0}};
    for (std::size_t r = 0; r < m; ++r) {
      if (e[iu][r] > l[iu][r] + kTimeEps || (identical && r > iu)) continue;
      const int y = mip_.add_col(0.0, 0.0, 1.0, true, "y_" + std::to_string(i) + "_" + std::to_string(r), 2);
      y_col_[iu][r] = y;
      one.push_back({y, 1.0});
      lower.push_back({y, -e[iu][r]});
      upper.push_back({y, -std::max(e[iu][r], l[iu][r])});
    }
    mip_.lp.add_row(1.0, 1.0, one, "assign_" + std::to_string(i));
    mip_.lp.add_row(0.0, kInf, lower, "open_" + std::to_string(i));
    mip_.lp.add_row(-kInf, 0.0, upper, "close_" + std::to_string(i));
  }
  // Pairs: the single-robot rows, relaxed unless both visits are on robot r.
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(j);
      const double sij = sep(i, j), sji = sep(j, i);
      const bool ij = e_[iu] + sij <= l_[ju] + kTimeEps;
      const bool ji = e_[ju] + sji <= l_[iu] + kTimeEps;
      const int ti = t_col_[iu], tj = t_col_[ju];
      const double m1 = l_[iu] + sij - e_[ju];  // slack t_j - t_i >= s_ij needs at worst
      const double m2 = l_[ju] + sji - e_[iu];
      const double big = std::max({m1, m2, 0.0});
      int col = -1;
      if (ij && ji) {
        col = mip_.add_col(0.0, 0.0, 1.0, true, "p_" + std::to_string(i) + "_" + std::to_string(j), 1);
        ++precedence_vars_;
      }
      pairs_.push_back({i, j, col});
      const std::string tag = std::to_string(i) + "_" + std::to_string(j);
      for (std::size_t r = 0; r < m; ++r) {
        const int yi = y_col_[iu][r], yj = y_col_[ju][r];
        if (yi < 0 || yj < 0) continue;
        const std::string rt = "_r" + std::to_string(r);
        if (!ij && !ji) {  // never on one robot
          mip_.lp.add_row(-kInf, 1.0, {{yi, 1.0}, {yj, 1.0}}, "apart_" + tag + rt);
          continue;
        }
        // i before j (p = 1 or the only order): t_j - t_i >= s_ij - M1 (1 - p) - M (2 - y_ir - y_jr).
        if (ij && m1 > 0.0) {
          if (col >= 0)
            mip_.lp.add_row(sij - m1 - 2 * big, kInf, {{tj, 1.0}, {ti, -1.0}, {col, -m1}, {yi, -big}, {yj, -big}},
                            "ij_" + tag + rt);
          else
            mip_.lp.add_row(sij - 2 * big, kInf, {{tj, 1.0}, {ti, -1.0}, {yi, -big}, {yj, -big}}, "ij_" + tag + rt);
        }
        // j before i (p = 0 or the only order): t_i - t_j >= s_ji - M2 p - M (2 - y_ir - y_jr).
        if (ji && m2 > 0.0) {
          if (col >= 0)
            mip_.lp.add_row(sji - 2 * big, kInf, {{ti, 1.0}, {tj, -1.0}, {col, m2}, {yi, -big}, {yj, -big}},
                            "ji_" + tag + rt);
          else
            mip_.lp.add_row(sji - 2 * big, kInf, {{ti, 1.0}, {tj, -1.0}, {yi, -big}, {yj, -big}}, "ji_" + tag + rt);
        }
      }
    }
  // Exactness: the triangle inequality on the separations and through every
  // robot's start and end.
  for (int k = 0; k < n && exact_; ++k)
    for (int i = 0; i < n && exact_; ++i) {
      if (i == k) continue;
      for (const Robot& r : p.robots) {
        if (p.t(r.start, visit(k).from) + sep(k, i) < p.t(r.start, visit(i).from) - kTimeEps) exact_ = false;
        if (sep(i, k) + visit(k).duration + p.t(visit(k).to, r.end) <
            visit(i).duration + p.t(visit(i).to, r.end) - kTimeEps)
          exact_ = false;
      }
      for (int j = 0; j < n && exact_; ++j)
        if (j != i && j != k && sep(i, k) + sep(k, j) < sep(i, j) - kTimeEps) exact_ = false;
    }
}

std::optional<std::vector<ScheduledVisit>> RequestModel::decode_team(const std::vector<double>& x,
                                                                     std::vector<std::size_t>* robot) const {
  const Problem& p = *p_;
  const int n = static_cast<int>(items_.size());
  std::vector<std::vector<int>> on(p.robots.size());
  for (int i = 0; i < n; ++i) {
    std::size_t best = p.robots.size();
    double best_y = 0.5;
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      const int y = y_col_[static_cast<std::size_t>(i)][r];
      if (y >= 0 && x[static_cast<std::size_t>(y)] > best_y) best = r, best_y = x[static_cast<std::size_t>(y)];
    }
    if (best == p.robots.size()) return std::nullopt;
    on[best].push_back(i);
  }
  std::vector<ScheduledVisit> route;
  if (robot) robot->clear();
  for (std::size_t r = 0; r < on.size(); ++r) {
    std::stable_sort(on[r].begin(), on[r].end(), [&](int a, int b) {
      return x[static_cast<std::size_t>(t_col_[static_cast<std::size_t>(a)])] <
             x[static_cast<std::size_t>(t_col_[static_cast<std::size_t>(b)])];
    });
    const Robot& rb = p.robots[r];
    SiteId here = rb.start;
    Time free_at = rb.t_begin;
    for (int i : on[r]) {
      const RequestItem& it = items_[static_cast<std::size_t>(i)];
      const Visit& v = p.visit(it.visit);
      const Time start = std::max(it.open, free_at + p.t(here, v.from));
      if (start > it.close + kTimeEps) return std::nullopt;
      route.push_back({it.visit, start});
      if (robot) robot->push_back(r);
      free_at = start + v.duration;
      here = v.to;
    }
    if (free_at + p.t(here, rb.end) > rb.t_end + kTimeEps) return std::nullopt;
  }
  return route;
}

}  // namespace exsched::mip
