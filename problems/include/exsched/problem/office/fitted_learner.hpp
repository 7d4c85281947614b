#pragma once
// The part the fitted learners (gaussian, spline) share: the observation store
// (a kernel Learner, which also answers Eq. 5), the doors with observations not
// yet fitted, and a per-door per-minute cache of the fitted curve.
#include <span>
#include <vector>

#include "exsched/problem/office/door_learner.hpp"
#include "exsched/problem/office/learner.hpp"

namespace exsched::office {

class FittedLearner : public DoorLearner {
 public:
  FittedLearner(std::size_t doors, int minutes);

  void observe(DoorId door, Time t, bool open) override;
  /// Calls fit_door() for every door observed since its last fit, in door
  /// order, then refreshes that door's cache row.
  void refit() override;
  /// Whole minutes 0..minutes from the cache, other times from curve().
  double p_open(DoorId door, Time t) const override;
  double p_open_at_minute(DoorId door, int m) const override {
    return cache_[idx(door) * static_cast<std::size_t>(store_.minutes() + 1) + static_cast<std::size_t>(m)];
  }
  std::size_t door_count() const override { return store_.door_count(); }
  const Learner& samples() const override { return store_; }
  /// Door fits done so far (a door without new observations is never refitted).
  std::size_t fits() const { return fits_; }

 protected:
  /// Refits door `door` from all its observations (the previous fit is the
  /// subclass's to reuse as a start, and to keep when the fit fails).
  virtual void fit_door(DoorId door, std::span<const Observation> obs) = 0;
  /// The fitted open probability of `door` at minute t.
  virtual double curve(DoorId door, Time t) const = 0;
  /// Recomputes the cache row of `door` from curve() (subclass constructors
  /// call it for every door once their initial fit is set).
  void refresh_cache(DoorId door);

 private:
  Learner store_;
  std::vector<char> dirty_;
  std::vector<double> cache_;  // [door * (minutes + 1) + minute]
  std::size_t fits_ = 0;
};

}  // namespace exsched::office
