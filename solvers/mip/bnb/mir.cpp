// c-MIR cuts. See mir.hpp and docs/mip.md.
//
// An aggregated row in <= form, sum_j a_j z_j <= beta, is a nonnegative
// combination of the model's rows (each used on the side it is tight at).
// 1. Bound substitution: every continuous column z_j is written as its
//    distance y_j >= 0 from its closest bound: a simple bound
//    (z = l + y, z = u - y) or a variable bound (z = d x_k + d0 + y below,
//    z = d x_k + d0 - y above, which moves a_j d onto the integer x_k).
//    Terms with a positive coefficient on y are dropped (a relaxation); the
//    others form s = -sum_{c_j < 0} c_j y_j >= 0.
// 2. Complementation: every integer column is written as its distance
//    x'_k >= 0 from a bound (x = l + x' or x = u - x').
// 3. With a divisor delta > 0 the row reads sum g_k x'_k - s <= b, g = a'/delta,
//    b = beta'/delta, f0 = b - floor(b) in (0, 1), and MIR gives
//      sum (floor(g_k) + max(0, f_k - f0) / (1 - f0)) x'_k - s / (delta (1 - f0)) <= floor(b),
//    f_k = g_k - floor(g_k) (Nemhauser and Wolsey 1988, II.1.7).
// The heuristic of Marchand and Wolsey (2001) picks delta among the
// |coefficients| of the integer columns strictly inside their bounds, then
// tries smaller divisors (see the code for the exact sequence), then flips the complementation of those columns one
// at a time, keeping what raises the efficacy. When no divisor gives a cut,
// the continuous column farthest from its bounds is eliminated by adding a
// tight row that holds it, up to max_aggregation rows.
#include "bnb/mir.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "bnb/cut_util.hpp"

namespace exsched::mip::detail {

namespace {

constexpr double kTightTol = 1e-6;   // a row is tight when its slack is below this (relative)
constexpr double kMinDistance = 1e-6;  // a continuous column this close to a bound is not eliminated

// How a continuous column is written through a bound.
enum class BoundKind : std::uint8_t { lower, upper, var_lower, var_upper };

struct Substituted {  // a continuous term c y_j with c < 0 (the others are dropped)
  int col;
  double c;
  BoundKind kind;
  const VarBound* vb;
};

std::size_t cut_signature(const Cut& c) {
  std::size_t h = std::hash<long long>()(std::llround(c.lb * 1e6));
  for (const Entry& e : c.entries)
    h = h * 1000003u ^ (std::hash<int>()(e.index) + 0x9e3779b97f4a7c15ull * static_cast<std::size_t>(std::llround(e.value * 1e6)));
  return h;
}

}  // namespace

std::vector<std::vector<VarBound>> variable_bounds(const MipModel& model, const LpModel& M, std::vector<char>* vb_row) {
  const int n = M.num_cols(), m = M.num_rows();
  std::vector<std::vector<VarBound>> vb(static_cast<std::size_t>(n));
  if (vb_row) vb_row->assign(static_cast<std::size_t>(m), 0);
  auto is_int = [&](int j) { return model.integer[static_cast<std::size_t>(j)] != 0; };
  for (int i = 0; i < m; ++i) {
    const auto row = M.row(i);
    if (row.size() != 2) continue;
    const bool i0 = is_int(row[0].index), i1 = is_int(row[1].index);
    if (i0 == i1) continue;
    const Entry z = i0 ? row[1] : row[0], xk = i0 ? row[0] : row[1];
    if (!std::isfinite(M.col_lb(xk.index)) || !std::isfinite(M.col_ub(xk.index))) continue;
    // a z + b x <= ub  ->  z <= (ub - b x) / a (a > 0) or z >= (ub - b x) / a (a < 0); likewise for lb.
    auto add = [&](double side, bool le) {
      if (!std::isfinite(side)) return;
      const bool upper = (z.value > 0.0) == le;
      vb[static_cast<std::size_t>(z.index)].push_back({xk.index, -xk.value / z.value, side / z.value, upper});
    };
    add(M.row_ub(i), true);
    add(M.row_lb(i), false);
    if (vb_row) (*vb_row)[static_cast<std::size_t>(i)] = 1;
  }
  return vb;
}

void mir_cuts(const MipModel& model, const LpModel& M, const std::vector<double>& col_lb,
              const std::vector<double>& col_ub, const std::vector<double>& x, const MirOptions& opt,
              std::vector<Cut>& out) {
  auto lb_of = [&](int j) { return col_lb[static_cast<std::size_t>(j)]; };
  auto ub_of = [&](int j) { return col_ub[static_cast<std::size_t>(j)]; };
  const int n = M.num_cols(), m = M.num_rows();
  auto is_int = [&](int j) { return model.integer[static_cast<std::size_t>(j)] != 0; };
  std::vector<char> vb_row;
  const std::vector<std::vector<VarBound>> vbs = variable_bounds(model, M, &vb_row);
  std::vector<int> col_start;
  std::vector<Entry> col_rows;
  M.column_copy(col_start, col_rows);
  auto xv = [&](int j) { return x[static_cast<std::size_t>(j)]; };
  const std::vector<double> act = M.activities(x);
  auto slack = [&](int i, bool upper) {  // relative slack of row i on its upper (lower) side
    const double side = upper ? M.row_ub(i) : M.row_lb(i);
    if (!std::isfinite(side)) return kInf;
    return (upper ? side - act[static_cast<std::size_t>(i)] : act[static_cast<std::size_t>(i)] - side) /
           std::max(1.0, std::abs(side));
  };

  // The closest bound of a continuous column at x (distance, kind, variable bound).
  struct Closest {
    double dist = kInf;
    BoundKind kind = BoundKind::lower;
    const VarBound* vb = nullptr;
  };
  auto closest = [&](int j, bool want_lower) {
    Closest best;
    const double z = xv(j);
    const double lb = lb_of(j), ub = ub_of(j);
    if (want_lower && std::isfinite(lb)) best = {z - lb, BoundKind::lower, nullptr};
    if (!want_lower && std::isfinite(ub)) best = {ub - z, BoundKind::upper, nullptr};
    for (const VarBound& b : vbs[static_cast<std::size_t>(j)]) {
      if (b.upper == want_lower) continue;
      if (!std::isfinite(lb_of(b.col)) || !std::isfinite(ub_of(b.col))) continue;
      const double val = b.d * xv(b.col) + b.d0;
      const double dist = b.upper ? val - z : z - val;
      // Variable bounds are preferred on ties (they tie the continuous column to an integer one).
      if (dist <= best.dist + 1e-9) best = {dist, b.upper ? BoundKind::var_upper : BoundKind::var_lower, &b};
    }
    return best;
  };
  auto nearest = [&](int j) {
    const Closest lo = closest(j, true), hi = closest(j, false);
    return lo.dist <= hi.dist ? lo : hi;
  };

  ColumnAccumulator agg(n), ia(n), pi(n);
  std::vector<Substituted> conts;
  std::vector<double> lo(static_cast<std::size_t>(n)), up(static_cast<std::size_t>(n));
  std::vector<char> comp(static_cast<std::size_t>(n), 0);
  std::vector<std::pair<double, Cut>> found;
  std::unordered_set<std::size_t> seen;
  const CutLimits limits{opt.max_dynamism, opt.min_efficacy, -1};
  // Buffers reused by every try (no allocation per aggregation).
  std::vector<int> frac;       // integer columns strictly inside their bounds
  std::vector<double> deltas;  // candidate divisors
  Cut trial;

  // c-MIR on the current aggregation; returns the best cut's efficacy (0: none).
  auto try_cmir = [&](double beta, Cut& best_cut) -> double {
    // 1. Bound substitution.
    ia.clear();
    conts.clear();
    double beta0 = beta;
    for (int j : agg.touched) {
      const double a = agg.v[static_cast<std::size_t>(j)];
      if (a == 0.0) continue;
      if (is_int(j)) {
        ia.add(j, a);
        continue;
      }
      const Closest b = nearest(j);
      if (!std::isfinite(b.dist)) return 0.0;  // no bound to write it from
      double c = 0.0;
      switch (b.kind) {
        case BoundKind::lower: beta0 -= a * lb_of(j); c = a; break;
        case BoundKind::upper: beta0 -= a * ub_of(j); c = -a; break;
        case BoundKind::var_lower: ia.add(b.vb->col, a * b.vb->d); beta0 -= a * b.vb->d0; c = a; break;
        case BoundKind::var_upper: ia.add(b.vb->col, a * b.vb->d); beta0 -= a * b.vb->d0; c = -a; break;
      }
      if (c < 0.0) conts.push_back({j, c, b.kind, b.vb});
    }
    // 2. Integer bounds and the initial complementation (closer bound);
    // coefficients tiny beside the largest go to the right-hand side.
    double gmax = 0.0;
    for (int k : ia.touched) gmax = std::max(gmax, std::abs(ia.v[static_cast<std::size_t>(k)]));
    frac.clear();
    for (int k : ia.touched) {
      const auto ku = static_cast<std::size_t>(k);
      double& g = ia.v[ku];
      const double l = std::ceil(lb_of(k) - 1e-9), u = std::floor(ub_of(k) + 1e-9);
      lo[ku] = l;
      up[ku] = u;
      if (g == 0.0) continue;
      if (std::abs(g) <= 1e-9 * gmax || l == u) {
        const double worst = g > 0.0 ? l : u;  // g x >= g * worst
        if (!std::isfinite(worst)) return 0.0;
        beta0 -= g * worst;
        g = 0.0;
        continue;
      }
      if (!std::isfinite(l) && !std::isfinite(u)) return 0.0;
      comp[ku] = !std::isfinite(l) || (std::isfinite(u) && u - xv(k) < xv(k) - l);
      if (xv(k) > l + 1e-6 && xv(k) < u - 1e-6) frac.push_back(k);
    }
    if (frac.empty()) return 0.0;

    // The cut for a divisor and the current complementation, in the
    // original columns as pi x >= pi0 (the MIR row negated).
    auto eval = [&](double delta, Cut& cut) -> double {
      double b = beta0;
      for (int k : ia.touched) {
        const auto ku = static_cast<std::size_t>(k);
        const double g = ia.v[ku];
        if (g != 0.0) b -= g * (comp[ku] ? up[ku] : lo[ku]);
      }
      b /= delta;
      if (!std::isfinite(b) || std::abs(b) > 1e9) return 0.0;
      const double f0 = b - std::floor(b);
      if (f0 < opt.min_fraction || f0 > opt.max_fraction) return 0.0;
      pi.clear();
      double rhs = std::floor(b);  // sum pi x <= rhs, built below
      for (int k : ia.touched) {
        const auto ku = static_cast<std::size_t>(k);
        if (ia.v[ku] == 0.0) continue;
        const double g = (comp[ku] ? -ia.v[ku] : ia.v[ku]) / delta;
        const double fk = g - std::floor(g);
        const double G = std::floor(g) + std::max(0.0, fk - f0) / (1.0 - f0);
        if (G == 0.0) continue;
        if (comp[ku]) {  // x' = u - x
          pi.add(k, -G);
          rhs -= G * up[ku];
        } else {  // x' = x - l
          pi.add(k, G);
          rhs += G * lo[ku];
        }
      }
      for (const Substituted& s : conts) {
        const double C = s.c / (delta * (1.0 - f0));
        switch (s.kind) {
          case BoundKind::lower: pi.add(s.col, C); rhs += C * lb_of(s.col); break;
          case BoundKind::upper: pi.add(s.col, -C); rhs -= C * ub_of(s.col); break;
          case BoundKind::var_lower: pi.add(s.col, C); pi.add(s.vb->col, -C * s.vb->d); rhs += C * s.vb->d0; break;
          case BoundKind::var_upper: pi.add(s.col, -C); pi.add(s.vb->col, C * s.vb->d); rhs -= C * s.vb->d0; break;
        }
      }
      for (int j : pi.touched) pi.v[static_cast<std::size_t>(j)] = -pi.v[static_cast<std::size_t>(j)];
      return finish_cut(col_lb, col_ub, x, pi, -rhs, limits, cut);
    };

    // 3. Divisors: the |coefficients| of the columns inside their bounds.
    deltas.clear();
    for (int k : frac) {
      const double d = std::abs(ia.v[static_cast<std::size_t>(k)]);
      if (d < 1e-6 || std::any_of(deltas.begin(), deltas.end(), [&](double e) { return std::abs(e - d) <= 1e-9 * d; }))
        continue;
      deltas.push_back(d);
      if (static_cast<int>(deltas.size()) >= opt.max_deltas) break;
    }
    double best = 0.0, best_delta = 0.0;
    for (double d : deltas) {
      const double e = eval(d, trial);
      if (e > best) best = e, best_delta = d, std::swap(best_cut, trial);
    }
    if (best == 0.0) return 0.0;
    // Then smaller divisors, each from the best so far (after a gain at /2
    // the next try is /8 of the first, as written here; Marchand and Wolsey
    // divide the first best by 2, 4 and 8).
    for (double div : {2.0, 4.0, 8.0}) {
      const double e = eval(best_delta / div, trial);
      if (e > best) best = e, best_delta /= div, std::swap(best_cut, trial);
    }
    // 4. Flip the complementation of the columns inside their bounds.
    for (int k : frac) {
      const auto ku = static_cast<std::size_t>(k);
      comp[ku] = !comp[ku];
      const double e = eval(best_delta, trial);
      if (e > best) best = e, std::swap(best_cut, trial);
      else comp[ku] = !comp[ku];
    }
    return best;
  };

  // Starting rows: the tight rows that are not variable bounds.
  std::vector<char> used(static_cast<std::size_t>(m), 0);
  std::vector<int> used_list;
  for (int r = 0; r < m; ++r) {
    if (vb_row[static_cast<std::size_t>(r)]) continue;
    for (bool upper : {true, false}) {
      if (!(slack(r, upper) <= kTightTol)) continue;
      const double sign = upper ? 1.0 : -1.0;
      agg.clear();
      for (const Entry& e : M.row(r)) agg.add(e.index, sign * e.value);
      double beta = sign * (upper ? M.row_ub(r) : M.row_lb(r));
      for (int i : used_list) used[static_cast<std::size_t>(i)] = 0;
      used_list.assign({r});
      used[static_cast<std::size_t>(r)] = 1;
      for (int step = 0;; ++step) {
        Cut cut;
        const double eff = try_cmir(beta, cut);
        if (eff > 0.0) {
          if (seen.insert(cut_signature(cut)).second) found.push_back({eff, std::move(cut)});
          break;
        }
        if (step >= opt.max_aggregation) break;
        // Eliminate the continuous column farthest from its bounds, through a
        // tight row that holds it (least slack, then fewest nonzeros).
        int best_col = -1, best_row = -1;
        double best_dist = kMinDistance, best_lambda = 0.0;
        for (int j : agg.touched) {
          const double a = agg.v[static_cast<std::size_t>(j)];
          if (a == 0.0 || is_int(j)) continue;
          const double dist = nearest(j).dist;
          if (!(dist > best_dist)) continue;
          int pick = -1;
          double pick_lambda = 0.0, pick_slack = kInf;
          std::size_t pick_len = 0;
          for (int p = col_start[static_cast<std::size_t>(j)]; p < col_start[static_cast<std::size_t>(j) + 1]; ++p) {
            const int i = col_rows[static_cast<std::size_t>(p)].index;
            if (used[static_cast<std::size_t>(i)] || vb_row[static_cast<std::size_t>(i)]) continue;
            const double lambda = -a / col_rows[static_cast<std::size_t>(p)].value;
            const double sl = slack(i, lambda > 0.0);
            if (!(sl <= kTightTol)) continue;
            const std::size_t len = M.row(i).size();
            if (sl < pick_slack - 1e-12 || (sl <= pick_slack + 1e-12 && len < pick_len))
              pick = i, pick_lambda = lambda, pick_slack = sl, pick_len = len;
          }
          if (pick < 0) continue;
          best_col = j, best_row = pick, best_dist = dist, best_lambda = pick_lambda;
        }
        if (best_row < 0) break;
        for (const Entry& en : M.row(best_row)) agg.add(en.index, best_lambda * en.value);
        beta += best_lambda * (best_lambda > 0.0 ? M.row_ub(best_row) : M.row_lb(best_row));
        agg.v[static_cast<std::size_t>(best_col)] = 0.0;  // eliminated exactly
        used[static_cast<std::size_t>(best_row)] = 1;
        used_list.push_back(best_row);
      }
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < found.size() && static_cast<int>(i) < opt.max_cuts; ++i) out.push_back(std::move(found[i].second));
}

}  // namespace exsched::mip::detail
