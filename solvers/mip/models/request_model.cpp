// The request-scheduling MIP; the formulation is in request_model.hpp.
#include "exsched/mip/request_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gap_model_detail.hpp"

namespace exsched::mip {

namespace {
using detail::kTimeEps;
}

RequestModel::RequestModel(const Problem& p, std::vector<RequestItem> items) : p_(&p), items_(std::move(items)) {
  if (p.robots.size() > 1) {
    build_team();
    return;
  }
  const Robot& r = p.robots.at(0);
  const int n = static_cast<int>(items_.size());
  mip_.name = (p.name.empty() ? std::string("problem") : p.name) + "-requests";
  auto visit = [&](int i) -> const Visit& { return p.visit(items_[static_cast<std::size_t>(i)].visit); };
  auto sep = [&](int i, int j) { return visit(i).duration + p.t(visit(i).to, visit(j).from); };
  for (int i = 0; i < n; ++i) {
    const Visit& v = visit(i);
    const RequestItem& it = items_[static_cast<std::size_t>(i)];
    const double e = std::max(it.open, r.t_begin + p.t(r.start, v.from));
    const double l = std::min(it.close, r.t_end - v.duration - p.t(v.to, r.end));
    if (e > l + kTimeEps && reason_.empty())
      reason_ = "visit '" + v.name + "' cannot start within its window and still reach the end site in time";
    e_.push_back(e);
    l_.push_back(std::max(e, l));
    t_col_.push_back(mip_.add_col(1.0, e, std::max(e, l), false, "t_" + std::to_string(i)));
    for (int j = 0; j < i; ++j)
      if (v.mutex >= 0 && visit(j).mutex == v.mutex && reason_.empty())
        reason_ = "visits '" + visit(j).name + "' and '" + v.name + "' are in one mutex group";
  }
  for (int i = 0; i < n && reason_.empty(); ++i)
    for (int j = i + 1; j < n && reason_.empty(); ++j) {
      const double sij = sep(i, j), sji = sep(j, i);
      const auto iu = static_cast<std::size_t>(i), ju = static_cast<std::size_t>(j);
      const bool ij = e_[iu] + sij <= l_[ju] + kTimeEps;
      const bool ji = e_[ju] + sji <= l_[iu] + kTimeEps;
      const int ti = t_col_[iu], tj = t_col_[ju];
      if (!ij && !ji) {
        reason_ = "visits '" + visit(i).name + "' and '" + visit(j).name + "' cannot both fit their windows";
      } else if (ij && !ji) {
        mip_.lp.add_row(sij, kInf, {{tj, 1.0}, {ti, -1.0}}, "before_" + std::to_string(i) + "_" + std::to_string(j));
        pairs_.push_back({i, j, -1});
      } else if (ji && !ij) {
        mip_.lp.add_row(sji, kInf, {{ti, 1.0}, {tj, -1.0}}, "before_" + std::to_string(j) + "_" + std::to_string(i));
        pairs_.push_back({j, i, -1});
      } else {
        const int col = mip_.add_col(0.0, 0.0, 1.0, true, "p_" + std::to_string(i) + "_" + std::to_string(j), 1);
        ++precedence_vars_;
        pairs_.push_back({i, j, col});
        const double m1 = l_[iu] + sij - e_[ju];  // t_j - t_i - M1 p >= s_ij - M1
        if (m1 > 0.0)
          mip_.lp.add_row(sij - m1, kInf, {{tj, 1.0}, {ti, -1.0}, {col, -m1}}, "ij_" + std::to_string(i) + "_" + std::to_string(j));
        const double m2 = l_[ju] + sji - e_[iu];  // t_i - t_j + M2 p >= s_ji
        if (m2 > 0.0)
          mip_.lp.add_row(sji, kInf, {{ti, 1.0}, {tj, -1.0}, {col, m2}}, "ji_" + std::to_string(i) + "_" + std::to_string(j));
      }
    }
  // Exactness: s_ik + s_kj >= s_ij for every triple, and the same through
  // the start and to the end sites.
  for (int k = 0; k < n && exact_; ++k)
    for (int i = 0; i < n && exact_; ++i) {
      if (i == k) continue;
      if (p.t(r.start, visit(k).from) + sep(k, i) < p.t(r.start, visit(i).from) - kTimeEps) exact_ = false;
      if (sep(i, k) + visit(k).duration + p.t(visit(k).to, r.end) < visit(i).duration + p.t(visit(i).to, r.end) - kTimeEps)
        exact_ = false;
      for (int j = 0; j < n && exact_; ++j)
        if (j != i && j != k && sep(i, k) + sep(k, j) < sep(i, j) - kTimeEps) exact_ = false;
    }
}

std::optional<std::vector<ScheduledVisit>> RequestModel::decode(const std::vector<double>& x,
                                                                std::vector<std::size_t>* robot) const {
  if (team_) return decode_team(x, robot);
  const int n = static_cast<int>(items_.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return x[static_cast<std::size_t>(t_col_[static_cast<std::size_t>(a)])] < x[static_cast<std::size_t>(t_col_[static_cast<std::size_t>(b)])];
  });
  const Robot& r = p_->robots[0];
  std::vector<ScheduledVisit> route;
  SiteId here = r.start;
  Time free_at = r.t_begin;
  for (int i : order) {
    const RequestItem& it = items_[static_cast<std::size_t>(i)];
    const Visit& v = p_->visit(it.visit);
    const Time start = std::max(it.open, free_at + p_->t(here, v.from));
    if (start > it.close + kTimeEps) return std::nullopt;
    route.push_back({it.visit, start});
    free_at = start + v.duration;
    here = v.to;
  }
  if (free_at + p_->t(here, r.end) > r.t_end + kTimeEps) return std::nullopt;
  return route;
}

std::optional<std::vector<double>> RequestModel::encode(const std::vector<ScheduledVisit>& route) const {
  if (team_) return std::nullopt;
  const int n = static_cast<int>(items_.size());
  if (static_cast<int>(route.size()) != n) return std::nullopt;
  std::vector<double> x(static_cast<std::size_t>(mip_.lp.num_cols()), 0.0);
  std::vector<int> rank(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < n; ++k) {
    int found = -1;
    for (int i = 0; i < n; ++i)
      if (items_[static_cast<std::size_t>(i)].visit == route[static_cast<std::size_t>(k)].visit) found = i;
    if (found < 0 || rank[static_cast<std::size_t>(found)] >= 0) return std::nullopt;
    rank[static_cast<std::size_t>(found)] = k;
    x[static_cast<std::size_t>(t_col_[static_cast<std::size_t>(found)])] = route[static_cast<std::size_t>(k)].start;
  }
  for (const Pair& pr : pairs_)
    if (pr.col >= 0) x[static_cast<std::size_t>(pr.col)] = rank[static_cast<std::size_t>(pr.i)] < rank[static_cast<std::size_t>(pr.j)] ? 1.0 : 0.0;
  return x;
}

}  // namespace exsched::mip
