#include "exsched/orienteering/tour.hpp"

#include <algorithm>

namespace exsched::orienteering {

Tour::Tour(const GapData& data, std::size_t robot) : d_(&data), robot_(robot) { retime(); }

void Tour::retime() {
  ++version_;
  const GapData& d = *d_;
  const RobotEnds& r = d.robot(robot_);
  const std::size_t n = seq_.size();
  arrive_.resize(n + 1);
  start_.resize(n + 1);
  max_shift_.resize(n + 1);
  dep_time_.resize(n + 1);
  dep_site_.resize(n + 1);
  next_site_.resize(n + 1);
  next_open_.resize(n + 1);
  std::size_t site = r.start;
  Time t = r.t_begin;
  reward_ = 0.0;
  travel_ = 0.0;
  feasible_ = true;
  for (std::size_t k = 0; k < n; ++k) {
    const Node v = seq_[k];
    dep_time_[k] = t;
    dep_site_[k] = site;
    next_site_[k] = d.from(v);
    next_open_[k] = d.open(v);
    const Time leg = d.travel(site, d.from(v));
    travel_ += leg;
    arrive_[k] = t + leg;
    start_[k] = std::max(arrive_[k], d.open(v));
    if (start_[k] > d.close(v) + kEps) feasible_ = false;
    reward_ += d.reward(v, start_[k]);
    t = start_[k] + d.duration(v);
    site = d.to(v);
  }
  dep_time_[n] = t;
  dep_site_[n] = site;
  next_site_[n] = r.end;
  next_open_[n] = -kInfTime;
  const Time leg = d.travel(site, r.end);
  travel_ += leg;
  arrive_[n] = t + leg;
  start_[n] = arrive_[n];
  if (arrive_[n] > r.t_end + kEps) feasible_ = false;
  max_shift_[n] = r.t_end - arrive_[n];
  for (std::size_t k = n; k-- > 0;)
    max_shift_[k] = std::min(d.close(seq_[k]) - start_[k], wait(k + 1) + max_shift_[k + 1]);
}

SpliceEval Tour::evaluate(std::size_t a, std::size_t b, std::span<const Node> middle) const {
  const GapData& d = *d_;
  SpliceEval e;
  const std::size_t next_site = site_at(b);

  // What the replaced stretch earned and cost.
  double old_reward = 0.0;
  Time old_travel = 0.0;
  {
    std::size_t s = site_before(a);
    for (std::size_t k = a; k < b; ++k) {
      old_travel += d.travel(s, d.from(seq_[k]));
      old_reward += d.reward(seq_[k], start_[k]);
      s = d.to(seq_[k]);
    }
    old_travel += d.travel(s, next_site);
  }

  // Re-time the new visits from the departure before position a.
  std::size_t site = site_before(a);
  Time t = depart_before(a);
  double new_reward = 0.0;
  Time new_travel = 0.0;
  for (std::size_t i = 0; i < middle.size(); ++i) {
    const Node v = middle[i];
    const Time leg = d.travel(site, d.from(v));
    new_travel += leg;
    const Time st = std::max(t + leg, d.open(v));
    if (st > d.close(v) + kEps) return e;
    if (i == 0) e.first_start = st;
    new_reward += d.reward(v, st);
    t = st + d.duration(v);
    site = d.to(v);
  }
  const Time leg = d.travel(site, next_site);
  new_travel += leg;
  const Time arrive_b = t + leg;
  e.shift = arrive_b - arrive_[b];

  // The unchanged rest of the tour: one MaxShift test (Section 4.1).
  double rest_delta = 0.0;
  if (b == seq_.size()) {
    if (arrive_b > d.robot(robot_).t_end + kEps) return e;
  } else {
    const Time delay = std::max(arrive_b, d.open(seq_[b])) - start_[b];
    if (delay > max_shift_[b] + kEps) return e;
    if (!d.constant_rewards()) {
      // A later start changes a time-dependent reward: follow the delay until
      // waiting absorbs it (at most the rest of the tour).
      Time s = e.shift;
      for (std::size_t k = b; k < seq_.size(); ++k) {
        const Time st = std::max(arrive_[k] + s, d.open(seq_[k]));
        const Time moved = st - start_[k];
        if (moved == 0.0) break;
        rest_delta += d.reward(seq_[k], st) - d.reward(seq_[k], start_[k]);
        s = moved;
      }
    }
  }
  e.feasible = true;
  e.reward_delta = new_reward - old_reward + rest_delta;
  e.travel_delta = new_travel - old_travel;
  return e;
}

void Tour::splice(std::size_t a, std::size_t b, std::span<const Node> middle) {
  seq_.erase(seq_.begin() + static_cast<std::ptrdiff_t>(a), seq_.begin() + static_cast<std::ptrdiff_t>(b));
  seq_.insert(seq_.begin() + static_cast<std::ptrdiff_t>(a), middle.begin(), middle.end());
  retime();
}

void Tour::assign(std::vector<Node> seq) {
  seq_ = std::move(seq);
  retime();
}

}  // namespace exsched::orienteering
