// Algorithm 1 (Section 5.2.2): task-graph hill-climbing, extended to time windows and teams.
#include "exsched/solvers/hill_climb/hill_climb.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace exsched {

const char* to_string(Exclusion e) {
  switch (e) {
    case Exclusion::none:
      return "none";
    case Exclusion::on_path:
      return "on path";
    case Exclusion::mutex:
      return "mutex";
    case Exclusion::window_closed:
      return "window closed";
    case Exclusion::no_time:
      return "no time";
  }
  return "?";
}

namespace {

constexpr double kEps = 1e-9;  // time comparisons (the checker allows 1e-6)
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kPosInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Everything the scan reads about the tasks, precomputed once per gap (line
// 9's R(task) included), as parallel arrays in two allocations, with the
// scan's own work arrays, so that a step touches only what it compares.
class Tasks {
 public:
  Tasks(const Problem& gap, std::size_t robot);
  Tasks(const Tasks&) = delete;  // the views point into this object's own storage
  Tasks& operator=(const Tasks&) = delete;
  // A move keeps the vectors' heap buffers, so the views stay valid.
  Tasks(Tasks&&) noexcept = default;
  Tasks& operator=(Tasks&&) noexcept = default;
  std::size_t n = 0;
  // Per task:
  const Time* open = nullptr;   // window_open
  const Time* close = nullptr;  // window_close + eps (window closed beyond it)
  // Latest start that keeps both the window and the way to E:
  // min(window_close, t_end - dur - D(to, E)) + eps (line 6 in one comparison).
  const Time* latest = nullptr;
  const Time* dur = nullptr;
  const double* reward = nullptr;                // average over the gap (Section 5.2.1)
  const std::uint32_t* from = nullptr;           // column of the `from` site in the travel matrix
  const std::uint32_t* visit = nullptr;          // index in the gap's visits
  const std::uint32_t* next_in_group = nullptr;  // circular list of its mutex group; kNone: none
  // Work arrays of the untraced scan.
  std::uint32_t* state = nullptr;  // kFree, kOnPath, kMutex
  std::uint32_t* alive = nullptr;  // live tasks in index order

 private:
  std::vector<double> reals_;
  std::vector<std::uint32_t> ints_;
};

enum : std::uint32_t { kFree = 0, kOnPath = 1, kMutex = 2 };

Tasks::Tasks(const Problem& gap, std::size_t robot) {
  const Robot& rb = gap.robots[robot];
  const TravelMatrix& m = gap.travel->matrix;
  for (const Visit& v : gap.visits) n += v.required ? 0 : 1;
  reals_.resize(5 * n);
  ints_.resize(5 * n);
  double* o = reals_.data();
  double* c = o + n;
  double* l = c + n;
  double* du = l + n;
  double* re = du + n;
  std::uint32_t* fr = ints_.data();
  std::uint32_t* vi = fr + n;
  std::uint32_t* ng = vi + n;
  state = ng + n;
  alive = state + n;
  std::size_t k = 0;
  int max_group = -1;
  for (std::size_t i = 0; i < gap.visits.size(); ++i) {
    const Visit& v = gap.visits[i];
    if (v.required) continue;
    o[k] = v.window_open;
    c[k] = v.window_close + kEps;
    l[k] = std::min(v.window_close, rb.t_end - v.duration - m(v.to, rb.end)) + kEps;
    du[k] = v.duration;
    re[k] = v.reward.is_constant() ? v.reward.at(rb.t_begin) : v.reward.average(rb.t_begin, rb.t_end);
    fr[k] = static_cast<std::uint32_t>(idx(v.from));
    vi[k] = static_cast<std::uint32_t>(i);
    ng[k] = kNone;
    state[k] = kFree;
    alive[k] = static_cast<std::uint32_t>(k);
    max_group = std::max(max_group, v.mutex);
    ++k;
  }
  open = o, close = c, latest = l, dur = du, reward = re, from = fr, visit = vi, next_in_group = ng;
  if (max_group < 0) return;
  // Mutex groups as circular lists (no sort: group numbers are small in
  // practice; large sparse ones go through a hash map).
  const bool dense = static_cast<std::size_t>(max_group) <= 4 * n + 64;
  std::vector<std::uint32_t> first(dense ? static_cast<std::size_t>(max_group) + 1 : 0, kNone);
  std::unordered_map<int, std::uint32_t> sparse;
  for (std::size_t i = 0; i < n; ++i) {
    const int g = gap.visits[vi[i]].mutex;
    if (g < 0) continue;
    std::uint32_t& head =
        dense ? first[static_cast<std::size_t>(g)] : sparse.try_emplace(g, kNone).first->second;
    const auto me = static_cast<std::uint32_t>(i);
    if (head == kNone) {
      head = me;
      ng[i] = me;
    } else {  // insert after the head
      ng[i] = ng[head];
      ng[head] = me;
    }
  }
}

// Line 9's marginal for display: reward over cost (travel + wait + duration);
// a task of zero cost is +inf when it pays, else 0.
inline double marginal(double r, Time cost) { return cost > 0.0 ? r / cost : (r > 0.0 ? kPosInf : 0.0); }

// The running argmax of the marginals, kept as the fraction best_r / best_cost
// and compared by cross-multiplication (costs >= 0): no division in the scan,
// exact ties stay ties (strict >, in index order: the lowest index wins), and
// a zero-cost task with r > 0 is +inf, beaten by nothing. It starts at 0 / 1:
// line 12 takes only marginals > 0.
struct Best {
  double r = 0.0;
  double cost = 1.0;
  std::size_t i;
  // A branch, not a select: improvements are rare (about ln n per scan), and
  // a branch-free update would chain every offer to the previous one. The
  // out-of-line update keeps the compiler from if-converting it.
  void offer(double r2, double c2, std::size_t i2) {
    if (r2 * cost > r * c2) [[unlikely]]
      take(r2, c2, i2);
  }
  [[gnu::noinline]] void take(double r2, double c2, std::size_t i2) { r = r2, cost = c2, i = i2; }
};

// One robot's walk: where it is, its own view of the tasks (its interval's
// latest starts and average rewards; the states are kept equal across robots),
// and its best next task while nothing it depends on changed.
struct Walker {
  Tasks tasks;
  SiteId cur{};
  Time t = 0.0;
  std::size_t alive_n = 0;
  bool closed = false;  // no task has a marginal > 0 for it (stays so: tasks only go)
  bool fresh = false;   // `best` is this robot's argmax over the free tasks now
  Best best{0.0, 1.0, 0};
  Walker(const Problem& gap, std::size_t r)
      : tasks(gap, r), cur(gap.robots[r].start), t(gap.robots[r].t_begin), alive_n(tasks.n) {}
};

template <bool kTrace, bool kAtStart>
class Climb {
 public:
  Climb(const Problem& gap, std::vector<HillClimbStep>* trace)
      : gap_(gap), d_(gap.travel->matrix.data().data()), ns_(gap.travel->matrix.size()), trace_(trace) {
    walkers_.reserve(gap.robots.size());
    for (std::size_t r = 0; r < gap.robots.size(); ++r) walkers_.emplace_back(gap, r);
  }

  HillClimbOutcome run(const Deadline* deadline) {
    HillClimbOutcome out;
    const std::size_t n = walkers_[0].tasks.n;
    out.routes.resize(walkers_.size());
    for (Route& r : out.routes) r.visits.reserve(std::min<std::size_t>(n, 64));
    // Reading the clock costs about as much as scanning a few dozen tasks: small
    // gaps read it every 16 steps (a few microseconds apart at most).
    const int clock_every = n > 256 ? 1 : 16;
    for (;;) {
      if (deadline && out.steps % clock_every == 0 && deadline->expired()) {
        out.timed_out = true;
        break;
      }
      ++out.steps;
      if (walkers_.size() == 1) {  // one robot: Algorithm 1 without the choice of a robot
        const Best b = scan(walkers_[0], 0);
        if (b.i == n) break;
        if constexpr (kTrace) trace_->back().chosen = visit_id(walkers_[0].tasks.visit[b.i]);
        take(out, 0, b.i);
        continue;
      }
      // Every robot's best next task (rescanned only when it moved or its
      // best was taken: a scan over fewer free tasks keeps a surviving argmax),
      // then the robot whose step adds the most; ties: the lowest robot index.
      Best top{0.0, 1.0, n};
      std::size_t winner = walkers_.size();
      for (std::size_t r = 0; r < walkers_.size(); ++r) {
        Walker& w = walkers_[r];
        if (w.closed) continue;
        if (kTrace || !w.fresh) {
          w.best = scan(w, r);
          w.fresh = true;
          if (w.best.i == n) w.closed = true;
        }
        if (w.closed) continue;
        if (winner == walkers_.size() || w.best.r * top.cost > top.r * w.best.cost) top = w.best, winner = r;
      }
      if (winner == walkers_.size()) break;  // lines 12-14: every robot appends E, done
      if constexpr (kTrace) step_of(winner)->chosen = visit_id(walkers_[winner].tasks.visit[top.i]);
      take(out, winner, top.i);
    }
    for (const Route& r : out.routes)
      for (const ScheduledVisit& sv : r.visits) out.reward += gap_.visit(sv.visit).reward.at(sv.start);
    return out;
  }

 private:
  double reward_of(const Tasks& k, std::size_t i, Time start) const {
    if constexpr (kAtStart) return gap_.visits[k.visit[i]].reward.at(start);
    return k.reward[i];
  }

  // Robot r's argmax of the marginals at its position (best.i == n: none > 0).
  Best scan(Walker& w, std::size_t r) {
    Tasks& k = w.tasks;
    const std::size_t n = k.n;
    const double* row = d_ + idx(w.cur) * ns_;
    const Time t = w.t;
    Best best{0.0, 1.0, n};
    if constexpr (kTrace) {
      trace_->push_back({w.cur, t, {}, std::nullopt, r});
      HillClimbStep& step = trace_->back();
      step.marginals.reserve(n);
      for (std::size_t i = 0; i < n; ++i) {
        const Time start = std::max(t + row[k.from[i]], k.open[i]);
        Exclusion why = Exclusion::none;
        double v = kNegInf;
        if (k.state[i] != kFree) {
          why = k.state[i] == kOnPath ? Exclusion::on_path : Exclusion::mutex;
        } else if (start > k.close[i]) {
          why = Exclusion::window_closed;
        } else if (start > k.latest[i]) {
          why = Exclusion::no_time;  // line 6: cannot do it and still reach E
        } else {
          const double rw = reward_of(k, i, start);
          const Time cost = start - t + k.dur[i];
          v = marginal(rw, cost);
          best.offer(rw, cost, i);
        }
        step.marginals.push_back({visit_id(k.visit[i]), v, why});
      }
    } else {
      // The same offers over the live tasks only, in index order, so the same
      // choice. Dropped for good: tasks on the path or mutex with it, out of
      // reach whatever the travel (t only grows: start >= t > latest stays
      // so), and with the average reward, worth <= 0 (they never win).
      std::size_t kept = 0;
      for (std::size_t a = 0; a < w.alive_n; ++a) {
        const std::uint32_t i = k.alive[a];
        if (k.state[i] != kFree || t > k.latest[i]) continue;
        if (!kAtStart && !(k.reward[i] > 0.0)) continue;
        k.alive[kept++] = i;
        const Time start = std::max(t + row[k.from[i]], k.open[i]);
        if (start <= k.latest[i]) best.offer(reward_of(k, i, start), start - t + k.dur[i], i);
      }
      w.alive_n = kept;
    }
    return best;
  }

  // The trace entry of robot r in the current step (the last one pushed for it).
  HillClimbStep* step_of(std::size_t r) {
    for (auto it = trace_->rbegin(); it != trace_->rend(); ++it)
      if (it->robot == r) return &*it;
    return nullptr;
  }

  // Robot r appends task c; the task and its mutex group leave every robot's graph.
  void take(HillClimbOutcome& out, std::size_t r, std::size_t c) {
    Walker& w = walkers_[r];
    const Tasks& k = w.tasks;
    const Time start = std::max(w.t + d_[idx(w.cur) * ns_ + k.from[c]], k.open[c]);
    const Visit& chosen = gap_.visits[k.visit[c]];
    out.routes[r].visits.push_back({visit_id(k.visit[c]), start});
    for (Walker& o : walkers_) {
      o.tasks.state[c] = kOnPath;
      for (std::uint32_t j = k.next_in_group[c]; j != kNone && j != c; j = k.next_in_group[j])
        o.tasks.state[j] = kMutex;
      if (o.fresh && !o.closed && o.tasks.state[o.best.i] != kFree) o.fresh = false;
    }
    w.fresh = false;
    w.cur = chosen.to;
    w.t = start + k.dur[c];
  }

  const Problem& gap_;
  const double* d_;
  std::size_t ns_;
  std::vector<HillClimbStep>* trace_;
  std::vector<Walker> walkers_;
};

}  // namespace

HillClimbOutcome hill_climb(const Problem& gap, const HillClimbOptions& options,
                            std::vector<HillClimbStep>* trace, const Deadline* deadline) {
  if (trace) {
    return options.reward_at_start ? Climb<true, true>(gap, trace).run(deadline)
                                   : Climb<true, false>(gap, trace).run(deadline);
  }
  return options.reward_at_start ? Climb<false, true>(gap, nullptr).run(deadline)
                                 : Climb<false, false>(gap, nullptr).run(deadline);
}

std::string format_step(const Problem& gap, const HillClimbStep& step, int number) {
  std::ostringstream os;
  os.precision(4);
  os << "step " << number;
  if (gap.robots.size() > 1) os << ' ' << gap.robots[step.robot].name;
  os << " at " << gap.sites[idx(step.at)].name << " t=" << step.time << ":";
  bool first = true;
  for (const TaskMarginal& mg : step.marginals) {
    os << (first ? " " : ", ") << gap.visit(mg.task).name << ' ';
    first = false;
    if (mg.reason != Exclusion::none)
      os << "-inf (" << to_string(mg.reason) << ')';
    else
      os << mg.value;
  }
  os << " -> " << (step.chosen ? gap.visit(*step.chosen).name : std::string("end"));
  return os.str();
}

}  // namespace exsched
