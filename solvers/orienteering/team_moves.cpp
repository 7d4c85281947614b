#include "exsched/orienteering/team_moves.hpp"

#include <vector>

#include "exsched/orienteering/local_search.hpp"
#include "exsched/orienteering/segment.hpp"

namespace exsched::orienteering {

namespace {

// A run of consecutive visits: its Segment and the travel between its visits.
struct Run {
  Segment seg;
  Time inner = 0.0;

  static Run of(const GapData& d, Node v) { return {Segment::of(d, v), 0.0}; }
  Run then(const GapData& d, const Run& y) const {
    if (seg.empty) return y;
    if (y.seg.empty) return *this;
    return {seg.then(d, y.seg), inner + d.travel(seg.last_site, y.seg.first_site) + y.inner};
  }
};

// Every run t[j, j+b) with b <= max_len.
class Runs {
 public:
  Runs(const Tour& t, std::size_t max_len) : width_(max_len + 1), runs_((t.size() + 1) * width_) {
    const GapData& d = t.data();
    for (std::size_t j = 0; j < t.size(); ++j) {
      Run r;
      for (std::size_t b = 1; b <= max_len && j + b <= t.size(); ++b) {
        r = r.then(d, Run::of(d, t[j + b - 1]));
        runs_[j * width_ + b] = r;
      }
    }
  }
  const Run& at(std::size_t j, std::size_t b) const { return runs_[j * width_ + b]; }

 private:
  std::size_t width_;
  std::vector<Run> runs_;
};

// Every tail t[i, end), i = 0..size.
std::vector<Run> suffixes(const Tour& t) {
  const GapData& d = t.data();
  std::vector<Run> s(t.size() + 1);
  for (std::size_t k = t.size(); k-- > 0;) s[k] = Run::of(d, t[k]).then(d, s[k + 1]);
  return s;
}

// c[k]: the travel of the legs into positions 0..k-1 (c[size + 1]: the whole tour).
std::vector<Time> cumulative_legs(const Tour& t) {
  const GapData& d = t.data();
  std::vector<Time> c(t.size() + 2, 0.0);
  for (std::size_t k = 0; k <= t.size(); ++k) c[k + 1] = c[k] + d.travel(t.site_before(k), t.site_at(k));
  return c;
}

// How the tour's travel changes when positions [a, b) become the run `m`.
Time travel_change(const Tour& t, const std::vector<Time>& c, std::size_t a, std::size_t b, const Run& m) {
  const GapData& d = t.data();
  const std::size_t before = t.site_before(a), after = t.site_at(b);
  const Time new_legs = m.seg.empty ? d.travel(before, after)
                                    : d.travel(before, m.seg.first_site) + m.inner + d.travel(m.seg.last_site, after);
  return new_legs - (c[b + 1] - c[a]);
}

std::vector<Node> nodes(const Tour& t, std::size_t a, std::size_t b) {
  return std::vector<Node>(t.visits().begin() + static_cast<std::ptrdiff_t>(a),
                           t.visits().begin() + static_cast<std::ptrdiff_t>(b));
}

// The exact check of a screened trade (both tours re-timed), then the move.
bool confirm_trade(Solution& s, std::size_t r1, std::size_t a1, std::size_t b1, std::size_t r2, std::size_t a2,
                   std::size_t b2) {
  const Tour& t1 = s.tour(r1);
  const Tour& t2 = s.tour(r2);
  const SpliceEval e1 = t1.evaluate(a1, b1, nodes(t2, a2, b2));
  if (!e1.feasible) return false;
  const SpliceEval e2 = t2.evaluate(a2, b2, nodes(t1, a1, b1));
  if (!e2.feasible || e1.reward_delta + e2.reward_delta < -kEps ||
      !(e1.travel_delta + e2.travel_delta < -kTravelGain))
    return false;
  s.trade(r1, a1, b1, r2, a2, b2);
  return true;
}

}  // namespace

bool trade(Solution& s, std::size_t r1, std::size_t r2, std::size_t max_len) {
  const GapData& d = s.data();
  const Tour& t1 = s.tour(r1);
  const Tour& t2 = s.tour(r2);
  const std::size_t n1 = t1.size(), n2 = t2.size();
  if (r1 == r2 || n1 + n2 == 0 || max_len == 0) return false;
  const std::vector<Time> c1 = cumulative_legs(t1), c2 = cumulative_legs(t2);
  const Runs runs2(t2, max_len);
  for (std::size_t i = 0; i <= n1; ++i) {
    Run A;  // t1[i, i+a)
    for (std::size_t a = 0; a <= max_len && i + a <= n1; ++a) {
      if (a > 0) {
        A = A.then(d, Run::of(d, t1[i + a - 1]));
        if (!A.seg.ok) break;
      }
      for (std::size_t j = 0; j <= n2; ++j) {
        // A would start after t2's visits before j, whose departures only get later.
        if (a > 0 && t2.depart_before(j) > A.seg.L + kEps) break;
        for (std::size_t b = a == 0 ? 1 : 0; b <= max_len && j + b <= n2; ++b) {
          const Run& B = runs2.at(j, b);
          if (!B.seg.ok) break;
          if (b > 0 && t1.depart_before(i) > B.seg.L + kEps) continue;
          const Time delta = travel_change(t1, c1, i, i + a, B) + travel_change(t2, c2, j, j + b, A);
          if (!(delta < -kTravelGain) || !t1.fits(i, i + a, B.seg) || !t2.fits(j, j + b, A.seg)) continue;
          if (confirm_trade(s, r1, i, i + a, r2, j, j + b)) return true;
        }
      }
    }
  }
  return false;
}

bool two_opt_star(Solution& s, std::size_t r1, std::size_t r2) {
  const Tour& t1 = s.tour(r1);
  const Tour& t2 = s.tour(r2);
  const std::size_t n1 = t1.size(), n2 = t2.size();
  if (r1 == r2 || n1 + n2 == 0) return false;
  const std::vector<Time> c1 = cumulative_legs(t1), c2 = cumulative_legs(t2);
  const std::vector<Run> tail1 = suffixes(t1), tail2 = suffixes(t2);
  for (std::size_t i = 0; i <= n1; ++i) {
    const Run& A = tail1[i];
    if (!A.seg.ok) continue;
    for (std::size_t j = 0; j <= n2; ++j) {
      if (i == n1 && j == n2) continue;
      if (!A.seg.empty && t2.depart_before(j) > A.seg.L + kEps) break;
      const Run& B = tail2[j];
      if (!B.seg.ok) continue;
      const Time delta = travel_change(t1, c1, i, n1, B) + travel_change(t2, c2, j, n2, A);
      if (!(delta < -kTravelGain) || !t1.fits(i, n1, B.seg) || !t2.fits(j, n2, A.seg)) continue;
      if (confirm_trade(s, r1, i, n1, r2, j, n2)) return true;
    }
  }
  return false;
}

bool segment_swap(Solution& s, std::size_t r, std::size_t max_len) {
  const GapData& d = s.data();
  const Tour& t = s.tour(r);
  const std::size_t n = t.size();
  if (n < 3 || max_len < 2) return false;
  const std::vector<Time> c = cumulative_legs(t);
  const Runs runs(t, max_len);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t a = 1; a <= max_len && i + a <= n; ++a) {
      const Run& A = runs.at(i, a);
      if (!A.seg.ok) break;
      Run M;  // t[i+a, j)
      for (std::size_t j = i + a; j < n; ++j) {
        if (j > i + a) {
          M = M.then(d, Run::of(d, t[j - 1]));
          if (!M.seg.ok) break;
        }
        for (std::size_t b = 1; b <= max_len && j + b <= n; ++b) {
          if (a == 1 && b == 1) continue;  // swap_pair
          const Run& B = runs.at(j, b);
          if (!B.seg.ok) break;
          const Run mid = B.then(d, M).then(d, A);
          if (!mid.seg.ok || !(travel_change(t, c, i, j + b, mid) < -kTravelGain) || !t.fits(i, j + b, mid.seg))
            continue;
          std::vector<Node> middle = nodes(t, j, j + b);
          for (std::size_t k = i + a; k < j; ++k) middle.push_back(t[k]);
          for (std::size_t k = i; k < i + a; ++k) middle.push_back(t[k]);
          const SpliceEval e = t.evaluate(i, j + b, middle);
          if (!e.feasible || e.reward_delta < 0.0 || !(e.travel_delta < -kTravelGain)) continue;
          s.splice(r, i, j + b, middle);
          return true;
        }
      }
    }
  }
  return false;
}

}  // namespace exsched::orienteering
