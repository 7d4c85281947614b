#pragma once
// The robot's learned door model, Eq. 4 (`learner=kernel`, the default
// DoorLearner), and the informed exploration reward, Eq. 5, both from the same
// stored observations (time, open?) per door. The fitted learners keep one of
// these as their observation store, so Eq. 5 is the same for every learner.
//
// Queries at whole minutes 0..minutes (what the simulation asks for: every
// door at every minute, many times) read per-door per-minute kernel sums kept
// up to date by observe(); other times are summed from the samples. Both paths
// add the same terms in the same order, so they return the same double.
#include <vector>

#include "exsched/problem/office/door_learner.hpp"

namespace exsched::office {

/// One observation of a door: the minute it was seen and whether it was open.
struct Observation {
  Time t = 0.0;
  bool open = false;
  friend bool operator==(const Observation&, const Observation&) = default;
};

class Learner final : public DoorLearner {
 public:
  /// Kernel of Eq. 4 and 5: exp(-(t_s - t)^2 / 50), i.e. a Gaussian of variance 25.
  static constexpr double kKernelDenominator = 50.0;
  /// Only samples with |t_s - t| <= 10 minutes count (Section 6.1).
  static constexpr double kKernelCutoff = 10.0;
  static double kernel(Time ts, Time t);

  /// `doors` doors, cached at whole minutes 0..`minutes`.
  explicit Learner(std::size_t doors, int minutes = 30);

  void observe(DoorId door, Time t, bool open) override;
  void refit() override {}  // Eq. 4 is always current
  const Learner& samples() const override { return *this; }
  LearnerKind kind() const override { return LearnerKind::kernel; }

  /// Eq. 4: (0.5 + sum_open k) / (1.0 + sum_all k) over samples within 10 minutes.
  double p_open(DoorId door, Time t) const override;
  /// Eq. 5 for one door: 1 / (1 + sum_all k)^2. A hallway is worth the sum over its doors.
  double explore_reward(DoorId door, Time t) const;
  std::size_t door_count() const override { return obs_.size(); }
  int minutes() const { return minutes_; }

  /// The same values at whole minute m in [0, minutes()], straight from the
  /// cache (the fast path for building interval problems).
  double p_open_at_minute(DoorId door, int m) const override {
    const Sums& s = cell(door, m);
    return (0.5 + s.open) / (1.0 + s.all);
  }
  double explore_reward_at_minute(DoorId door, int m) const {
    const double d = 1.0 + cell(door, m).all;
    return 1.0 / (d * d);
  }

  const std::vector<Observation>& observations(DoorId door) const { return obs_[idx(door)]; }
  std::size_t observation_count(DoorId door) const { return obs_[idx(door)].size(); }
  /// Total number of observations over all doors.
  std::size_t total_observations() const { return total_; }

 private:
  struct Sums {
    double open = 0.0;
    double all = 0.0;
  };
  Sums sums(DoorId door, Time t) const;
  const Sums& cell(DoorId door, int m) const {
    return grid_[idx(door) * static_cast<std::size_t>(minutes_ + 1) + static_cast<std::size_t>(m)];
  }

  int minutes_;
  std::vector<std::vector<Observation>> obs_;
  std::vector<Sums> grid_;  // [door * (minutes + 1) + minute]
  std::size_t total_ = 0;
};

}  // namespace exsched::office
