// The shared store, refit bookkeeping and cache of the fitted learners.
#include "exsched/problem/office/fitted_learner.hpp"

#include <cmath>

namespace exsched::office {

FittedLearner::FittedLearner(std::size_t doors, int minutes)
    : store_(doors, minutes),
      dirty_(doors, 0),
      cache_(doors * static_cast<std::size_t>(store_.minutes() + 1), 0.5) {}

void FittedLearner::observe(DoorId door, Time t, bool open) {
  store_.observe(door, t, open);  // validates the door and the time
  dirty_[idx(door)] = 1;
}

void FittedLearner::refit() {
  for (std::size_t d = 0; d < dirty_.size(); ++d) {
    if (!dirty_[d]) continue;
    const DoorId door = door_id(d);
    fit_door(door, store_.observations(door));
    refresh_cache(door);
    dirty_[d] = 0;
    ++fits_;
  }
}

double FittedLearner::p_open(DoorId door, Time t) const {
  if (t >= 0.0 && t <= store_.minutes() && t == std::floor(t)) return p_open_at_minute(door, static_cast<int>(t));
  return curve(door, t);
}

void FittedLearner::refresh_cache(DoorId door) {
  const int m1 = store_.minutes() + 1;
  double* row = cache_.data() + idx(door) * static_cast<std::size_t>(m1);
  for (int m = 0; m < m1; ++m) row[m] = curve(door, m);
}

}  // namespace exsched::office
